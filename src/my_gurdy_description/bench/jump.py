"""Jumping benchmark without ROS: the jump controller of gurdy_jump.launch (the jump model, xacro
jump:=true; config/control/jump_controller.yaml, config/gait/jump.yaml) in the ROS-free harness,
`jumps` jumps in a row. Per jump: apex height gain of base_link over its crouched height just
before the push-off, the lowest foot's clearance at the apex (> 0: airborne), tilt in the air and
after landing, whether it landed upright (tilt < 30 deg at the end of the landing phase), the
fastest joint, the worst tracking error at the end of the rest (controllers tracking again), NaN
anywhere.

    python3 -m my_gurdy_description.bench.jump [--jumps 10] [--limits jump|course]

bench/jump_ros.py measures the same through ROS (gurdy_jump.launch, /gurdy/odom).
"""
import argparse
import logging
import math
import os
import sys
from typing import List, NamedTuple

from .. import sim_math
from ..description.generate import run_xacro
from ..gait.jump import REST
from ..sim.harness import Harness
from ..resources import resource

XACRO = resource('urdf', 'gurdy.urdf.xacro')
CONTROL = resource('config', 'control')
COURSE_PID = {'p': 3.0, 'i': 1.0, 'd': 0.0}
UPRIGHT_DEG = 30.0           # the fall classifier's `tilted` bound
TRACKING_RAD = 0.1           # the course mover's arrival tolerance
RUNAWAY_RAD_S = 1.0          # a joint faster than this in the rest after landing is a runaway
AIRBORNE_M = 0.005           # every foot at least this far above the ground: left the ground
CONTROLLER = 'jump_controller'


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


def make_harness(limits='jump', jumps=0):
    """The jump model (or, limits 'course', the base model with the course's gains) with the
    jump controller started."""
    h = Harness(run_xacro(XACRO, {'jump': 'true'} if limits == 'jump' else {}))
    h.load_params(os.path.join(CONTROL, 'jump.yaml'))
    h.load_params(os.path.join(CONTROL, 'jump_controller.yaml'))
    h.set_params('/gurdy/%s/jumps' % CONTROLLER, jumps)
    h.set_params('/gurdy/%s/fall_recovery' % CONTROLLER, False)   # each landing as it is
    if limits != 'jump':
        h.set_params('/gurdy/%s/pid' % CONTROLLER, COURSE_PID)
    h.start(CONTROLLER)
    return h


def foot_bottom(h, legs):
    return min(h.robot.link_state(leg.foot_link)[0][2] - leg.foot_radius for leg in legs)


def tilt_deg(h):
    return math.degrees(sim_math.tilt_from_quaternion(h.robot.base_pose()[1]))


def run_jumps(jumps=10, limits='jump') -> List[JumpResult]:
    h = make_harness(limits, jumps)
    c = h.controller(CONTROLLER)
    seq, config = c.sequence, c.sequence.config
    joints = [h.robot.joints[j] for j in seq.joints()]
    push, land = seq.phase_start(config.phases[1].name), seq.phase_start(config.phases[-1].name)
    landed = land + config.phases[-1].duration
    start = c.start                  # the sim time the controller started its first jump
    results = []
    try:
        for k in range(jumps):
            t0 = start + k * config.cycle()
            z0 = clearance = end_tilt = None
            apex, air_tilt, speed, rest_speed, finite = -1.0, 0.0, 0.0, 0.0, True
            while h.time < t0 + config.cycle() - 1e-9:
                t = h.time - t0
                if z0 is None and t >= push - 1e-9:
                    z0 = h.robot.base_pose()[0][2]
                h.step(1)
                t = h.time - t0
                z = h.robot.base_pose()[0][2]
                finite = finite and math.isfinite(z) and all(math.isfinite(j.position)
                                                              for j in joints)
                if z0 is not None and z > apex:
                    apex, clearance = z, foot_bottom(h, c.legs)
                if push <= t <= landed:
                    air_tilt = max(air_tilt, tilt_deg(h))
                if t >= land:
                    fastest = max(abs(j.velocity) for j in joints)
                    speed = max(speed, fastest)
                    if seq.at(t)[1] == REST:
                        rest_speed = max(rest_speed, fastest)
                if end_tilt is None and t >= landed - 1e-9:
                    end_tilt = tilt_deg(h)
            targets = c.targets()
            err = max(abs(j.position - targets[j.name]) for j in joints)
            results.append(JumpResult(apex - z0, clearance, air_tilt, end_tilt,
                                      end_tilt < UPRIGHT_DEG, speed, rest_speed, err, finite))
    finally:
        h.close()
    return results


def report(results, gain_goal=0.10, upright_goal=0.9):
    def clearance(r):
        return 'n/a' if math.isnan(r.clearance) else '%+.3f m' % r.clearance
    lines = ['jump %2d: apex gain %.3f m, foot clearance %s, tilt in air %5.1f deg, after '
             'landing %5.1f deg, upright %s, fastest joint at touchdown %5.1f rad/s / in the rest '
             '%.3f rad/s, tracking error %.3f rad, finite %s' % (
                 k + 1, r.gain, clearance(r), r.air_tilt, r.end_tilt, r.upright,
                 r.touchdown_speed, r.rest_speed, r.tracking_error, r.finite)
             for k, r in enumerate(results)]
    n = len(results)
    gains = [r.gain for r in results]
    upright = sum(r.upright for r in results) / n
    ok = all(r.finite for r in results) and all(r.rest_speed < RUNAWAY_RAD_S for r in results)
    tracking = max(r.tracking_error for r in results)
    lines.append('jump: %d jumps, apex gain min %.3f mean %.3f max %.3f m (goal >= %.2f: %s), '
                 'landed upright %d/%d = %.0f %% (goal >= %.0f %%: %s), airborne (feet > 5 mm '
                 'up) %s, no NaN / no runaway (rest < 1 rad/s): %s, tracking after landing '
                 'max %.3f rad (<= %.1f: %s)' % (
                     n, min(gains), sum(gains) / n, max(gains), gain_goal,
                     'met' if min(gains) >= gain_goal else 'NOT met',
                     sum(r.upright for r in results), n, 100 * upright, 100 * upright_goal,
                     'met' if upright >= upright_goal else 'NOT met',
                     'n/a' if any(math.isnan(r.clearance) for r in results) else '%d/%d' % (
                         sum(r.clearance > AIRBORNE_M for r in results), n),
                     ok, tracking, TRACKING_RAD, tracking <= TRACKING_RAD))
    return lines


def rows(results):
    """[(figure, value)] of a run, for the side-by-side table of bench/behaviours.py."""
    gains = [r.gain for r in results]
    return [('jump', 'gain %.3f-%.3f m, %d/%d upright' % (
        min(gains), max(gains), sum(r.upright for r in results), len(results)))]


def main(argv=None):
    parser = argparse.ArgumentParser(description='Jumping without ROS: apex gain, landing and '
                                     'tracking of the jump controller, jump after jump.')
    parser.add_argument('--jumps', type=int, default=10, help='jumps in a row')
    parser.add_argument('--limits', choices=('jump', 'course'), default='jump',
                        help="course: the base model's limits and gains (to show why jump:=true)")
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.ERROR)
    print('\n'.join(report(run_jumps(args.jumps, limits=args.limits))))
    return 0


if __name__ == '__main__':
    sys.exit(main())
