"""Walking benchmark (ROS-free, the real simulation): the gurdy_walker core (gait/walk.py) at
50 Hz on the six course position controllers, 8 commanded directions (base_link frame, max
speed), `seconds` s sim each from a settled stand. Achieved: base_link displacement (the
/gurdy/odom pose) over the run, its heading against the commanded one expressed in the world at
the start; also the yaw drift. Plot of the paths: build/artifacts/walk_paths.png.

    python3 -m my_gurdy_description.bench.walk [--quick] [--seconds 30] [--yaw-joints]

--yaw-joints: the yaw_joints variant (xacro yaw_joints:=true) with the 2-D gait (YawWalkGait)
and its closed-loop heading on the base yaw (what the walker reads from /gurdy/odom), plus
turning on the spot at +-max_yaw_rate (commanded vs achieved yaw rate).
Without it, the base model: its wave gait, and turning on the spot with gait/spin.py's SpinGait
closed-loop on the base yaw (TurnHold).
"""
import argparse
import logging
import math
import os
import sys
from typing import List, NamedTuple

from .. import sim_math
from ..angles import normalize_angle, normalize_angle_positive, shortest_angular_distance
from ..description.generate import run_xacro
from ..gait.spin import SpinTurner, load_turn_config
from ..gait.walk import CourseHold, HeadingHold, WalkGait, YawWalkGait, load_walk_config
from ..resources import artifacts_dir, resource
from ..sim.rig import GurdyRig
from ..tools import figures

TICK = 0.02
XACRO = resource('urdf', 'gurdy.urdf.xacro')
ARTIFACTS = artifacts_dir()


class WalkResult(NamedTuple):
    direction: float          # deg, commanded (base_link at the start)
    speed: float              # m/s achieved (net displacement / time)
    heading: float            # deg, achieved (world, start frame)
    heading_error: float      # deg
    yaw_drift: float          # deg
    max_tilt: float           # deg
    path: list                # [(x, y)] every 0.1 s


class TurnResult(NamedTuple):
    commanded: float          # rad/s
    achieved: float           # rad/s (unwrapped yaw change / time)
    drift: float              # m, base displacement over the run
    max_tilt: float           # deg


def _yaw(rig):
    return sim_math.rpy_from_quaternion(rig.robot.base_pose()[1])[2]


def _settle(rig, gait):
    rig.world.reset_simulation()
    rig.restart_controllers()
    rig.command(gait.stand())
    rig.run(1.5)


def walk(rig, gait, direction_deg, seconds, speed, hold=None, course=None):
    _settle(rig, gait)
    (x0, y0, _), q0 = rig.robot.base_pose()
    yaw0 = sim_math.rpy_from_quaternion(q0)[2]
    a = math.radians(direction_deg)
    vx, vy = speed * math.cos(a), speed * math.sin(a)
    t, path, tilt = 0.0, [(0.0, 0.0)], 0.0
    for loop in (hold, course):
        if loop:
            loop.reset()
    for k in range(int(round(seconds / TICK))):
        yaw = _yaw(rig)
        wz = hold.rate(t, yaw, 0.0) if hold else 0.0
        cx, cy = vx, vy
        if course:
            (px, py, _), _ = rig.robot.base_pose()
            cx, cy = course.command(t, px, py, yaw, vx, vy)
        rig.command(gait.targets(t, cx, cy, wz))
        rig.run(TICK)
        t += TICK
        if k % 5 == 4:
            (x, y, _), _ = rig.robot.base_pose()
            path.append((x - x0, y - y0))
            tilt = max(tilt, math.degrees(rig.tilt()))
    (x, y, _), q = rig.robot.base_pose()
    return walk_result(direction_deg, seconds, (x - x0, y - y0), yaw0,
                       sim_math.rpy_from_quaternion(q)[2], tilt, path)


def walk_result(direction_deg, seconds, displacement, yaw0, yaw, tilt, path):
    """The WalkResult of a walk that moved the base by `displacement` (world x, y) in `seconds`
    from yaw0 to yaw: heading in [0, 360) deg in the start frame, errors in [-180, 180]."""
    dx, dy = displacement
    heading = math.atan2(dy, dx) - yaw0
    return WalkResult(direction_deg, math.hypot(dx, dy) / seconds,
                      math.degrees(normalize_angle_positive(heading)),
                      math.degrees(normalize_angle(heading - math.radians(direction_deg))),
                      math.degrees(normalize_angle(yaw - yaw0)), tilt, path)


