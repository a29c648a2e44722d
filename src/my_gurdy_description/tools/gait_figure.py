"""The walking gait's figure (build/artifacts/walk_gait.png), from gait/walk.py's YawWalkGait (the
model gurdy_walk.launch starts): left, a top view of base_link with each foot's path over one
cycle for a commanded direction (thick = on the ground, pushing the body; thin = in the air,
swinging forward); right, which leg is in the air when, and each foot's lift.

    python3 -m my_gurdy_description.tools.gait_figure [--direction DEG] [--out PNG]
"""
import argparse
import math
import sys

from ..gait.legs import model_legs
from ..gait.walk import YawWalkGait, wave_phase
from ..gait.walk_config import load_walk_config
from ..resources import artifacts_dir
from . import figures

SAMPLES = 300


def _runs(ts, flags):
    """[(start, end)] of the time spans where flags is True."""
    spans, start = [], None
    for t, f in zip(ts, flags):
        if f and start is None:
            start = t
        elif not f and start is not None:
            spans.append((start, t))
            start = None
    if start is not None:
        spans.append((start, ts[-1]))
    return spans


def draw(direction_deg, out):
    plt = figures.pyplot()
    cfg = load_walk_config()
    legs = model_legs(yaw_joints=True)
    gait, g = YawWalkGait(cfg, legs), cfg.yaw_gait
    a = math.radians(direction_deg)
    vx, vy = g.max_speed * math.cos(a), g.max_speed * math.sin(a)
    ts = [g.period * k / SAMPLES for k in range(SAMPLES + 1)]
    fig, (top, timing) = plt.subplots(1, 2, figsize=(10, 4.6),
                                      gridspec_kw={'width_ratios': [1, 1.3]})
    for row, leg in enumerate(g.order):
        feet = [gait.foot(leg, t, vx, vy) for t in ts]
        swing = [wave_phase(g.period, g.swing_share, g.order, leg, t)[0] for t in ts]
        colour = 'C%d' % row
        for i in range(len(ts) - 1):
            top.plot([feet[i][0], feet[i + 1][0]], [feet[i][1], feet[i + 1][1]], color=colour,
                     ls=":" if swing[i] else "-", lw=1.5 if swing[i] else 3)
        d, hip = legs[leg].direction, legs[leg].hip_radius
        top.plot([0, hip * math.cos(d)], [0, hip * math.sin(d)], color=colour)
        top.annotate(leg, (0.5 * g.stand_radius * math.cos(d), 0.5 * g.stand_radius * math.sin(d)),
                     color=colour, ha='center', va='center')
        for start, end in _runs(ts, swing):
            timing.barh(row, end - start, left=start, color=colour, alpha=0.35)
        timing.plot(ts, [row - 0.4 + 20 * (g.stand_height - f[2]) for f in feet], color=colour)
    top.annotate('', xy=(0.04 * math.cos(a), 0.04 * math.sin(a)), xytext=(0, 0),
                 arrowprops=dict(arrowstyle='->', lw=2))
    top.set_aspect('equal')
    top.set_xlabel('x (m, base_link)')
    top.set_ylabel('y (m)')
    top.set_title('feet in base_link over one cycle, command %.0f deg\nsolid: on the ground (the '
                  'body moves the other way); thin: swing' % direction_deg, fontsize=9)
    timing.set_yticks(range(len(g.order)))
    timing.set_yticklabels(g.order)
    timing.set_xlabel('t (s)')
    timing.set_title('in the air (bars) and foot lift (lines): one leg at a time, %s;\nbefore a '
                     'leg lifts the body shifts %.0f mm away from it' % (', '.join(g.order),
                                                                       1000 * g.shift), fontsize=9)
    fig.tight_layout()
    return figures.save(fig, out)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('--direction', type=float, default=0.0)
    parser.add_argument('--out', default=artifacts_dir('walk_gait.png'))
    args = parser.parse_args(argv)
    print(draw(args.direction, args.out))
    return 0


if __name__ == '__main__':
    sys.exit(main())
