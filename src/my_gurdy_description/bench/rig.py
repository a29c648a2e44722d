"""A measuring rig for the simulator (ROS-free): the harness (sim/harness.py: one Gurdy in a World
and its controller manager) with six effort_controllers/JointPositionController and the course's
gains, as config/gurdy_control.yaml loads them.

The moves are the joint mover's own (gait/mover.py plans them from config/gait/hop.yaml, and
gait/runner.py runs them, here on the simulation's clock): the rig adds no gait of its own, it
measures. Used by the physics tests, the benchmarks (bench/) and

    python3 -m my_gurdy_description.bench.rig [--hops 15] [--changes 0.2 0.45 0.7]

which prints the figures: standing drift, step-response times, hop statistics.
"""
import argparse
import logging
import math
import random
import sys

from .. import sim_math
from ..angles import angle_error, normalize_angle
from ..gait.config import load_gait_config, load_poses
from ..gait.joints import JointTable
from ..gait.legs import LegMap
from ..gait.mover import Move, MovePlanner
from ..gait.runner import run_move
from ..description import urdf_edit
from ..resources import gurdy_urdf_text
from ..sim.harness import Harness
from ..timing import steps_in

COURSE_PID = {'p': 3.0, 'i': 1.0, 'd': 0.0}
# Spawn height that lands Gurdy on its feet with every joint at 0: the leg map's standing height
# (the legs hanging straight down, the feet touching), plus 1 mm.
SPAWN_CLEARANCE = 0.001
# N m: joint (servo) friction that keeps the course's hop upright (see README); only applied
# when asked (with_joint_friction), the URDF's own <dynamics> otherwise.
SERVO_FRICTION = 0.05
TILT_SAMPLE = 0.01       # s of sim time between tilt samples


def spawn_z(urdf_xml):
    """Spawn height of base_link that lands this robot on its feet with every joint at 0."""
    return LegMap.from_urdf(urdf_xml).standing_height() + SPAWN_CLEARANCE


DEFAULT_SPAWN_Z = spawn_z(gurdy_urdf_text())


def with_joint_friction(urdf_xml, friction=SERVO_FRICTION):
    """The URDF with `<dynamics friction=...>` on every revolute/continuous joint that has none
    (description/urdf_edit.py)."""
    return urdf_edit.with_joint_friction(urdf_xml, friction)


with_joint_dynamics = urdf_edit.with_joint_dynamics


