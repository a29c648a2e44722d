"""A measuring rig for the simulator (ROS-free): one Gurdy in a World, driven through Simulation
by six effort_controllers/JointPositionController with the course's gains, as
config/gurdy_control.yaml loads them.

Used by the physics tests, the benchmark (bench/stepping.py) and `python3 -m
my_gurdy_description.sim.rig` (prints the figures: standing drift, step-response times, hop
statistics). Moves follow the course's joint mover: command all joints, wait until every joint is
within `tolerance` (0.1 rad) of its target, with a timeout.
"""
import argparse
import logging
import math
import random
import sys
from typing import Dict, List, NamedTuple

from .. import sim_math
from ..angles import angle_error
from ..control.controllers import EffortJointPositionController
from ..errors import GurdyError
from ..resources import resource
from .simulation import Simulation
from .world import World

GURDY_URDF = resource('urdf', 'gurdy.urdf')
COURSE_PID = {'p': 3.0, 'i': 1.0, 'd': 0.0}
UPPER = ('head_upperlegM1_joint', 'head_upperlegM2_joint', 'head_upperlegM3_joint')
LOWER = ('upperlegM1_lowerlegM1_joint', 'upperlegM2_lowerlegM2_joint',
         'upperlegM3_lowerlegM3_joint')
# Spawn height that lands Gurdy on its feet with every joint at 0: the legs hang straight down
# (upper leg 0.06 + lower leg 0.06 + foot radius 0.008 below the hips at z - 0.008), plus 1 mm.
DEFAULT_SPAWN_Z = 0.137
HOP_PATTERNS = ('course', 'issue')
# N m: joint (servo) friction measured to keep the course's hop upright (see README / report);
# only applied when asked (with_joint_friction), the URDF's own <dynamics> otherwise.
SERVO_FRICTION = 0.05
# s: the course's joint mover checks arrival at 5 Hz (rate.sleep of check_rate 5.0): the next move
# is commanded at the first check where every joint is within tolerance.
CHECK_EVERY = 0.2


def gurdy_urdf_text():
    """The package's urdf/gurdy.urdf."""
    with open(GURDY_URDF, encoding='utf-8') as f:
        return f.read()


def with_joint_friction(urdf_xml, friction=SERVO_FRICTION):
    """The URDF with `<dynamics friction=...>` on every revolute/continuous joint that has no
    <dynamics> (what a URDF author would add for servo friction; Gazebo honours it too)."""
    from lxml import etree
    robot = etree.fromstring(urdf_xml.encode() if isinstance(urdf_xml, str) else urdf_xml)
    for joint in robot.findall('joint'):
        if joint.get('type') in ('revolute', 'continuous') and joint.find('dynamics') is None:
            etree.SubElement(joint, 'dynamics', damping='0', friction=repr(float(friction)))
    return etree.tostring(robot, encoding='unicode')


class Move(NamedTuple):
    """One commanded move and its outcome."""
    targets: Dict[str, float]
    arrived: bool
    duration: float          # sim seconds until every joint was within tolerance (or timeout)
    worst_joint: str
    worst_error: float


