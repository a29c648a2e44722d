"""Walking benchmark (ROS-free, the real simulation): the gurdy_walker core (gait/walk.py) at
50 Hz on the six course position controllers, 8 commanded directions (base_link frame, max
speed), `seconds` s sim each from a settled stand. Achieved: base_link displacement (the
/gurdy/odom pose) over the run, its heading against the commanded one expressed in the world at
the start; also the yaw drift. Plot of the paths: build/artifacts/walk_paths.png.

    python3 -m my_gurdy_description.tools.bench_walk [--quick] [--seconds 30]
"""
import argparse
import logging
import math
import os
import sys
from typing import List, NamedTuple

from .. import sim_math
from ..gait.walk import WalkGait, load_walk_config
from ..sim.rig import GurdyRig

TICK = 0.02
# the checkout's build/artifacts (realpath: the workspace's package folder is made of links)
ARTIFACTS = os.path.join(os.path.dirname(os.path.realpath(__file__)), '..', '..', '..', 'build',
                         'artifacts')


class WalkResult(NamedTuple):
    direction: float          # deg, commanded (base_link at the start)
    speed: float              # m/s achieved (net displacement / time)
    heading: float            # deg, achieved (world, start frame)
    heading_error: float      # deg
    yaw_drift: float          # deg
    max_tilt: float           # deg
    path: list                # [(x, y)] every 0.1 s


def walk(rig, gait, direction_deg, seconds, speed):
    rig.world.reset_simulation()
    rig.restart_controllers()
    rig.command(gait.stand())
    rig.run(1.5)
    (x0, y0, _), q0 = rig.robot.base_pose()
    yaw0 = sim_math.rpy_from_quaternion(q0)[2]
    a = math.radians(direction_deg)
    vx, vy = speed * math.cos(a), speed * math.sin(a)
    t, path, tilt = 0.0, [(0.0, 0.0)], 0.0
    for k in range(int(round(seconds / TICK))):
        rig.command(gait.targets(t, vx, vy))
        rig.run(TICK)
        t += TICK
        if k % 5 == 4:
            (x, y, _), _ = rig.robot.base_pose()
            path.append((x - x0, y - y0))
            tilt = max(tilt, math.degrees(rig.tilt()))
    (x, y, _), q = rig.robot.base_pose()
    dx, dy = x - x0, y - y0
    heading = math.degrees(math.atan2(dy, dx) - yaw0)
    err = (heading - direction_deg + 180) % 360 - 180
    drift = math.degrees(sim_math.rpy_from_quaternion(q)[2] - yaw0)
    return WalkResult(direction_deg, math.hypot(dx, dy) / seconds, heading % 360, err,
                      (drift + 180) % 360 - 180, tilt, path)


def run_bench(seconds=30.0, directions=8, config=None) -> List[WalkResult]:
    config = config or load_walk_config()
    gait, rig = WalkGait(config), GurdyRig()
    try:
        return [walk(rig, gait, 360.0 * i / directions, seconds, config.max_speed)
                for i in range(directions)]
    finally:
        rig.close()


def report(results, speed_goal=0.03, heading_goal=15.0):
    lines = ['walk dir %3.0f deg: %.4f m/s, heading %5.1f deg (error %+6.1f), yaw drift %+6.1f deg, '
             'max tilt %4.1f deg' % (r.direction, r.speed, r.heading, r.heading_error, r.yaw_drift,
                                    r.max_tilt) for r in results]
    ok = sum(r.speed >= speed_goal and abs(r.heading_error) <= heading_goal for r in results)
    lines.append('walk: %d/%d directions meet >= %.2f m/s and <= %.0f deg heading error; speed '
                 'min %.4f mean %.4f m/s; |heading error| max %.1f deg; turning: not produced by '
                 'this gait (angular.z warned once)' % (
                     ok, len(results), speed_goal, heading_goal, min(r.speed for r in results),
                     sum(r.speed for r in results) / len(results),
                     max(abs(r.heading_error) for r in results)))
    return lines


def plot_paths(results, path):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5, 5))
    for r in results:
        xs, ys = zip(*r.path)
        line, = ax.plot(xs, ys, label='%d deg' % r.direction)
        ax.annotate('', xy=(0.1 * math.cos(math.radians(r.direction)),
                            0.1 * math.sin(math.radians(r.direction))), xytext=(0, 0),
                    arrowprops=dict(arrowstyle='->', color=line.get_color(), alpha=0.5))
    ax.set_aspect('equal')
    ax.set_xlabel('x (m)')
    ax.set_ylabel('y (m)')
    ax.set_title('Gurdy wave gait: paths (lines) vs commanded directions (arrows)')
    ax.legend(fontsize=7)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return os.path.normpath(path)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--quick', action='store_true', help='10 s per direction')
    parser.add_argument('--seconds', type=float, default=30.0)
    parser.add_argument('--plot', default=os.path.join(ARTIFACTS, 'walk_paths.png'))
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.ERROR)
    results = run_bench(10.0 if args.quick else args.seconds)
    print('\n'.join(report(results)))
    print('paths: %s' % plot_paths(results, args.plot))
    return 0


if __name__ == '__main__':
    sys.exit(main())
