"""Walking benchmark without ROS: the walking controller users run (config/control/walk_controller.yaml,
control/walk_controller.py) in the ROS-free harness (sim/harness.py), commanded as cmd_vel would
(set_command every 0.1 s sim). For each commanded speed, 8 directions (base_link frame at the
start), `seconds` s sim each from a settled stand after /gazebo/reset_simulation; then turning on
the spot at +-angular/z/max_velocity. Achieved: the base's net displacement over the run / time,
its direction against the commanded one (world, start heading); turning: the unwrapped yaw
change / time.

    python3 -m my_gurdy_description.bench.walk [--quick] [--seconds 30] [--base-model]
        [--speeds 0.01 0.02 0.03 max] [--directions 8]

bench/walk_ros.py measures the same through ROS (gurdy_walk.launch, cmd_vel, /gurdy/odom).
"""
import argparse
import logging
import math
import sys
from typing import NamedTuple

from .. import sim_math
from ..angles import shortest_angular_distance
from ..description.generate import run_xacro
from ..sim.harness import Harness
from ..resources import artifacts_dir, resource
from ..tools import figures

SEND_EVERY = 0.1          # s sim between two commands (a cmd_vel publisher at 10 Hz)
SETTLE = 1.5              # s sim standing before each run
XACRO = resource('urdf', 'gurdy.urdf.xacro')
CONFIGS = [resource('config', 'gurdy_control.yaml'),
           resource('config', 'control', 'walk_controller.yaml')]
CONTROLLER = 'walk_controller'
SPEED_TOLERANCE = 0.2     # achieved within 20 % of the commanded speed
HEADING_GOAL = 15.0       # deg
MAX_SPEED_GOAL = 0.03     # m/s at max speed
TURN_GOAL = 0.2           # rad/s


class WalkResult(NamedTuple):
    commanded: float          # m/s
    direction: float          # deg, commanded (base_link at the start)
    speed: float              # m/s achieved (net displacement / time)
    heading: float            # deg, achieved (world, start frame)
    heading_error: float      # deg
    yaw_drift: float          # deg
    max_tilt: float           # deg
    path: list                # [(x, y)] every 0.5 s


class TurnResult(NamedTuple):
    commanded: float          # rad/s
    achieved: float           # rad/s (unwrapped yaw change / time)
    drift: float              # m, base displacement over the run
    max_tilt: float           # deg


def walk_result(commanded, direction, seconds, start, end, path, tilt):
    """WalkResult from the start and end base (x, y, yaw) of a run."""
    (x0, y0, yaw0), (x, y, yaw) = start, end
    heading = math.degrees(math.atan2(y - y0, x - x0) - yaw0)
    err = (heading - direction + 180) % 360 - 180
    drift = math.degrees(shortest_angular_distance(yaw0, yaw))
    return WalkResult(commanded, direction, math.hypot(x - x0, y - y0) / seconds, heading % 360,
                      err, drift, tilt, path)


def speeds_of(names, max_velocity):
    return [max_velocity if s == 'max' else float(s) for s in names]


class HarnessWalker:
    """The walking controller in the ROS-free harness, driven as cmd_vel drives it."""

    def __init__(self, yaw_joints=True):
        self.harness = Harness(run_xacro(XACRO, {'yaw_joints': 'true' if yaw_joints else 'false'}))
        for path in CONFIGS:
            self.harness.load_params(path)
        self.controller, = self.harness.start(CONTROLLER)
        self.max_velocity = self.controller.limits[0].max_velocity
        self.max_yaw_rate = self.controller.limits[2].max_velocity

    def pose(self):
        (x, y, _), q = self.harness.robot.base_pose()
        return x, y, sim_math.rpy_from_quaternion(q)[2], math.degrees(sim_math.tilt_from_quaternion(q))

    def reset(self):
        self.harness.reset_simulation()
        self.harness.run(SETTLE)

    def send(self, vx, vy, wz, seconds, each=None):
        for _ in range(int(round(seconds / SEND_EVERY))):
            self.controller.set_command(vx, vy, wz)
            self.harness.run(SEND_EVERY)
            if each:
                each()

    def close(self):
        self.harness.close()


