"""Walking benchmark through ROS: gurdy_walk.launch on a private master, commands on
/gurdy/cmd_vel, everything measured on /gurdy/odom (the p3d ground truth), as a user would. The
cases, goals and report lines are bench/walk.py's (its ROS-free twin drives the same
controller in the harness): for each commanded speed 8 directions, `seconds` s sim each, from
/gazebo/reset_simulation and 1.5 s standing; then turning at +-angular/z/max_velocity.

    python3 -m my_gurdy_description.bench.walk_ros [--mode fast|real] [--seconds 30]
        [--speeds 0.01 0.02 0.03 max] [--directions 8] [--quick] [--base-model]

--mode fast (the default): real_time_factor 0 and the world stepped with /gazebo/step_physics,
cmd_vel sent every 0.25 s sim between steps; --mode real: real time, cmd_vel every 0.1 s sim on
the running world. Paths plot: build/artifacts/walk_paths_ros_<mode>.png.
"""
import sys

from my_gurdy_description.errors import GurdyError
from my_gurdy_description.bench import walk as bench_walk
from my_gurdy_description.resources import artifacts_dir
from my_gurdy_description.bench.ros_bench import (RosBench, mode_args, mode_parser, mode_name,
                                                  say, write_rows)


# s sim between two cmd_vel messages when stepped (the world waits for them, and each
# /gazebo/step_physics call costs a round trip; the controller's timeout is 0.5 s)
STEPPED_SEND = 0.25


class RosWalker:
    """The walking controller through ROS (a ros_bench.SimDriver), with the interface
    bench_walk's cases use."""

    def __init__(self, bench):
        import rospy
        from geometry_msgs.msg import Twist
        self.bench, self.Twist = bench, Twist
        self.pub = rospy.Publisher('/gurdy/cmd_vel', Twist, queue_size=1)
        bench.subscriber_ready(self.pub)
        limits = rospy.get_param('/gurdy/walk_controller')
        self.max_velocity = float(limits['linear']['x']['max_velocity'])
        self.max_yaw_rate = float(limits['angular']['z']['max_velocity'])
        self.sent = None

    def pose(self):
        return self.bench.pose()

    def reset(self):
        self.bench.restart()
        self.sent = None
        self.bench.advance(bench_walk.SETTLE)

    def send(self, vx, vy, wz, seconds, each=None):
        msg = self.Twist()
        msg.linear.x, msg.linear.y, msg.angular.z = vx, vy, wz

        def publish():
            changed, self.sent = self.sent != (vx, vy, wz), (vx, vy, wz)
            self.pub.publish(msg)
            return changed
        self.bench.advance(seconds, publish, each,
                           STEPPED_SEND if self.bench.stepped else bench_walk.SEND_EVERY)

    walk = bench_walk.walk
    turn = bench_walk.turn


def run(stepped, seconds=30.0, speeds=('0.01', '0.02', '0.03', 'max'), directions=8,
        yaw_joints=True, log_path=None):
    """(walks, turns, (sim s, wall s, ratio), max velocity) of one run through gurdy_walk.launch."""
    log_path = log_path or artifacts_dir('bench_walk_ros.log')
    args = mode_args(stepped) + ['yaw_joints:=%s' % ('true' if yaw_joints else 'false')]
    with RosBench('gurdy_walk.launch', args, log_path, stepped, 'walk_controller') as driver:
        walker = RosWalker(driver)
        if yaw_joints:
            walks, turns = bench_walk.run_cases(
                walker, bench_walk.speeds_of(speeds, walker.max_velocity), directions, seconds,
                say=say)
        else:
            walks = []
            turns = [walker.turn(s * walker.max_yaw_rate, seconds) for s in (1, -1)]
        return walks, turns, driver.speed(), walker.max_velocity


def main(argv=None):
    parser = mode_parser('Walking through ROS (gurdy_walk.launch, '
                                     'cmd_vel in, /gurdy/odom out): commanded vs achieved speed, '
                                     'heading and turning rate.')
    args = bench_walk.parse_args(argv, parser=parser)
    stepped = args.mode == 'fast'
    try:
        walks, turns, speed, top = run(stepped, args.seconds, args.speeds, args.directions,
                                           not args.base_model)
    except GurdyError as exc:
        print('bench_walk_ros: %s' % exc, file=sys.stderr)
        return 1
    print('walking through ROS, %s:' % mode_name(stepped))
    print('\n'.join(bench_walk.summary(walks, turns, top)))
    print('bench: %.0f s sim in %.0f s wall: %.1fx real time' % speed)
    write_rows(args.rows, bench_walk.rows(walks, turns, top), speed)
    if walks:
        print('paths: %s' % bench_walk.plot_paths(walks, artifacts_dir('walk_paths_ros_%s.png' % args.mode),
            'walking through ROS (/gurdy/odom)'))
    return 0


if __name__ == '__main__':
    sys.exit(main())