class GurdyRig:
    """World + Simulation + Gurdy + six course position controllers (+ optional samplers)."""

    def __init__(self, urdf_xml=None, z=DEFAULT_SPAWN_Z, pid=None, world=None, name='gurdy',
                 joint_positions=None, control_period=None, check_every=CHECK_EVERY):
        self.check_every = check_every
        self.world = world or World()
        self.sim = Simulation(self.world)
        self.robot = self.world.spawn(name, urdf_xml or gurdy_urdf_text(),
                                      pose=((0.0, 0.0, z), (0.0, 0.0, 0.0)),
                                      joint_positions=joint_positions)
        self.controllers = {}
        for joint in self.robot.joints.values():
            if joint.interface != 'effort':
                continue
            c = EffortJointPositionController()
            c.init(joint.name + '_position_controller', {'joint': joint.name,
                                                         'pid': dict(pid or COURSE_PID)},
                   self.robot.hw)
            c.starting(self.world.time)
            self.controllers[joint.name] = c
        self._list = list(self.controllers.values())
        self.hook = self.sim.add_control(self.robot, self._update, control_period)
        self.samples = []          # (time, tilt) when sampling
        self.sample_every = 0

    def _update(self, time, period):
        for c in self._list:
            c.update(time, period)

    def restart_controllers(self):
        for c in self._list:
            c.starting(self.world.time)

    def command(self, targets):
        for joint, value in targets.items():
            self.controllers[joint].set_command(value)

    def tilt(self):
        """Angle (rad) between base_link's Z axis and the world's."""
        return sim_math.tilt_from_quaternion(self.robot.base_pose()[1])

    def errors(self, targets):
        joints = self.robot.joints
        return {j: abs(angle_error(joints[j].position, v)) for j, v in targets.items()}

    def run(self, seconds, sample_tilt=False):
        steps = int(round(seconds / self.world.time_step))
        if not sample_tilt:
            self.sim.step(steps)
            return
        every = max(1, int(round(0.01 / self.world.time_step)))
        for _ in range(steps // every):
            self.sim.step(every)
            self.samples.append((self.world.time, self.tilt()))

    def move(self, targets, tolerance=0.1, timeout=2.0, check_every=None,
             sample_tilt=False):
        """Command `targets`; step until every joint is within `tolerance` (rad) of its target
        at a check (every `check_every` s, as a mover reading joint_states does), or until
        `timeout`. The arrival time is measured at every physics step, independently of the
        check cadence."""
        self.command(targets)
        start, dt = self.world.time, self.world.time_step
        check = max(1, int(round((check_every or self.check_every) / dt)))
        tilt_every = max(1, int(round(0.01 / dt)))
        limit = int(round(timeout / dt))
        arrived_at, n = None, 0
        joints = self.robot.joints
        items = [(joints[j], v) for j, v in targets.items()]
        while True:
            if arrived_at is None and all(angle_error(j.position, v) <= tolerance
                                          for j, v in items):
                arrived_at = n * dt
            if n % check == 0 and arrived_at is not None or n >= limit:
                break
            self.sim.step(1)
            n += 1
            if sample_tilt and self.world.steps % tilt_every == 0:
                self.samples.append((self.world.time, self.tilt()))
        errors = self.errors(targets)
        worst = max(errors, key=errors.get)
        if arrived_at is None:
            return Move(dict(targets), False, self.world.time - start, worst, errors[worst])
        return Move(dict(targets), True, arrived_at, worst, errors[worst])

    # ------------------------------------------------------------------ course sequences
    def init_sequence(self, **kw) -> List[Move]:
        """The course's init: upper legs -1.55 with lower legs 0, then lower legs -1.55."""
        first = {**{j: -1.55 for j in UPPER}, **{j: 0.0 for j in LOWER}}
        second = {**{j: -1.55 for j in UPPER}, **{j: -1.55 for j in LOWER}}
        return [self.move(first, **kw), self.move(second, **kw)]

    def hop(self, hops=15, change=None, seed=0, pattern='course', **kw) -> List[Move]:
        """The course's hop, c = `change` (or random in 0.2..0.7 with `seed`), alternately
        upper -1.55 / lower -1.55-2c and upper -1.55+c / lower L, where L = -1.55+2c as the
        course's gurdy_hop() computes it (pattern 'course') or -1.55 as issue 4 words it
        (pattern 'issue'). Lower targets beyond -2.9 are clamped by the controllers."""
        if pattern not in HOP_PATTERNS:
            raise GurdyError('hop pattern must be one of %s, got %r' % (HOP_PATTERNS, pattern))
        c = random.Random(seed).uniform(0.2, 0.7) if change is None else change
        second_lower = -1.55 + 2 * c if pattern == 'course' else -1.55
        moves = []
        for k in range(hops):
            if k % 2 == 0:
                targets = {**{j: -1.55 for j in UPPER}, **{j: -1.55 - 2 * c for j in LOWER}}
            else:
                targets = {**{j: -1.55 + c for j in UPPER}, **{j: second_lower for j in LOWER}}
            moves.append(self.move(targets, **kw))
        return moves

    def upright_share(self, limit_deg=30.0):
        if not self.samples:
            return 1.0
        ok = sum(1 for _, tilt in self.samples if math.degrees(tilt) < limit_deg)
        return ok / len(self.samples)

    def upside_down(self):
        return math.degrees(self.tilt()) > 90.0

    def close(self):
        self.world.close()


# --------------------------------------------------------------------------------- figures
def standing_drift(seconds=60.0, settle=2.0, **kw):
    """(horizontal drift mm, vertical drift mm) over `seconds` after `settle`, joints held at 0."""
    rig = GurdyRig(**kw)
    try:
        rig.run(settle)
        p0 = rig.robot.base_pose()[0]
        rig.run(seconds)
        p1 = rig.robot.base_pose()[0]
        return (1000 * math.hypot(p1[0] - p0[0], p1[1] - p0[1]), 1000 * (p1[2] - p0[2]),
                math.degrees(rig.tilt()))
    finally:
        rig.close()


def step_responses(**kw):
    """Arrival times (s) of the course-range steps, each from a freshly settled standing rig."""
    cases = {
        'upperM1 0 -> -1.0': {'head_upperlegM1_joint': -1.0},
        'all upper 0 -> -1.55': {j: -1.55 for j in UPPER},
        'all lower 0 -> -1.55': {j: -1.55 for j in LOWER},
    }
    out = {}
    for label, targets in cases.items():
        rig = GurdyRig(**kw)
        try:
            rig.run(0.5)
            out[label] = rig.move(targets, timeout=2.0)
        finally:
            rig.close()
    return out


def hop_session(hops=15, change=None, seed=0, pattern='course', **kw):
    """(init moves, hop moves, upright share, ended upside down, distance m) of init + hops."""
    rig = GurdyRig(**kw)
    try:
        rig.run(0.5)
        start = rig.robot.base_pose()[0]
        init = rig.init_sequence(sample_tilt=True)
        hops_ = rig.hop(hops, change=change, seed=seed, pattern=pattern, sample_tilt=True)
        end = rig.robot.base_pose()[0]
        return (init, hops_, rig.upright_share(), rig.upside_down(),
                math.hypot(end[0] - start[0], end[1] - start[1]))
    finally:
        rig.close()


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--hops', type=int, default=15)
    parser.add_argument('--drift-seconds', type=float, default=60.0)
    parser.add_argument('--changes', type=float, nargs='*', default=[0.2, 0.45, 0.7])
    parser.add_argument('--patterns', nargs='*', default=list(HOP_PATTERNS),
                        choices=HOP_PATTERNS)
    parser.add_argument('--friction', type=float, default=None,
                        help='add <dynamics friction> (N m) to joints without <dynamics>')
    parser.add_argument('--check-every', type=float, default=CHECK_EVERY,
                        help='s between arrival checks of the mover (course: 0.2)')
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.ERROR)
    xml = gurdy_urdf_text()
    if args.friction is not None:
        xml = with_joint_friction(xml, args.friction)
    print('model: %s%s, arrival checks every %.3f s' % (
        'urdf/gurdy.urdf',
        '' if args.friction is None else ' + joint friction %g N m' % args.friction,
        args.check_every))
    kw = dict(urdf_xml=xml, check_every=args.check_every)
    h, v, tilt = standing_drift(args.drift_seconds, **kw)
    print('standing %.0f s: horizontal drift %.3f mm, vertical %.3f mm, tilt %.2f deg'
          % (args.drift_seconds, h, v, tilt))
    for label, m in step_responses(**kw).items():
        print('step %-22s arrived=%s in %.3f s (worst %s %.3f rad)'
              % (label, m.arrived, m.duration, m.worst_joint, m.worst_error))
    for pattern in args.patterns:
        for c in args.changes:
            init, hops, upright, flipped, dist = hop_session(args.hops, change=c,
                                                             pattern=pattern, **kw)
            moves = init + hops
            print('hop %s c=%.2f: %d/%d moves arrived, max %.3f s, mean %.3f s, upright %.1f '
                  '%%, upside down at end: %s, travelled %.3f m'
                  % (pattern, c, sum(m.arrived for m in moves), len(moves),
                     max(m.duration for m in moves), sum(m.duration for m in moves) / len(moves),
                     100 * upright, flipped, dist))
    return 0


if __name__ == '__main__':
    sys.exit(main())
