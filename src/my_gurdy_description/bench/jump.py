"""Jumping benchmark (ROS-free, the real simulation): the gurdy_jumper core (gait/jump.py,
config/gait/jump.yaml) on the jump model (xacro jump:=true) with the jump gains
(config/control/jump.yaml), `jumps` jumps in a row. Per jump: apex height gain of base_link over
its crouched (standing) height just before the push-off, the lowest foot's clearance at the
apex (> 0: airborne), tilt in the air and after landing, whether it landed upright (tilt < 30 deg
at the end of the landing phase), the fastest joint, the worst tracking error at the end of the
rest (controllers tracking again), NaN anywhere.

    python3 -m my_gurdy_description.bench.jump [--jumps 10] [--limits jump|course] [--jitter S]
"""
import argparse
import logging
import math
import random
import sys
from typing import List, NamedTuple

import yaml

from ..description.generate import run_xacro
from ..gait.jump import REST, JumpSequence, load_jump_config
from ..resources import resource
from ..sim.rig import GurdyRig

XACRO = resource('urdf', 'gurdy.urdf.xacro')
JUMP_CONTROL = resource('config', 'control', 'jump.yaml')
COURSE_CONTROL = resource('config', 'gurdy_control.yaml')
FOOT_RADIUS = 0.008          # m (config/gurdy/geometry.yaml): foot centre height on the ground
UPRIGHT_DEG = 30.0           # the fall classifier's `tilted` bound
TRACKING_RAD = 0.1           # the course mover's arrival tolerance
RUNAWAY_RAD_S = 1.0          # a joint faster than this in the rest after landing is a runaway
AIRBORNE_M = 0.005           # every foot at least this far above the ground: left the ground
TICK = 0.001


class JumpResult(NamedTuple):
    gain: float               # m, apex - crouched height
    clearance: float          # m, lowest foot bottom at the apex
    air_tilt: float           # deg, max from push-off to the end of the landing phase
    end_tilt: float           # deg, at the end of the landing phase
    upright: bool
    touchdown_speed: float    # rad/s, fastest joint from the landing phase on (impact)
    rest_speed: float         # rad/s, fastest joint in the rest (settled: a runaway if large)
    tracking_error: float     # rad, worst joint at the end of the rest
    finite: bool


def controller_gains(path):
    """{joint: pid dict} of the position controllers in a controller YAML (namespace gurdy)."""
    with open(path) as f:
        section = yaml.safe_load(f)['gurdy']
    gains = {c['joint']: dict(c['pid']) for c in section.values() if 'joint' in c}
    for c in section.values():      # JointGroupPositionController: joints + <joint>/pid
        for joint in c.get('joints', []):
            gains[joint] = dict(c[joint]['pid'])
    return gains


def make_rig(limits='jump'):
    xml = run_xacro(XACRO, {'jump': 'true'} if limits == 'jump' else {})
    gains = controller_gains(JUMP_CONTROL if limits == 'jump' else COURSE_CONTROL)
    rig = GurdyRig(urdf_xml=xml, pid=next(iter(gains.values())))
    for joint, pid in gains.items():        # per-joint gains as the YAML gives them
        rig.controllers[joint].init(joint + '_position_controller', {'joint': joint, 'pid': pid},
                                    rig.robot.hw)
        rig.controllers[joint].starting(rig.world.time)
    return rig


def foot_bottom(rig):
    return min(rig.robot.link_state('footM%d_link' % n)[0][2] for n in (1, 2, 3)) - FOOT_RADIUS


class JitteredCommands:
    """Targets reach each joint up to `jitter` s late (seeded), as six ROS topics do: a new
    phase's targets are applied joint by joint at random delays, like separate messages."""

    def __init__(self, rig, jitter, seed=0):
        self.rig, self.jitter, self.rng = rig, jitter, random.Random(seed)
        self.last, self.pending = None, {}

    def command(self, targets, t):
        if targets != self.last:
            self.last = dict(targets)
            for joint, value in targets.items():
                self.pending[joint] = (t + self.rng.uniform(0.0, self.jitter), value)
        due = {j: v for j, (when, v) in self.pending.items() if when <= t + 1e-12}
        for joint in due:
            del self.pending[joint]
        if due:
            self.rig.command(due)


