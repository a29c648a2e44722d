"""The wave gait's figure (build/artifacts/walk_gait.png): for one commanded direction, each
leg's foot radius and lift over two cycles (shaded = in the air), from gait/walk.py.

    python3 -m my_gurdy_description.tools.gait_figure [--direction DEG] [--out PNG]
"""
import argparse
import math
import os
import sys

from ..gait.walk import WalkGait, load_walk_config
from .bench_walk import ARTIFACTS


def draw(direction_deg, out):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    cfg = load_walk_config()
    gait = WalkGait(cfg)
    a = math.radians(direction_deg)
    v = (cfg.max_speed * math.cos(a), cfg.max_speed * math.sin(a))
    ts = [k * cfg.period / 100 for k in range(201)]
    fig, axes = plt.subplots(len(cfg.legs), 1, sharex=True, figsize=(7, 5))
    for ax, leg in zip(axes, cfg.legs):
        feet = [gait.foot(leg, t, *v) for t in ts]
        ax.plot(ts, [1000 * (f[0] - cfg.stand_radius) for f in feet], label='radius - stand (mm)')
        ax.plot(ts, [1000 * (cfg.stand_height - f[1]) for f in feet], label='lift (mm)')
        for t in ts:
            if gait.leg_phase(leg, t)[0]:
                ax.axvspan(t, t + cfg.period / 100, color='0.85', lw=0)
        ax.set_ylabel('%s (%+.0f deg)' % (leg, math.degrees(cfg.legs[leg])), fontsize=8)
    axes[0].legend(fontsize=7, loc='upper right')
    axes[0].set_title('wave gait, command %.0f deg at %.2f m/s: grey = leg in the air; in stance a '
                      'leg\nmoves inward (legs ahead pull, legs behind push)' % (direction_deg,
                                                                                 cfg.max_speed),
                      fontsize=9)
    axes[-1].set_xlabel('t (s)')
    os.makedirs(os.path.dirname(out), exist_ok=True)
    fig.savefig(out, dpi=100)
    plt.close(fig)
    return os.path.normpath(out)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--direction', type=float, default=90.0)
    parser.add_argument('--out', default=os.path.join(ARTIFACTS, 'walk_gait.png'))
    args = parser.parse_args(argv)
    print(draw(args.direction, args.out))
    return 0


if __name__ == '__main__':
    sys.exit(main())
