"""The behaviour benchmarks through ROS, in fast mode and at real time, figures side by side:
walking (bench/walk_ros.py: 8 directions x 30 s at 0.01, 0.02, 0.03 m/s and max speed,
turning both ways), fall recovery (bench/fall_ros.py: bench/fall.py's seeded trials, the first
20 of its 200 by default, --count 200 for all: ~35 min at real time) and jumping
(bench/jump_ros.py: 10 jumps), each in its own process with its own master. The
controllers run in the simulator's control loop, so the two modes should give the same figures
within noise; fast mode is stepped with /gazebo/step_physics at real_time_factor 0, and the
speed is printed against raw pybullet stepping of Gurdy measured in the same run.

    python3 -m my_gurdy_description.bench.behaviours [--modes fast real] [--quick]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

from my_gurdy_description.bench import stepping
from my_gurdy_description.bench.ros_bench import mode_name


def run_child(module, args, mode):
    """Run tools/<module>.py in its own process (its output passed through); its figures."""
    with tempfile.TemporaryDirectory() as tmp:
        rows = os.path.join(tmp, 'rows.json')
        command = [sys.executable, '-m', 'my_gurdy_description.bench.' + module, '--mode', mode,
                   '--rows', rows] + args
        code = subprocess.call(command)
        if code != 0 or not os.path.exists(rows):
            raise RuntimeError('%s failed (exit %d)' % (' '.join(command[2:]), code))
        with open(rows) as f:
            return json.load(f)


def run_mode(mode, args):
    """[(figure, value)] of one mode: walking, fall recovery, jumping, speed."""
    raw = stepping.measure(steps=5000, repeat=1)
    walk = ['--seconds', str(args.seconds), '--directions', str(args.directions),
            '--speeds'] + args.speeds
    results = [run_child('walk_ros', walk, mode),
               run_child('fall_ros', ['--count', str(args.count)], mode),
               run_child('jump_ros', ['--jumps', str(args.jumps)], mode)]
    rows = [tuple(r) for result in results for r in result['rows']]
    sim, wall = sum(r['sim'] for r in results), sum(r['wall'] for r in results)
    rows.append(('speed', '%.0f s sim in %.0f s wall: %.1fx real time (raw pybullet stepping of '
                          'Gurdy: %.0fx)' % (sim, wall, sim / wall, raw['raw'] * raw['time_step'])))
    return rows


def side_by_side(modes, tables):
    names = [mode_name(m == 'fast') for m in modes]
    figures = [dict(rows) for rows in tables]
    keys = [k for k, _ in tables[0]]
    width = max(len(k) for k in keys) + 2
    cols = [max(len(n), *(len(f.get(k, '')) for k in keys)) + 2 for n, f in zip(names, figures)]
    out = ['behaviours through ROS, %s:' % ' vs '.join(names),
           ''.ljust(width) + ''.join(n.ljust(c) for n, c in zip(names, cols))]
    for k in keys:
        out.append(k.ljust(width) + ''.join(f.get(k, '').ljust(c) for f, c in zip(figures, cols)))
    return out


def main(argv=None):
    parser = argparse.ArgumentParser(description='The behaviour benchmarks through ROS (walking, '
                                     'fall recovery, jumping) in fast mode and at real time, '
                                     'side by side.')
    parser.add_argument('--modes', nargs='+', choices=('fast', 'real'), default=['fast', 'real'])
    parser.add_argument('--quick', action='store_true',
                        help='10 s per walking case in 4 directions, 8 fall trials, 4 jumps')
    parser.add_argument('--seconds', type=float, default=30.0, help='s sim per walking case')
    parser.add_argument('--speeds', nargs='+', default=['0.01', '0.02', '0.03', 'max'],
                        help="commanded walking speeds in m/s ('max': linear/x/max_velocity)")
    parser.add_argument('--directions', type=int, default=8, help='walking directions')
    parser.add_argument('--count', type=int, default=20,
                        help='fall trials (seeds 0 .. count - 1 of bench_fall; 200: all)')
    parser.add_argument('--jumps', type=int, default=10, help='jumps in a row')
    args = parser.parse_args(argv)
    if args.quick:
        args.seconds, args.directions, args.count, args.jumps = 10.0, 4, 8, 4
    try:
        tables = [run_mode(mode, args) for mode in args.modes]
    except RuntimeError as exc:
        print('bench_behaviours: %s' % exc, file=sys.stderr)
        return 1
    print('\n'.join(side_by_side(args.modes, tables)))
    return 0


if __name__ == '__main__':
    sys.exit(main())