class GurdyRig(Harness):
    """The harness (sim/harness.py) with Gurdy and the course's position controllers, one per
    effort joint, started at time 0 (+ a tilt sampler)."""

    def __init__(self, urdf_xml=None, z=DEFAULT_SPAWN_Z, pid=None, world=None, name='gurdy',
                 joint_positions=None, control_period=None):
        self.urdf_xml = urdf_xml or gurdy_urdf_text()
        super().__init__(self.urdf_xml, name=name, pose=((0.0, 0.0, z), (0.0, 0.0, 0.0)),
                         joint_positions=joint_positions, world=world,
                         control_period=control_period)
        names = {}
        for joint in self.robot.joints.values():
            if joint.interface == 'effort':
                names[joint.name] = joint.name + '_position_controller'
                self.set_params('%s/%s' % (self.namespace, names[joint.name]), {
                    'type': 'effort_controllers/JointPositionController', 'joint': joint.name,
                    'pid': dict(pid or COURSE_PID)})
        self.load(*names.values())
        self.manager.switch_now(list(names.values()), [], self.world.time)
        self.controllers = {j: self.controller(c) for j, c in names.items()}
        self.samples = []          # (time, tilt) while sampling

    def restart_controllers(self):
        self.manager.restart_now(self.world.time)

    def command(self, targets):
        for joint, value in targets.items():
            self.controllers[joint].set_command(value)

    def positions(self):
        """{joint: rad} of the commanded joints, as the controllers last read them."""
        return {name: self.robot.joints[name].position for name in self.controllers}

    def tilt(self):
        """Angle (rad) between base_link's Z axis and the world's."""
        return sim_math.tilt_from_quaternion(self.robot.base_pose()[1])

    def errors(self, targets):
        joints = self.robot.joints
        return {j: angle_error(joints[j].position, v) for j, v in targets.items()}

    def run(self, seconds, sample_tilt=False):
        """Step `seconds` of sim time; with sample_tilt, record the tilt every TILT_SAMPLE s."""
        self._steps(steps_in(seconds, self.world.time_step), sample_tilt)

    def _steps(self, steps, sample_tilt):
        if not sample_tilt:
            self.sim.step(steps)
            return
        every = max(1, steps_in(TILT_SAMPLE, self.world.time_step))
        for _ in range(steps):
            self.sim.step(1)
            if self.world.steps % every == 0:
                self.samples.append((self.world.time, self.tilt()))

    # ------------------------------------------------------------------ the mover's moves
    def planner(self, gait=None, poses=None):
        """The joint mover's MovePlanner for this rig's joints (config/gait/hop.yaml)."""
        table = JointTable.from_description(
            self.urdf_xml, {c.name: {'joint': j} for j, c in self.controllers.items()}, 'the rig')
        return MovePlanner(table, gait or load_gait_config(), load_poses() if poses is None
                           else poses)

    def run_moves(self, moves, tolerance=None, timeout=None, move_period=None, sample_tilt=False,
                  run=None):
        """Run the mover's Moves (gait/runner.py) on the sim clock; arrival is checked at every
        physics step (the measurement), hand-over and resends as the mover's config says
        (`run`, default config/gait/hop.yaml's). Returns the MoveResults."""
        run = run or load_gait_config().run
        dt = self.world.time_step
        results = []
        for move in moves:
            results.append(run_move(
                move, self.positions, self.command, lambda: self.world.time,
                lambda s: self._steps(max(1, steps_in(s, dt)), sample_tilt),
                timeout=run.timeout if timeout is None else timeout,
                tolerance=run.tolerance if tolerance is None else tolerance,
                check_period=dt, resend_period=1.0 / run.resend_rate,
                move_period=run.move_period if move_period is None else move_period))
        return results

    def upright_share(self, limit_deg=30.0):
        if not self.samples:
            return 1.0
        ok = sum(1 for _, tilt in self.samples if math.degrees(tilt) < limit_deg)
        return ok / len(self.samples)

    def upside_down(self):
        return math.degrees(self.tilt()) > 90.0


# --------------------------------------------------------------------------------- figures
def standing_drift(seconds=60.0, settle=2.0, **kw):
    """(horizontal drift mm, vertical drift mm, tilt deg, yaw drift deg) over `seconds` after
    `settle`, joints held at 0."""
    rig = GurdyRig(**kw)
    try:
        rig.run(settle)
        p0, q0 = rig.robot.base_pose()
        rig.run(seconds)
        p1, q1 = rig.robot.base_pose()
        yaw = sim_math.rpy_from_quaternion(q1)[2] - sim_math.rpy_from_quaternion(q0)[2]
        return (1000 * math.hypot(p1[0] - p0[0], p1[1] - p0[1]), 1000 * (p1[2] - p0[2]),
                math.degrees(rig.tilt()),
                math.degrees(normalize_angle(yaw)))
    finally:
        rig.close()


def step_cases(roles):
    """The course-range steps, by label, from the mover's roles {role: joint names}."""
    upper, lower = roles['upper'], roles['lower']
    return {'%s 0 -> -1.0' % upper[0]: {upper[0]: -1.0},
            'all upper 0 -> -1.55': {j: -1.55 for j in upper},
            'all lower 0 -> -1.55': {j: -1.55 for j in lower}}


def step_response(targets, timeout=2.0, hold=0.5, **kw):
    """(MoveResult, worst error rad after holding `hold` s more) of one step from a freshly
    settled standing rig."""
    rig = GurdyRig(**kw)
    try:
        rig.run(0.5)
        (result,) = rig.run_moves([Move('step', dict(targets))], timeout=timeout, move_period=0.0)
        rig.run(hold)
        return result, max(rig.errors(targets).values())
    finally:
        rig.close()


