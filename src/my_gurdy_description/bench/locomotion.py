"""The locomotion benchmarks in one run (ROS-free, the real simulation): fall recovery over 20 poses
(bench/fall.py), walking in 8 directions and turning with yaw joints (the model
gurdy_walk.launch starts), then the base model's walking for comparison (bench/walk.py), and
10 jumps on the jump model (bench/jump.py).

    python3 -m my_gurdy_description.bench.locomotion [--quick]
"""
import argparse
import logging
import os
import sys

from . import fall as bench_fall, jump as bench_jump, walk as bench_walk


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('--quick', action='store_true',
                        help='8 fall poses, 10 s per walking direction, 10 jumps')
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.ERROR)
    falls = bench_fall.run_bench(8 if args.quick else 20)
    print('\n'.join(bench_fall.report(falls, 10.0)))
    seconds = 10.0 if args.quick else 30.0
    for yaw_joints, name in ((True, 'walk_paths_yaw.png'), (False, 'walk_paths.png')):
        print('walking, %s:' % ('yaw_joints:=true' if yaw_joints else 'base model'))
        walks, turns = bench_walk.run_bench(seconds, yaw_joints=yaw_joints)
        print('\n'.join(bench_walk.summary(walks, turns)))
        print('paths: %s' % bench_walk.plot_paths(walks, os.path.join(bench_walk.ARTIFACTS, name)))
    print('\n'.join(bench_jump.report(bench_jump.run_jumps(10))))
    return 0


if __name__ == '__main__':
    sys.exit(main())
