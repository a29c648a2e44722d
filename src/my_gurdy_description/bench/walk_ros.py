"""Walking benchmark through ROS: gurdy_walk.launch on a private master, commands on
/gurdy/cmd_vel, everything measured on /gurdy/odom (the p3d ground truth), as a user would.

    python3 -m my_gurdy_description.bench.walk_ros [--seconds 30] [--base-model] [--rtf 1]
        [--directions 8]

For each of 8 directions (base_link frame at the start): a zero command (the walker stands), Gurdy
put back at the origin facing +x (/gazebo/set_model_state), 1.5 s sim to settle, then linear
(max speed) for `seconds` s sim; achieved speed = net odom displacement / time, heading against
the commanded direction. Then angular.z at +-limits.max_yaw_rate. The same report lines as
bench/walk.py (its ROS-free twin, which drives the gait core directly); paths plot in
build/artifacts/walk_paths_ros.png. Real time by default: the walker reacts in wall time.
"""
import argparse
import math
import os
import sys
import time

from my_gurdy_description import sim_math
from my_gurdy_description.angles import shortest_angular_distance
from my_gurdy_description.errors import GurdyError
from my_gurdy_description.gait.walk import load_walk_config
from my_gurdy_description.bench import walk as bench_walk
from my_gurdy_description.tools import launching, ros_master, screenshot

SETTLE = 1.5                # s sim after the reset
SEND_EVERY = 0.1            # s sim between cmd_vel messages


def say(text):
    print('bench_walk_ros: %s' % text, flush=True)


class OdomWatch:
    """The latest /gurdy/odom pose, path samples and max tilt since the last mark()."""

    def __init__(self):
        import rospy
        from nav_msgs.msg import Odometry
        self.msg = None
        rospy.Subscriber('/gurdy/odom', Odometry, self._on_odom, queue_size=1)

    def _on_odom(self, msg):
        self.msg = msg

    def pose(self):
        if self.msg is None:
            raise GurdyError('no /gurdy/odom')
        p, q = self.msg.pose.pose.position, self.msg.pose.pose.orientation
        quat = (q.x, q.y, q.z, q.w)
        return (p.x, p.y, p.z), sim_math.rpy_from_quaternion(quat)[2], sim_math.tilt_from_quaternion(quat)


class Session:
    def __init__(self):
        import rospy
        from gazebo_msgs.srv import SetModelState
        from geometry_msgs.msg import Twist
        self.rospy, self.Twist = rospy, Twist
        self.odom = OdomWatch()
        self.cmd = rospy.Publisher('/gurdy/cmd_vel', Twist, queue_size=1)
        rospy.wait_for_service('/gazebo/set_model_state', timeout=30.0)
        self.set_state = rospy.ServiceProxy('/gazebo/set_model_state', SetModelState)
        deadline = time.monotonic() + 30.0
        while self.cmd.get_num_connections() == 0 or self.odom.msg is None:
            if time.monotonic() > deadline:
                raise GurdyError('the walker does not subscribe /gurdy/cmd_vel, or no /gurdy/odom')
            time.sleep(0.05)

    def wait_sim(self, seconds):
        end = self.rospy.get_time() + seconds
        while self.rospy.get_time() < end:
            time.sleep(0.005)

    def send(self, vx, vy, wz, seconds, each=None):
        msg = self.Twist()
        msg.linear.x, msg.linear.y, msg.angular.z = vx, vy, wz
        end = self.rospy.get_time() + seconds
        while self.rospy.get_time() < end:
            self.cmd.publish(msg)
            self.wait_sim(SEND_EVERY)
            if each:
                each()

    def reset(self):
        from gazebo_msgs.msg import ModelState
        self.send(0.0, 0.0, 0.0, 1.0)            # stand
        (_, _, z), _, _ = self.odom.pose()
        state = ModelState(model_name='gurdy', reference_frame='world')
        state.pose.position.z = z
        state.pose.orientation.w = 1.0
        reply = self.set_state(state)
        if not reply.success:
            raise GurdyError('set_model_state: %s' % reply.status_message)
        self.wait_sim(SETTLE)

    def walk(self, direction_deg, speed, seconds):
        self.reset()
        (x0, y0, _), yaw0, _ = self.odom.pose()
        a = math.radians(direction_deg)
        path, tilt = [(0.0, 0.0)], [0.0]

        def sample():
            (x, y, _), _, t = self.odom.pose()
            path.append((x - x0, y - y0))
            tilt[0] = max(tilt[0], math.degrees(t))
        self.send(speed * math.cos(a), speed * math.sin(a), 0.0, seconds, sample)
        (x, y, _), yaw, _ = self.odom.pose()
        return bench_walk.walk_result(direction_deg, seconds, (x - x0, y - y0), yaw0, yaw,
                                      tilt[0], path)

    def turn(self, rate, seconds):
        self.reset()
        (x0, y0, _), last, _ = self.odom.pose()
        total, tilt = [0.0, last], [0.0]

        def sample():
            _, yaw, t = self.odom.pose()
            total[0] += shortest_angular_distance(total[1], yaw)
            total[1] = yaw
            tilt[0] = max(tilt[0], math.degrees(t))
        self.send(0.0, 0.0, rate, seconds, sample)
        (x, y, _), _, _ = self.odom.pose()
        return bench_walk.TurnResult(rate, total[0] / seconds, math.hypot(x - x0, y - y0), tilt[0])


