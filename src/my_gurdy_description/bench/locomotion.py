"""The behaviour benchmarks without ROS, in one run: the controllers users run, in the ROS-free
harness (sim/harness.py): fall recovery over 200 seeded trials (bench/fall.py), walking with yaw
joints at 0.01, 0.02, 0.03 m/s and max speed in 8 directions and turning both ways, the base
model's turn on the spot (bench/walk.py), and 10 jumps on the jump model
(bench/jump.py). bench/behaviours.py measures the same through ROS.

    python3 -m my_gurdy_description.bench.locomotion [--quick]
"""
import argparse
import logging
import sys

from ..resources import artifacts_dir

from . import fall as bench_fall, jump as bench_jump, walk as bench_walk


def main(argv=None):
    parser = argparse.ArgumentParser(description='The behaviour benchmarks without ROS: fall '
                                     'recovery, walking and turning, jumping.')
    parser.add_argument('--quick', action='store_true',
                        help='%d fall trials, 10 s per walking case in 4 directions, 4 jumps'
                        % bench_fall.QUICK_COUNT)
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.ERROR)
    falls = bench_fall.run_bench(bench_fall.QUICK_COUNT if args.quick else bench_fall.COUNT)
    print('\n'.join(bench_fall.report(falls, 10.0)))
    seconds, directions = (10.0, 4) if args.quick else (30.0, 8)
    print('walking, yaw_joints:=true (gurdy_walk.launch\'s model):')
    walks, turns, top = bench_walk.run_bench(seconds, directions=directions)
    print('\n'.join(bench_walk.summary(walks, turns, top)))
    print('paths: %s' % bench_walk.plot_paths(walks, artifacts_dir('walk_paths.png')))
    print('turning on the spot, the base model:')
    print('\n'.join(bench_walk.report_turns(bench_walk.run_bench(seconds, yaw_joints=False)[1])))
    print('\n'.join(bench_jump.report(bench_jump.run_jumps(4 if args.quick else 10))))
    return 0


if __name__ == '__main__':
    sys.exit(main())