def turn(rig, gait, rate, seconds):
    """Turning on the spot at `rate` with the yaw gait, or with SpinTurner on the base model."""
    _settle(rig, gait)
    (x0, y0, _), _ = rig.robot.base_pose()
    last, total, tilt, t = _yaw(rig), 0.0, 0.0, 0.0
    turner = None if isinstance(gait, YawWalkGait) else SpinTurner(
        gait.config, load_turn_config(gait.config.legs), gait.stand)
    for _ in range(int(round(seconds / TICK))):
        if turner:
            rig.command(turner.targets(t, last, rate))
        else:
            rig.command(gait.targets(t, 0.0, 0.0, rate))
        rig.run(TICK)
        t += TICK
        yaw = _yaw(rig)
        total += shortest_angular_distance(last, yaw)
        last = yaw
        tilt = max(tilt, math.degrees(rig.tilt()))
    (x, y, _), _ = rig.robot.base_pose()
    return TurnResult(rate, total / seconds, math.hypot(x - x0, y - y0), tilt)


def make_rig(yaw_joints=False):
    if yaw_joints:
        return GurdyRig(urdf_xml=run_xacro(XACRO, {'yaw_joints': 'true'}))
    return GurdyRig()


def run_bench(seconds=30.0, directions=8, config=None, yaw_joints=False):
    """([WalkResult] per direction, [TurnResult] at +- max_yaw_rate)."""
    config = config or load_walk_config()
    rig = make_rig(yaw_joints)
    gait = YawWalkGait(config) if yaw_joints else WalkGait(config)
    hold = course = None
    speed = config.max_speed
    if yaw_joints:
        g = config.yaw_gait
        hold = HeadingHold(g.heading_gain, g.max_heading_rate)
        course = CourseHold(g.course_gain, g.max_course_correction, g.course_window)
        speed = g.max_speed
    try:
        walks = [walk(rig, gait, 360.0 * i / directions, seconds, speed, hold, course)
                 for i in range(directions)]
        turns = [turn(rig, gait, sign * config.max_yaw_rate, seconds) for sign in (1, -1)]
        return walks, turns
    finally:
        rig.close()


def report_turns(turns, rate_goal=0.2):
    lines = ['turn %+.2f rad/s: achieved %+.3f rad/s, drift %.3f m, max tilt %4.1f deg'
             % (r.commanded, r.achieved, r.drift, r.max_tilt) for r in turns]
    ok = sum(abs(r.achieved) >= rate_goal and r.achieved * r.commanded > 0 for r in turns)
    lines.append('turn: %d/%d meet >= %.2f rad/s in the commanded sense' % (ok, len(turns), rate_goal))
    return lines


def report(results, speed_goal=0.03, heading_goal=15.0, turning=None):
    lines = ['walk dir %3.0f deg: %.4f m/s, heading %5.1f deg (error %+6.1f), yaw drift %+6.1f deg, '
             'max tilt %4.1f deg' % (r.direction, r.speed, r.heading, r.heading_error, r.yaw_drift,
                                    r.max_tilt) for r in results]
    ok = sum(r.speed >= speed_goal and abs(r.heading_error) <= heading_goal for r in results)
    lines.append('walk: %d/%d directions meet >= %.2f m/s and <= %.0f deg heading error; speed '
                 'min %.4f mean %.4f m/s; |heading error| max %.1f deg%s' % (
                     ok, len(results), speed_goal, heading_goal, min(r.speed for r in results),
                     sum(r.speed for r in results) / len(results),
                     max(abs(r.heading_error) for r in results),
                     '; turning: %s' % turning if turning else ''))
    return lines


def summary(walks, turns):
    """The report lines of a run: turns first (yaw gait), then the directions."""
    turn_lines = report_turns(turns)
    return turn_lines[:-1] + report(walks, turning=turn_lines[-1].split(': ', 1)[1])


def plot_paths(results, path, title='wave gait'):
    plt = figures.pyplot()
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
    ax.set_title('Gurdy %s: paths (lines) vs commanded directions (arrows)' % title, fontsize=9)
    ax.legend(fontsize=7)
    return figures.save(fig, path)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('--quick', action='store_true', help='10 s per direction')
    parser.add_argument('--seconds', type=float, default=30.0)
    parser.add_argument('--yaw-joints', action='store_true',
                        help='the yaw_joints variant with the 2-D gait (and turning)')
    parser.add_argument('--plot', default=None,
                        help='paths plot (default build/artifacts/walk_paths[_yaw].png)')
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.ERROR)
    walks, turns = run_bench(10.0 if args.quick else args.seconds, yaw_joints=args.yaw_joints)
    print('\n'.join(summary(walks, turns)))
    plot = args.plot or os.path.join(
        ARTIFACTS, 'walk_paths_yaw.png' if args.yaw_joints else 'walk_paths.png')
    print('paths: %s' % plot_paths(walks, plot, '2-D wave gait (yaw joints)' if args.yaw_joints
                                   else 'wave gait'))
    return 0


if __name__ == '__main__':
    sys.exit(main())