def run(seconds, yaw_joints, rtf, directions=8, log_path=None):
    import rospy
    config = load_walk_config()
    speed = config.yaw_gait.max_speed if yaw_joints else config.max_speed
    log_path = log_path or os.path.join(bench_walk.ARTIFACTS, 'bench_walk_ros.log')
    os.makedirs(os.path.dirname(log_path), exist_ok=True)
    os.environ.pop('ROS_MASTER_URI', None)                  # always a private master
    with ros_master.ensure() as uri:
        say('private ROS master at %s' % uri)
        sim = launching.start_launch('gurdy_walk.launch', [
            'gui:=false', 'real_time_factor:=%s' % rtf,
            'yaw_joints:=%s' % ('true' if yaw_joints else 'false')], log_path, say)
        try:
            launching.wait_sim_time_param(sim, log_path)
            rospy.init_node('gurdy_walk_bench', disable_signals=True)
            launching.wait_ready(sim, log_path, say=say)
            session = Session()
            walks = []
            for i in range(directions):
                walks.append(session.walk(360.0 * i / directions, speed, seconds))
                say(bench_walk.report(walks[-1:])[0])
            turns = [session.turn(sign * config.max_yaw_rate, seconds) for sign in (1, -1)]
            return walks, turns
        finally:
            rospy.signal_shutdown('bench done')
            screenshot.stop_process_group(sim)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('--seconds', type=float, default=30.0, help='s sim per direction and turn')
    parser.add_argument('--base-model', action='store_true', help='yaw_joints:=false')
    parser.add_argument('--rtf', type=float, default=1.0, help='real_time_factor of the world')
    parser.add_argument('--directions', type=int, default=8, help='directions, 360 / N deg apart')
    args = parser.parse_args(argv)
    try:
        walks, turns = run(args.seconds, not args.base_model, args.rtf, args.directions)
    except GurdyError as exc:
        print('bench_walk_ros: %s' % exc, file=sys.stderr)
        return 1
    print('\n'.join(bench_walk.summary(walks, turns)))
    print('paths: %s' % bench_walk.plot_paths(
        walks, os.path.join(bench_walk.ARTIFACTS, 'walk_paths_ros%s.png' % ('_base' if args.base_model
                                                                           else '')),
        'walking through ROS (/gurdy/odom)'))
    return 0


if __name__ == '__main__':
    sys.exit(main())