def run_jumps(jumps=10, config=None, limits='jump', jitter=0.0, seed=0) -> List[JumpResult]:
    config = config or load_jump_config()
    seq = JumpSequence(config)
    rig = make_rig(limits)
    joints = rig.robot.joints
    push = seq.phase_start(config.phases[1].name)
    land = seq.phase_start(config.phases[-1].name)
    results = []
    sender = JitteredCommands(rig, jitter, seed)
    try:
        rig.command(seq.at(0.0)[2])
        rig.run(0.5)
        for k in range(jumps):
            t0 = k * config.cycle()
            z0 = clearance = None
            apex, air_tilt, speed, rest_speed, finite, end_tilt = -1.0, 0.0, 0.0, 0.0, True, None
            t = 0.0
            while t < config.cycle() - 1e-9:
                _, phase, targets = seq.at(t0 + t)
                sender.command(targets, t0 + t)
                if z0 is None and t >= push - 1e-9:
                    z0 = rig.robot.base_pose()[0][2]
                rig.sim.step(1)
                t += TICK
                (_, _, z), _ = rig.robot.base_pose()
                finite = finite and math.isfinite(z) and all(
                    math.isfinite(j.position) for j in joints.values())
                if z0 is not None and z > apex:
                    apex, clearance = z, foot_bottom(rig)
                if push <= t <= land + config.phases[-1].duration:
                    air_tilt = max(air_tilt, math.degrees(rig.tilt()))
                if t >= land:
                    fastest = max(abs(j.velocity) for j in joints.values())
                    speed = max(speed, fastest)
                    if phase == REST:
                        rest_speed = max(rest_speed, fastest)
                if end_tilt is None and t >= land + config.phases[-1].duration - 1e-9:
                    end_tilt = math.degrees(rig.tilt())
            err = max(abs(joints[j].position - v) for j, v in targets.items())
            results.append(JumpResult(apex - z0, clearance, air_tilt, end_tilt,
                                      end_tilt < UPRIGHT_DEG, speed, rest_speed, err, finite))
    finally:
        rig.close()
    return results


def report(results, gain_goal=0.10, upright_goal=0.9):
    lines = ['jump %2d: apex gain %.3f m, foot clearance %+.3f m, tilt in air %5.1f deg, after '
             'landing %5.1f deg, upright %s, fastest joint at touchdown %5.1f rad/s / in the rest '
             '%.3f rad/s, tracking error %.3f rad, finite %s' % (
                 k + 1, r.gain, r.clearance, r.air_tilt, r.end_tilt, r.upright,
                 r.touchdown_speed, r.rest_speed, r.tracking_error, r.finite)
             for k, r in enumerate(results)]
    n = len(results)
    gains = [r.gain for r in results]
    upright = sum(r.upright for r in results) / n
    ok = all(r.finite for r in results) and all(
        r.rest_speed < RUNAWAY_RAD_S for r in results)
    tracking = max(r.tracking_error for r in results)
    lines.append('jump: %d jumps, apex gain min %.3f mean %.3f max %.3f m (goal >= %.2f: %s), '
                 'landed upright %d/%d = %.0f %% (goal >= %.0f %%: %s), airborne (feet > 5 mm up) '
                 '%d/%d, no NaN / no runaway (rest < 1 rad/s): %s, tracking after landing max %.3f rad (<= %.1f: %s)' % (
                     n, min(gains), sum(gains) / n, max(gains), gain_goal,
                     'met' if min(gains) >= gain_goal else 'NOT met',
                     sum(r.upright for r in results), n, 100 * upright, 100 * upright_goal,
                     'met' if upright >= upright_goal else 'NOT met',
                     sum(r.clearance > AIRBORNE_M for r in results), n, ok, tracking,
                     TRACKING_RAD, tracking <= TRACKING_RAD))
    return lines


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('--jumps', type=int, default=10)
    parser.add_argument('--limits', choices=('jump', 'course'), default='jump',
                        help="course: the base model's limits and gains (to show why jump:=true)")
    parser.add_argument('--jitter', type=float, default=0.0,
                        help='s: each joint gets a new phase target up to this late (six separate '
                        'command topics; 0 = one group command, as gurdy_jump.launch sends)')
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.ERROR)
    print('\n'.join(report(run_jumps(args.jumps, limits=args.limits, jitter=args.jitter))))
    return 0


if __name__ == '__main__':
    sys.exit(main())
