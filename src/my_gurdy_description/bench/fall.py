"""Fall-recovery benchmark without ROS: the walking controller of gurdy_walk.launch (the yaw_joints
model, config/control/walk_controller.yaml) standing in the ROS-free harness, its fall detection
and recovery in the control loop. Each case: /gazebo/reset_simulation, 1.5 s standing, then the
base put into a fall pose (as /gazebo/set_model_state does: teleport, zero twist). A case succeeds
when the controller has detected the fall and is back on its feet (recovery over, fall state
upright, tilt < the 'tilted' bound) within `limit` s sim of the pose being set.

    python3 -m my_gurdy_description.bench.fall [--quick] [--count 20] [--limit 10]

bench/fall_ros.py measures the same through ROS (gurdy_walk.launch, /gazebo/set_model_state,
/gurdy/fall_state).
"""
import argparse
import logging
import math
import random
import sys
from typing import List, NamedTuple

from .. import sim_math
from .walk import HarnessWalker

DROP_Z = 0.16             # m: high enough for every orientation from the stand
CHECK_EVERY = 0.02        # s sim between two looks at the controller
UPRIGHT_DEG = 30.0        # fall.yaml's 'tilted' bound


class FallCase(NamedTuple):
    name: str
    rpy: tuple


class FallResult(NamedTuple):
    case: FallCase
    detected: str            # first fallen state reported (or the state at the end)
    detect_time: float       # s from the pose being set (nan if never fallen)
    recovered: bool
    time: float              # s until back on its feet (nan if not within the limit)
    attempts: object          # recovery attempts (None: not known, through ROS)
    final_tilt: float        # deg


def fall_cases(count=20, seed=0) -> List[FallCase]:
    """Upside down at 4 headings, on the side at 6 headings (every 60 deg: each leg and each gap
    between two legs down), then random tilts (30..180 deg about a random horizontal axis)."""
    cases = [FallCase('upside_down yaw %d' % y, (math.pi, 0.0, math.radians(y)))
             for y in (0, 45, 90, 135)]
    for a in range(0, 360, 60):
        cases.append(FallCase('on_side axis %d' % a, _tilt_rpy(math.radians(a), math.pi / 2)))
    rng = random.Random(seed)
    while len(cases) < count:
        axis, tilt = rng.uniform(0, 2 * math.pi), math.radians(rng.uniform(30, 180))
        cases.append(FallCase('random axis %d tilt %d' % (math.degrees(axis), math.degrees(tilt)),
                              _tilt_rpy(axis, tilt)))
    return cases[:count]


def _tilt_rpy(axis, angle):
    """rpy of a rotation by `angle` about the horizontal axis at heading `axis`."""
    s = math.sin(angle / 2)
    q = (math.cos(axis) * s, math.sin(axis) * s, 0.0, math.cos(angle / 2))
    return sim_math.rpy_from_quaternion(q)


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


def run_case(walker, case, limit=10.0) -> FallResult:
    walker.reset()
    robot, controller = walker.harness.robot, walker.controller
    robot.set_base_pose((0.0, 0.0, DROP_Z), case.rpy)
    robot.set_base_twist((0, 0, 0), (0, 0, 0))
    watch = Watch(controller.fall.config.recovery.fallen_states, walker.harness.time)
    end = walker.harness.time + limit
    while walker.harness.time < end - 1e-9:
        walker.harness.run(CHECK_EVERY)
        if watch.update(walker.harness.time, controller.fall.state, controller.recovering):
            break
    attempts = controller.fall.machine.attempt if watch.detected else 0
    return watch.result(case, controller.fall.state, attempts, walker.pose()[3])


def run_bench(count=20, limit=10.0, seed=0):
    walker = HarnessWalker(yaw_joints=True)
    try:
        return [run_case(walker, c, limit) for c in fall_cases(count, seed)]
    finally:
        walker.close()


def report(results, limit):
    lines = []
    for r in results:
        lines.append('fall %-28s detected %-11s at %4.1f s  %s  attempts %s  final tilt %5.1f deg'
                     % (r.case.name, r.detected, r.detect_time,
                        ('upright at %4.1f s' % r.time) if r.recovered else 'NOT RECOVERED     ',
                        '-' if r.attempts is None else r.attempts, r.final_tilt))
    ok = sum(r.recovered for r in results)
    times = [r.time for r in results if r.recovered]
    lines.append('fall recovery: %d/%d upright within %.0f s sim (%.0f %%, goal >= 90 %%), '
                 'mean %.1f s, max %.1f s' % (ok, len(results), limit, 100.0 * ok / len(results),
                                               sum(times) / len(times) if times else math.nan,
                                               max(times) if times else math.nan))
    return lines


def rows(results, limit):
    """[(figure, value)] of a run, for the side-by-side table of bench/behaviours.py."""
    times = [r.time for r in results if r.recovered]
    return [('fall recovery', '%d/%d within %.0f s, mean %.1f s, max %.1f s' % (
        len(times), len(results), limit, sum(times) / len(times) if times else math.nan,
        max(times) if times else math.nan))]


def parse_args(argv, description=None, parser=None):
    parser = parser or argparse.ArgumentParser(description=description)
    parser.add_argument('--quick', action='store_true', help='8 cases instead of 20')
    parser.add_argument('--count', type=int, default=20, help='fall poses')
    parser.add_argument('--limit', type=float, default=10.0, help='s sim per case')
    parser.add_argument('--seed', type=int, default=0, help='seed of the random tilts')
    args = parser.parse_args(argv)
    if args.quick:
        args.count = 8
    return args


def main(argv=None):
    args = parse_args(argv, 'Fall recovery without ROS: the walking controller standing, Gurdy '
                      'put into fall poses, back on its feet within the limit.')
    logging.basicConfig(level=logging.ERROR)
    print('\n'.join(report(run_bench(args.count, args.limit, args.seed), args.limit)))
    return 0


if __name__ == '__main__':
    sys.exit(main())
