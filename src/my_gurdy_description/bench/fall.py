"""Fall-recovery benchmark (ROS-free, the real simulation): Gurdy standing, set into a fall pose
(as /gazebo/set_model_state does: teleport, zero twist), then the gurdy_fall_monitor core
(gait/fall.py: FallClassifier fed at the IMU's 10 Hz, RecoveryMachine at 50 Hz) drives the six
course position controllers. A case succeeds when the monitor is idle again and upright (tilt
< the 'tilted' bound) within `limit` s sim of the pose being set.

    python3 -m my_gurdy_description.bench.fall [--quick] [--limit 10]
"""
import argparse
import logging
import math
import random
import sys
from typing import List, NamedTuple

from .. import sim_math
from ..gait.fall import FallClassifier, RecoveryMachine, load_fall_config
from ..sim.rig import GurdyRig

IMU_PERIOD = 0.1          # s: /gurdy/imu/data at 10 Hz
MONITOR_PERIOD = 0.02     # s: the monitor's update timer
STAND = (-1.55, -1.55)    # the pose Gurdy stands in when it is knocked over
DROP_Z = 0.16             # m: high enough for every orientation with the legs in STAND


class FallCase(NamedTuple):
    name: str
    rpy: tuple


class FallResult(NamedTuple):
    case: FallCase
    detected: str            # first fallen state reported (or the state at the end)
    detect_time: float       # s from the pose being set (nan if never fallen)
    recovered: bool
    time: float              # s until idle and upright (nan if not within the limit)
    attempts: int
    final_tilt: float        # deg


def fall_cases(count=20, seed=0) -> List[FallCase]:
    """Upside down at 4 headings, on the side at 6 headings (every 60 deg: each leg and each gap
    between two legs down), then random tilts (30..180 deg about a random horizontal axis)."""
    cases = [FallCase('upside_down yaw %d' % y, (math.pi, 0.0, math.radians(y)))
             for y in (0, 45, 90, 135)]
    for a in range(0, 360, 60):
        axis = math.radians(a)      # roll 90 deg about a horizontal axis at `a`
        cases.append(FallCase('on_side axis %d' % a, _tilt_rpy(axis, math.pi / 2)))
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


def run_case(case, config, limit=10.0, rig=None) -> FallResult:
    own = rig is None
    rig = rig or GurdyRig()
    try:
        rig.world.reset_simulation()       # every case from the same state, independent of order
        stand = {j: v for j, v in zip(rig.controllers, _stand_targets(rig))}
        rig.robot.set_joint_positions(stand)
        rig.restart_controllers()
        rig.command(stand)
        rig.robot.set_base_pose((0.0, 0.0, DROP_Z), case.rpy)
        rig.robot.set_base_twist((0, 0, 0), (0, 0, 0))
        classifier = FallClassifier(config.classifier)
        machine = RecoveryMachine(config.recovery)
        t0 = rig.world.time
        detected, detect_time, state, done_at = None, math.nan, None, math.nan
        ticks = int(round(limit / MONITOR_PERIOD))
        every_imu = int(round(IMU_PERIOD / MONITOR_PERIOD))
        for k in range(ticks + 1):
            t = rig.world.time - t0
            if k % every_imu == 0:
                state = classifier.update(rig.robot.base_pose()[1], t)
            if detected is None and state in config.recovery.fallen_states:
                detected, detect_time = state, t
            targets = machine.update(t, state)
            if targets:
                rig.command(targets)
            if k and machine.phase == 'idle' and state == 'upright':   # (a small tilt may land upright)
                done_at = t
                break
            rig.run(MONITOR_PERIOD)
        tilt = math.degrees(rig.tilt())
        ok = not math.isnan(done_at) and tilt < config.classifier.bounds_deg[0]
        return FallResult(case, detected or state, detect_time, ok, done_at if ok else math.nan,
                          machine.attempt if detected else 0, tilt)
    finally:
        if own:
            rig.close()


def _stand_targets(rig):
    return [STAND[0] if name.startswith('head_upperleg') else STAND[1] for name in rig.controllers]


def run_bench(count=20, limit=10.0, seed=0, config=None):
    config = config or load_fall_config()
    rig = GurdyRig()
    try:
        return [run_case(c, config, limit, rig) for c in fall_cases(count, seed)]
    finally:
        rig.close()


def report(results, limit):
    lines = []
    for r in results:
        lines.append('fall %-28s detected %-11s at %4.1f s  %s  attempts %d  final tilt %5.1f deg'
                     % (r.case.name, r.detected, r.detect_time,
                        ('upright at %4.1f s' % r.time) if r.recovered else 'NOT RECOVERED     ',
                        r.attempts, r.final_tilt))
    ok = sum(r.recovered for r in results)
    times = [r.time for r in results if r.recovered]
    lines.append('fall recovery: %d/%d upright within %.0f s sim (%.0f %%, goal >= 90 %%), '
                 'mean %.1f s, max %.1f s' % (ok, len(results), limit, 100.0 * ok / len(results),
                                               sum(times) / len(times) if times else math.nan,
                                               max(times) if times else math.nan))
    return lines


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('--quick', action='store_true', help='8 cases instead of 20')
    parser.add_argument('--count', type=int, default=20)
    parser.add_argument('--limit', type=float, default=10.0, help='s sim per case')
    parser.add_argument('--seed', type=int, default=0)
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.ERROR)
    results = run_bench(8 if args.quick else args.count, args.limit, args.seed)
    print('\n'.join(report(results, args.limit)))
    return 0


if __name__ == '__main__':
    sys.exit(main())
