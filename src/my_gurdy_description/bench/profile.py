"""Where a physics step's time goes: cProfile of the stepping loop that the simulation server runs
(bench.stepping.scaled_world: N Gurdys, each with its controller manager and the controllers of
config/gurdy_control.yaml), ROS-free.

    python3 -m my_gurdy_description.bench.profile [--robots 1,8] [--steps 5000] [--write FILE]

Prints, per robot count, the functions with the most own time (per step, in microseconds) and the
share of pybullet's stepSimulation; --write also writes it as Markdown (docs/profile.md is this
output).
"""
import argparse
import cProfile
import logging
import pstats
import sys
import time

from .stepping import scaled_world

COMMAND = 'python3 -m my_gurdy_description.bench.profile --write docs/profile.md'


def profile(n_robots, steps, top=12):
    """(lines, wall seconds per step without the profiler)."""
    world, sim, _robots = scaled_world(n_robots)
    try:
        t0 = time.perf_counter()
        sim.step(steps)
        plain = (time.perf_counter() - t0) / steps
        prof = cProfile.Profile()
        prof.enable()
        sim.step(steps)
        prof.disable()
    finally:
        world.close()
    stats = pstats.Stats(prof)
    rows = []
    total = 0.0
    for (filename, line, name), (_cc, calls, own, _cum, _callers) in stats.stats.items():
        total += own
        where = name if filename == '~' else '%s:%d(%s)' % (
            filename.split('my_gurdy_description/')[-1], line, name)
        rows.append((own, calls, where))
    rows.sort(reverse=True)
    physics = sum(own for own, _c, where in rows if 'stepSimulation' in where)
    lines = ['%d robot%s: %.1f us a step without the profiler; under it %.1f us, of which '
             'stepSimulation %.0f %%' % (n_robots, '' if n_robots == 1 else 's', plain * 1e6,
                                         total / steps * 1e6, 100 * physics / total), '',
             '| own us/step | calls/step | function |', '|---:|---:|---|']
    for own, calls, where in rows[:top]:
        lines.append('| %.2f | %.1f | `%s` |' % (own / steps * 1e6, calls / steps, where))
    return lines


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('--robots', default='1,8')
    parser.add_argument('--steps', type=int, default=5000)
    parser.add_argument('--write', metavar='FILE', help='also write the summary as Markdown')
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.ERROR)
    out = ['# Profile of the stepping loop', '',
           'Regenerate with `%s` (cProfile; the profiler itself inflates the Python share, '
           'compare within one table). %d steps per robot count.' % (COMMAND, args.steps), '']
    for n in (int(v) for v in args.robots.split(',')):
        out += profile(n, args.steps) + ['']
    text = '\n'.join(out)
    print(text)
    if args.write:
        with open(args.write, 'w') as f:
            f.write(text)
    return 0


if __name__ == '__main__':
    sys.exit(main())