def walk(walker, speed, direction, seconds):
    walker.reset()
    x0, y0, yaw0, _ = walker.pose()
    a = math.radians(direction)
    path, tilt = [(0.0, 0.0)], [0.0]

    def sample():
        x, y, _, t = walker.pose()
        path.append((x - x0, y - y0))
        tilt[0] = max(tilt[0], t)
    walker.send(speed * math.cos(a), speed * math.sin(a), 0.0, seconds, sample)
    x, y, yaw, _ = walker.pose()
    return walk_result(speed, direction, seconds, (x0, y0, yaw0), (x, y, yaw), path, tilt[0])


def turn(walker, rate, seconds):
    walker.reset()
    x0, y0, last, _ = walker.pose()
    total, tilt = [0.0, last], [0.0]

    def sample():
        _, _, yaw, t = walker.pose()
        total[0] += shortest_angular_distance(total[1], yaw)
        total[1] = yaw
        tilt[0] = max(tilt[0], t)
    walker.send(0.0, 0.0, rate, seconds, sample)
    x, y, _, _ = walker.pose()
    return TurnResult(rate, total[0] / seconds, math.hypot(x - x0, y - y0), tilt[0])


def run_cases(walker, speeds, directions, seconds, say=None):
    """([WalkResult] for every speed and direction, [TurnResult] both ways) on one walker (an
    object with walk(speed, direction, seconds), turn(rate, seconds), max_yaw_rate)."""
    walks = []
    for speed in speeds:
        for i in range(directions):
            walks.append(walker.walk(speed, 360.0 * i / directions, seconds))
            if say:
                say(report(walks[-1:])[0])
    turns = [walker.turn(sign * walker.max_yaw_rate, seconds) for sign in (1, -1)]
    return walks, turns


class _Bench(HarnessWalker):
    walk = walk
    turn = turn


def run_bench(seconds=30.0, speeds=('0.01', '0.02', '0.03', 'max'), directions=8,
              yaw_joints=True):
    """(walks, turns, max velocity)."""
    bench = _Bench(yaw_joints)
    try:
        if not yaw_joints:       # the base model does not walk where commanded: turning only
            return [], [bench.turn(s * bench.max_yaw_rate, seconds) for s in (1, -1)], None
        return run_cases(bench, speeds_of(speeds, bench.max_velocity), directions,
                         seconds) + (bench.max_velocity,)
    finally:
        bench.close()


def meets(r):
    return (abs(r.speed - r.commanded) <= SPEED_TOLERANCE * r.commanded
            and abs(r.heading_error) <= HEADING_GOAL)


def report(results):
    return ['walk %.3f m/s dir %3.0f deg: %.4f m/s (%+5.1f %%), heading error %+6.1f deg, yaw '
            'drift %+6.1f deg, max tilt %4.1f deg%s'
            % (r.commanded, r.direction, r.speed, 100 * (r.speed / r.commanded - 1),
               r.heading_error, r.yaw_drift, r.max_tilt, '' if meets(r) else '  NOT MET')
            for r in results]


def report_turns(turns):
    lines = ['turn %+.2f rad/s: achieved %+.3f rad/s, drift %.3f m, max tilt %4.1f deg'
             % (r.commanded, r.achieved, r.drift, r.max_tilt) for r in turns]
    ok = sum(abs(r.achieved) >= TURN_GOAL and r.achieved * r.commanded > 0 for r in turns)
    lines.append('turn: %d/%d >= %.2f rad/s in the commanded sense' % (ok, len(turns), TURN_GOAL))
    return lines