def hop_session(hops=15, change=None, seed=0, move_period=None, **kw):
    """(init results, hop results, upright share, ended upside down, distance m) of the mover's
    init + hop sequence (angle change `change`, or drawn with `seed`)."""
    rig = GurdyRig(**kw)
    try:
        planner = rig.planner()
        rig.run(0.5)
        start = rig.robot.base_pose()[0]
        init = rig.run_moves(planner.init(), move_period=move_period, sample_tilt=True)
        c = planner.angle_change(random.Random(seed)) if change is None else change
        hops_ = rig.run_moves(planner.hop(hops, c), move_period=move_period, sample_tilt=True)
        end = rig.robot.base_pose()[0]
        return (init, hops_, rig.upright_share(), rig.upside_down(),
                math.hypot(end[0] - start[0], end[1] - start[1]))
    finally:
        rig.close()


def build_parser():
    parser = argparse.ArgumentParser(
        prog='python3 -m my_gurdy_description.bench.rig',
        description='Measure Gurdy in the simulator without ROS: the drift while standing, the '
                    "arrival times of the course's steps, and the joint mover's init and hop "
                    'sequence for several angle changes.')
    parser.add_argument('--hops', type=int, default=15, help='Hop moves per session (15).')
    parser.add_argument('--drift-seconds', type=float, default=60.0,
                        help='Sim seconds of standing for the drift figure (60).')
    parser.add_argument('--changes', type=float, nargs='*', default=[0.2, 0.45, 0.7],
                        help='Hop angle changes c in rad, one session each.')
    parser.add_argument('--friction', type=float, default=None,
                        help='Add <dynamics friction> (N m) to the joints that have none.')
    parser.add_argument('--move-period', type=float, default=None,
                        help='Seconds between hand-overs of arrived moves (default: '
                             "config/gait/hop.yaml's run.move_period).")
    return parser


def main(argv=None):
    args = build_parser().parse_args(argv)
    logging.basicConfig(level=logging.ERROR)
    xml = gurdy_urdf_text()
    if args.friction is not None:
        xml = with_joint_friction(xml, args.friction)
    run = load_gait_config().run
    period = run.move_period if args.move_period is None else args.move_period
    print('model: urdf/gurdy.urdf%s, moves hand over every %.3f s' % (
        '' if args.friction is None else ' + joint friction %g N m' % args.friction, period))
    kw = dict(urdf_xml=xml)
    h, v, tilt, yaw = standing_drift(args.drift_seconds, **kw)
    print('standing %.0f s: horizontal drift %.3f mm, vertical %.3f mm, tilt %.2f deg, yaw drift '
          '%+.3f deg' % (args.drift_seconds, h, v, tilt, yaw))
    rig = GurdyRig(**kw)
    roles = rig.planner().roles
    rig.close()
    for label, targets in step_cases(roles).items():
        m, _ = step_response(targets, **kw)
        worst = m.missed[0] if m.missed else max(m.errors.values(), key=lambda e: e.error)
        print('step %-32s arrived=%s in %.3f s (worst %s %.3f rad)'
              % (label, m.arrived, m.duration, worst.joint, worst.error))
    for c in args.changes:
        init, hops, upright, flipped, dist = hop_session(args.hops, change=c,
                                                         move_period=period, **kw)
        moves = init + hops
        print('hop c=%.2f: %d/%d moves arrived, max %.3f s, mean %.3f s, upright %.1f %%, '
              'upside down at end: %s, travelled %.3f m'
              % (c, sum(m.arrived for m in moves), len(moves),
                 max(m.duration for m in moves), sum(m.duration for m in moves) / len(moves),
                 100 * upright, flipped, dist))
    return 0


if __name__ == '__main__':
    sys.exit(main())
