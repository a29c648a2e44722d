"""The gurdy_walker node: gait/walk.py's gaits driven by cmd_vel.

    rosrun my_gurdy_description gurdy_walker [_namespace:=/gurdy] [_config:=walk.yaml] [_rate:=50]

The gait follows the robot (joint list from robot_description): with every leg's
head_upperlegM{n}_yaw_joint (yaw_joints:=true) the 2-D gait YawWalkGait, with closed-loop heading
and course on <ns>/odom (nav_msgs/Odometry); otherwise the base WalkGait, which turns only on the
spot (gait/spin.py SpinTurner, closed-loop on the odom yaw).
Subscribes <ns>/cmd_vel (geometry_msgs/Twist: linear.x / linear.y in base_link, m/s, clamped to
the gait's max_speed; angular.z clamped to limits.max_yaw_rate: turns with the yaw gait, and on the
base model when linear is zero - while it walks angular.z is ignored, warned once), <ns>/odom and
<ns>/recovering (std_msgs/Bool from gurdy_fall_monitor: while True the walker sends nothing). Publishes the leg targets on
<ns>/<joint>_position_controller/command (std_msgs/Float64) at ~rate (sim time).
No cmd_vel for limits.timeout s sim -> it stops in the stand pose.
"""
import math
import threading

import rospy
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from std_msgs.msg import Bool, Float64

from my_gurdy_description.description.urdf_model import parse_urdf
from my_gurdy_description.ros_util import run_timer_node
from my_gurdy_description.gait.spin import SpinTurner, load_turn_config
from my_gurdy_description.gait.walk import (WALK_YAML, CourseHold, HeadingHold, YawWalkGait,
                                            gait_for_joints, load_walk_config)


class Walker:
    """The node's state: see the module docstring for the ROS API."""

    def __init__(self, namespace='/gurdy', config=None, joint_names=(), turn=None):
        self.config = config or load_walk_config()
        self.gait = gait_for_joints(self.config, joint_names)
        self.turns = isinstance(self.gait, YawWalkGait)
        ns = '/' + namespace.strip('/')
        self.pose = None                       # (x, y, yaw) from odom
        self.hold = self.course = self.spinner = None
        if self.turns:
            g = self.config.yaw_gait
            self.hold = HeadingHold(g.heading_gain, g.max_heading_rate)
            self.course = CourseHold(g.course_gain, g.max_course_correction, g.course_window)
        else:
            self.spinner = SpinTurner(self.config, turn or load_turn_config(self.config.legs),
                                      self.gait.stand)
        rospy.Subscriber(ns + '/odom', Odometry, self._on_odom, queue_size=1)
        if self.turns:
            rospy.loginfo('gurdy_walker: yaw-joint 2-D gait (turns, closed-loop heading on odom)')
        else:
            rospy.logwarn('gurdy_walker: base model: its legs swing only in their own planes, so the '
                          'wave gait moves it only roughly where commanded and it turns only on the '
                          'spot (bench/walk.py); the yaw_joints variant walks and turns')
        self.lock = threading.Lock()
        self.cmd, self.cmd_time = (0.0, 0.0, 0.0), None
        self.recovering = False
        self.gait_time = 0.0
        self.last_tick = None
        self.standing_sent = False
        self.warned_yaw = False
        joints = sorted(self.gait.stand())
        self.pubs = {j: rospy.Publisher('%s/%s_position_controller/command' % (ns, j), Float64,
                                        queue_size=1) for j in joints}
        rospy.Subscriber(ns + '/cmd_vel', Twist, self._on_cmd, queue_size=1)
        rospy.Subscriber(ns + '/recovering', Bool, self._on_recovering, queue_size=1)

    def _on_odom(self, msg):
        p, q = msg.pose.pose.position, msg.pose.pose.orientation
        yaw = math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))
        with self.lock:
            self.pose = (p.x, p.y, yaw)

    def _on_cmd(self, msg):
        if (msg.angular.z != 0 and (msg.linear.x != 0 or msg.linear.y != 0) and not self.turns
                and not self.warned_yaw):
            self.warned_yaw = True
            rospy.logwarn('gurdy_walker: angular.z ignored while walking: the base model turns only '
                          'on the spot (linear zero); yaw_joints:=true turns while it walks')
        with self.lock:
            self.cmd = self.gait.clamp(msg.linear.x, msg.linear.y, msg.angular.z)
            self.cmd_time = rospy.get_time()

    def _on_recovering(self, msg):
        with self.lock:
            if msg.data != self.recovering:
                rospy.loginfo('gurdy_walker: %s', 'paused (recovering)' if msg.data else 'resumed')
            self.recovering = msg.data
            self.standing_sent = False

    def tick(self, _event=None):
        now = rospy.get_time()
        with self.lock:
            dt = 0.0 if self.last_tick is None else max(0.0, now - self.last_tick)
            self.last_tick = now
            if self.recovering:
                return
            fresh = self.cmd_time is not None and now - self.cmd_time <= self.config.timeout
            vx, vy, wz = self.cmd if fresh else (0.0, 0.0, 0.0)
            if not self.turns and (vx != 0 or vy != 0):
                wz = 0.0
            if vx == 0 and vy == 0 and wz == 0:
                if self.standing_sent:
                    return
                if self.cmd_time is not None:
                    rospy.loginfo('gurdy_walker: stop (%s)', 'zero command' if fresh else 'cmd_vel timeout')
                self.standing_sent, self.gait_time = True, 0.0
                for loop in (self.hold, self.course, self.spinner):
                    if loop:
                        loop.reset()
                targets = self.gait.stand()
            elif self.spinner is not None and vx == 0 and vy == 0:
                self.standing_sent = False
                yaw = None if self.pose is None else self.pose[2]
                if yaw is None:
                    rospy.logwarn_once('gurdy_walker: no odom yet: the base model turns closed-loop '
                                       'on its yaw, standing until odom arrives')
                targets = self.spinner.targets(now, yaw, wz)
            else:
                self.standing_sent = False
                self.gait_time += dt
                if self.turns and self.pose is not None:
                    x, y, yaw = self.pose
                    vx, vy = self.course.command(self.gait_time, x, y, yaw, vx, vy)
                    wz = self.hold.rate(self.gait_time, yaw, wz)
                targets = self.gait.targets(self.gait_time, vx, vy, wz)
        for joint, value in targets.items():
            self.pubs[joint].publish(Float64(value))


def robot_joints(param='robot_description'):
    """The joint names of robot_description (searched upwards); () with a warning if it is
    missing (then the base gait)."""
    name = rospy.search_param(param) or param
    if not rospy.has_param(name):
        rospy.logwarn('gurdy_walker: no %s: using the base gait', param)
        return ()
    return tuple(parse_urdf(rospy.get_param(name), name).joints)


def _walker():
    path = rospy.get_param('~config', str(WALK_YAML))
    config = load_walk_config(path)
    return Walker(rospy.get_param('~namespace', '/gurdy'), config, robot_joints(),
                  load_turn_config(config.legs, path))


def main():
    return run_timer_node('gurdy_walker', _walker)