def summary(walks, turns, max_velocity=None):
    """The result lines: every walk, the goals per commanded speed, the turns."""
    lines = report(walks)
    for speed in sorted({r.commanded for r in walks}):
        rs = [r for r in walks if r.commanded == speed]
        goal = meets if speed != max_velocity else (
            lambda r: r.speed >= MAX_SPEED_GOAL and abs(r.heading_error) <= HEADING_GOAL)
        lines.append('walk %.3f m/s%s: %d/%d directions %s and |heading error| <= %.0f deg; '
                     'speed min %.4f max %.4f m/s, |heading error| max %.1f deg' % (
                         speed, ' (max)' if speed == max_velocity else '',
                         sum(goal(r) for r in rs), len(rs),
                         'at >= %.2f m/s' % MAX_SPEED_GOAL if speed == max_velocity
                         else 'within %.0f %%' % (100 * SPEED_TOLERANCE), HEADING_GOAL,
                         min(r.speed for r in rs), max(r.speed for r in rs),
                         max(abs(r.heading_error) for r in rs)))
    return lines + report_turns(turns)


def rows(walks, turns, top):
    """[(figure, value)] of a run, for the side-by-side table of bench/behaviours.py."""
    out = []
    for speed in sorted({r.commanded for r in walks}):
        rs = [r for r in walks if r.commanded == speed]
        ok = sum((r.speed >= MAX_SPEED_GOAL and abs(r.heading_error) <= HEADING_GOAL)
                 if speed == top else meets(r) for r in rs)
        out.append(('walk %.3f m/s%s' % (speed, ' (max)' if speed == top else ''),
                    '%d/%d ok, %.4f-%.4f m/s, |err| <= %.1f deg' % (
                        ok, len(rs), min(r.speed for r in rs), max(r.speed for r in rs),
                        max(abs(r.heading_error) for r in rs))))
    out.append(('turn', ' / '.join('%+.2f -> %+.3f rad/s' % (r.commanded, r.achieved)
                                   for r in turns)))
    return out


def plot_paths(results, path, title='2-D wave gait (yaw joints)'):
    plt = figures.pyplot()
    fig, ax = plt.subplots(figsize=(5, 5))
    for r in results:
        xs, ys = zip(*r.path)
        line, = ax.plot(xs, ys, label='%.3f m/s %d deg' % (r.commanded, r.direction))
        ax.annotate('', xy=(0.1 * math.cos(math.radians(r.direction)),
                            0.1 * math.sin(math.radians(r.direction))), xytext=(0, 0),
                    arrowprops=dict(arrowstyle='->', color=line.get_color(), alpha=0.5))
    ax.set_aspect('equal')
    ax.set_xlabel('x (m)')
    ax.set_ylabel('y (m)')
    ax.set_title('Gurdy %s: paths (lines) vs commanded directions (arrows)' % title, fontsize=9)
    ax.legend(fontsize=5, ncol=2)
    return figures.save(fig, path)


def parse_args(argv, description=None, parser=None):
    parser = parser or argparse.ArgumentParser(description=description)
    parser.add_argument('--quick', action='store_true', help='10 s per case, 4 directions')
    parser.add_argument('--seconds', type=float, default=30.0, help='s sim per case')
    parser.add_argument('--speeds', nargs='+', default=['0.01', '0.02', '0.03', 'max'],
                        help="commanded speeds in m/s ('max': linear/x/max_velocity)")
    parser.add_argument('--directions', type=int, default=8, help='directions, 360 / N deg apart')
    parser.add_argument('--base-model', action='store_true',
                        help='yaw_joints:=false (it turns on the spot only)')
    args = parser.parse_args(argv)
    if args.quick:
        args.seconds, args.directions = 10.0, 4
    return args


def main(argv=None):
    args = parse_args(argv, 'The walking controller without ROS: commanded vs achieved speed, '
                      'heading and turning rate, in the ROS-free harness.')
    logging.basicConfig(level=logging.ERROR)
    walks, turns, top = run_bench(args.seconds, args.speeds, args.directions, not args.base_model)
    print('\n'.join(summary(walks, turns, top)))
    if walks:
        print('paths: %s' % plot_paths(walks, artifacts_dir('walk_paths.png')))
    return 0


if __name__ == '__main__':
    sys.exit(main())
