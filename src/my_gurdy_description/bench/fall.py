"""Fall-recovery benchmark without ROS: the walking controller of gurdy_walk.launch (the yaw_joints
model, config/control/walk_controller.yaml) in the ROS-free harness, its fall detection and
recovery in the control loop. Each trial is drawn from its own seed (trial k of a run with
--seed S has seed S + k, so `--seed N --count 1` replays trial N alone):
  - /gazebo/reset_simulation, 1.5 s standing, then (2 trials in 3) walking for 0.5..3 s at a
    random cmd_vel (any direction, 0.01 m/s .. max, a random turn rate), kept up all trial long;
  - the pose: upside down (tilt 150..180 deg), on the side (tilt 70..110 deg) or any tilt
    (30..180 deg), about a horizontal axis at a random heading, at a random yaw;
  - the legs (1 trial in 2) teleported to random positions within their limits (as
    /gazebo/set_model_configuration), else as the gait left them (mid-gait);
  - dropped: the pose set (as /gazebo/set_model_state: teleport, zero twist) with the lowest
    point of the robot 0..0.3 m above the ground.
A trial succeeds when the controller is back on its feet (recovery over, fall state upright,
tilt < the 'tilted' bound) within `limit` s sim of the pose being set; the failed ones are
printed with their seed.

    python3 -m my_gurdy_description.bench.fall [--quick] [--count 200] [--limit 10] [--seed 0]

bench/fall_ros.py runs the same trials through ROS (gurdy_walk.launch, /gazebo/set_model_state,
/gazebo/set_model_configuration, /gurdy/fall_state).
"""
import argparse
import logging
import math
import random
import sys
from typing import NamedTuple, Optional

import pybullet as p

from .. import sim_math
from .walk import HarnessWalker

CHECK_EVERY = 0.02        # s sim between two looks at the controller
UPRIGHT_DEG = 30.0        # fall.yaml's 'tilted' bound
MAX_DROP = 0.3            # m, lowest point of the robot above the ground when the pose is set
KINDS = (('upside_down', 150.0, 180.0), ('on_side', 70.0, 110.0), ('any', 30.0, 180.0))
COUNT, QUICK_COUNT = 200, 20
KEPT_PACE = 0.9           # sim s / wall s at or above which a real-time trial kept real time


class FallTrial(NamedTuple):
    seed: int
    kind: str
    axis: float              # deg, heading of the horizontal tilt axis
    tilt: float              # deg
    yaw: float               # deg, heading before the tilt
    walk: Optional[tuple]    # (vx, vy, wz, seconds) walked before the fall, or None: standing
    legs: Optional[tuple]    # ((joint, position), ...) set with the pose, or None: as they are
    drop: float              # m

    @property
    def name(self):
        return '%s tilt %3.0f axis %3.0f yaw %3.0f %s %s drop %.2f' % (
            self.kind, self.tilt, self.axis, self.yaw,
            'walking' if self.walk else 'standing', 'random legs' if self.legs else 'gait legs',
            self.drop)

    @property
    def orientation(self):
        """Quaternion: the yaw, then the tilt about the horizontal axis (world frame)."""
        a, s = math.radians(self.axis), math.sin(math.radians(self.tilt) / 2)
        tilt = (math.cos(a) * s, math.sin(a) * s, 0.0, math.cos(math.radians(self.tilt) / 2))
        return sim_math.quaternion_multiply(tilt, sim_math.quaternion_from_rpy(
            0.0, 0.0, math.radians(self.yaw)))


class FallResult(NamedTuple):
    case: FallTrial
    detected: str            # first fallen state reported (or the state at the end)
    detect_time: float       # s from the pose being set (nan if never fallen)
    recovered: bool
    time: float              # s until back on its feet (nan if not within the limit)
    attempts: object          # recovery attempts (None: not known, through ROS)
    final_tilt: float        # deg
    pace: Optional[float] = None   # sim s / wall s of the trial at real time (None: stepped)


def leg_joints(legs):
    """[(joint name, lower, upper)] of every leg joint the recovery may find anywhere."""
    out = []
    for leg in legs:
        for role in ('yaw', 'upper', 'lower'):
            joint = leg.joint(role)
            if joint is not None:
                out.append((joint.name, joint.lower, joint.upper))
    return out


def fall_trial(seed, joints, max_velocity, max_yaw_rate) -> FallTrial:
    """Trial `seed` (see the module docstring); `joints` from leg_joints()."""
    rng = random.Random(seed)
    kind, low, high = KINDS[rng.choice((0, 0, 1, 1, 2))]
    axis, tilt, yaw = rng.uniform(0, 360), rng.uniform(low, high), rng.uniform(-180, 180)
    walk = None
    if rng.random() < 2 / 3:
        speed, heading = rng.uniform(0.01, max_velocity), rng.uniform(0, 2 * math.pi)
        walk = (speed * math.cos(heading), speed * math.sin(heading),
                rng.uniform(-max_yaw_rate, max_yaw_rate) * rng.choice((0, 1)),
                round(rng.uniform(0.5, 3.0), 1))
    legs = None
    if rng.random() < 0.5:
        legs = tuple((name, rng.uniform(lo, hi)) for name, lo, hi in joints)
    return FallTrial(seed, kind, axis, tilt, yaw, walk, legs, rng.uniform(0.0, MAX_DROP))


def fall_trials(count, seed, joints, max_velocity, max_yaw_rate):
    return [fall_trial(seed + k, joints, max_velocity, max_yaw_rate) for k in range(count)]


def drop_height(robot, trial):
    """Base z putting the robot's lowest point `trial.drop` above the ground (z = 0) in the
    trial's orientation with the joints where they are: measured on `robot` (left so posed)."""
    robot.set_base_pose((0.0, 0.0, 1.0), trial.orientation)
    cid, body = robot.client, robot.body_id
    lowest = min(p.getAABB(body, i, physicsClientId=cid)[0][2]
                 for i in robot.link_index.values())
    return 1.0 - lowest + trial.drop


class Watch:
    """What a fall case reports, from the fall state and recovering flag as they change."""

    def __init__(self, fallen_states, t0):
        self.fallen_states, self.t0 = fallen_states, t0
        self.detected, self.detect_time, self.done_at = None, math.nan, math.nan
        self.seen_recovering = False

    def update(self, t, state, recovering):
        if self.detected is None and state in self.fallen_states:
            self.detected, self.detect_time = state, t - self.t0
        self.seen_recovering |= recovering
        if (self.seen_recovering and not recovering and state == 'upright'
                and math.isnan(self.done_at)):
            self.done_at = t - self.t0
        elif self.detected is None and not recovering and state == 'upright' \
                and t - self.t0 > 1.0 and math.isnan(self.done_at):
            self.done_at = t - self.t0        # a small tilt that landed on its feet
        return not math.isnan(self.done_at)

    def result(self, case, state, attempts, tilt):
        ok = not math.isnan(self.done_at) and tilt < UPRIGHT_DEG
        return FallResult(case, self.detected or state, self.detect_time, ok,
                          self.done_at if ok else math.nan, attempts, tilt)


class FallBench:
    """The walking controller in the harness (bench/walk.py's HarnessWalker) and its trials."""

    def __init__(self):
        self.walker = HarnessWalker(yaw_joints=True)
        self.joints = leg_joints(self.walker.controller.legs)

    def trials(self, count, seed):
        w = self.walker
        return fall_trials(count, seed, self.joints, w.max_velocity, w.max_yaw_rate)

    def run_case(self, trial, limit=10.0) -> FallResult:
        walker = self.walker
        walker.reset()
        robot, controller = walker.harness.robot, walker.controller
        command = trial.walk[:3] if trial.walk else (0.0, 0.0, 0.0)
        if trial.walk:
            walker.send(*trial.walk)
        if trial.legs:                     # else mid-gait: the joints keep their speeds
            robot.set_joint_positions(dict(trial.legs))
        z = drop_height(robot, trial)
        robot.set_base_pose((0.0, 0.0, z), trial.orientation)
        robot.set_base_twist((0, 0, 0), (0, 0, 0))
        watch = Watch(controller.fall.config.recovery.fallen_states, walker.harness.time)
        end = walker.harness.time + limit
        done = []

        def look():
            if watch.update(walker.harness.time, controller.fall.state, controller.recovering):
                done.append(True)
        while not done and walker.harness.time < end - 1e-9:
            walker.send(*command, seconds=CHECK_EVERY * 5, each=None)
            look()
        attempts = controller.fall.machine.attempt if watch.detected else 0
        return watch.result(trial, controller.fall.state, attempts, walker.pose()[3])

    def close(self):
        self.walker.close()


def run_bench(count=COUNT, limit=10.0, seed=0):
    bench = FallBench()
    try:
        return [bench.run_case(t, limit) for t in bench.trials(count, seed)]
    finally:
        bench.close()


def report(results, limit, verbose=False):
    """The summary line, each failed trial with its seed, the slowest, and (verbose) all."""
    lines = []
    failed = [r for r in results if not r.recovered]
    slow = sorted((r for r in results if r.recovered), key=lambda r: -r.time)[:3]
    for r in (results if verbose else failed + slow):
        lines.append('fall seed %4d %-62s detected %-11s at %4.1f s  %s  attempts %s  final '
                     'tilt %5.1f deg%s' % (r.case.seed, r.case.name, r.detected, r.detect_time,
                                           ('upright at %4.1f s' % r.time) if r.recovered
                                           else 'NOT RECOVERED     ',
                                           '-' if r.attempts is None else r.attempts,
                                           r.final_tilt, pace_text(r.pace)))
    ok = len(results) - len(failed)
    times = [r.time for r in results if r.recovered]
    lines.append('fall recovery: %d/%d upright within %.0f s sim (%.1f %%, goal >= 99 %%), '
                 'mean %.1f s, max %.1f s' % (ok, len(results), limit, 100.0 * ok / len(results),
                                               sum(times) / len(times) if times else math.nan,
                                               max(times) if times else math.nan))
    paces = [r.pace for r in results if r.pace is not None]
    if paces:
        lines.append('fall recovery: the loop kept real time (factor >= %.1f) in %d/%d trials, '
                     'lowest factor %.2f' % (KEPT_PACE, sum(p >= KEPT_PACE for p in paces),
                                             len(paces), min(paces)))
    if failed:
        lines.append('fall recovery: replay a failed trial with --seed N --count 1: N in %s'
                     % ' '.join(str(r.case.seed) for r in failed))
    return lines


def pace_text(pace):
    """A trial's real-time factor, and whether the loop kept real time in it (a trial lost
    while the loop fell behind tells of the machine's load, not of the recovery)."""
    if pace is None:
        return ''
    return '  real-time factor %.2f%s' % (pace, '' if pace >= KEPT_PACE else ' (behind)')


def rows(results, limit):
    """[(figure, value)] of a run, for the side-by-side table of bench/behaviours.py."""
    times = [r.time for r in results if r.recovered]
    failed = [str(r.case.seed) for r in results if not r.recovered]
    return [('fall recovery', '%d/%d within %.0f s, mean %.1f s, max %.1f s%s' % (
        len(times), len(results), limit, sum(times) / len(times) if times else math.nan,
        max(times) if times else math.nan, (', failed seeds ' + ' '.join(failed)) if failed
        else ''))]


def parse_args(argv, description=None, parser=None, count=COUNT):
    parser = parser or argparse.ArgumentParser(description=description)
    parser.add_argument('--quick', action='store_true', help='%d trials' % QUICK_COUNT)
    parser.add_argument('--count', type=int, default=count, help='trials')
    parser.add_argument('--limit', type=float, default=10.0, help='s sim per trial')
    parser.add_argument('--seed', type=int, default=0, help='seed of the first trial (trial k: '
                        'seed + k; --seed N --count 1 replays trial N)')
    parser.add_argument('--verbose', action='store_true', help='a line per trial')
    args = parser.parse_args(argv)
    if args.quick:
        args.count = min(args.count, QUICK_COUNT)
    if args.count < 1:
        parser.error('--count must be >= 1')
    return args


def main(argv=None):
    args = parse_args(argv, 'Fall recovery without ROS: the walking controller, Gurdy dropped '
                      'in seeded fall poses, back on its feet within the limit.')
    logging.basicConfig(level=logging.ERROR)
    print('\n'.join(report(run_bench(args.count, args.limit, args.seed), args.limit,
                           args.verbose)))
    return 0


if __name__ == '__main__':
    sys.exit(main())
