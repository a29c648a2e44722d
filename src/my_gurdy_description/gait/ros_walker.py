"""The gurdy_walker node: gait/walk.py's wave gait driven by cmd_vel.

    rosrun my_gurdy_description gurdy_walker [_namespace:=/gurdy] [_config:=walk.yaml] [_rate:=50]

Subscribes <ns>/cmd_vel (geometry_msgs/Twist: linear.x / linear.y in base_link, m/s, clamped to
limits.max_speed; angular.z: not produced by this gait, warned once) and <ns>/recovering
(std_msgs/Bool from gurdy_fall_monitor: while True the walker sends nothing). Publishes the leg
targets on <ns>/<joint>_position_controller/command (std_msgs/Float64) at ~rate (sim time).
No cmd_vel for limits.timeout s sim -> it stops in the stand pose.
"""
import threading

import rospy
from geometry_msgs.msg import Twist
from std_msgs.msg import Bool, Float64

from my_gurdy_description.errors import GurdyError
from my_gurdy_description.gait.walk import WALK_YAML, WalkGait, load_walk_config


class Walker:
    """The node's state: see the module docstring for the ROS API."""

    def __init__(self, namespace='/gurdy', config=None):
        self.config = config or load_walk_config()
        self.gait = WalkGait(self.config)
        ns = '/' + namespace.strip('/')
        self.lock = threading.Lock()
        self.cmd, self.cmd_time = (0.0, 0.0, 0.0), None
        self.recovering = False
        self.gait_time = 0.0
        self.last_tick = None
        self.standing_sent = False
        self.warned_yaw = False
        joints = [j for leg in self.config.legs for j in self.config.joints(leg)]
        self.pubs = {j: rospy.Publisher('%s/%s_position_controller/command' % (ns, j), Float64,
                                        queue_size=1) for j in joints}
        rospy.Subscriber(ns + '/cmd_vel', Twist, self._on_cmd, queue_size=1)
        rospy.Subscriber(ns + '/recovering', Bool, self._on_recovering, queue_size=1)

    def _on_cmd(self, msg):
        if msg.angular.z != 0 and not self.warned_yaw:
            self.warned_yaw = True
            rospy.logwarn('gurdy_walker: angular.z ignored: this gait has no turning (the base '
                          "model's legs swing only in their own planes)")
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
            vx, vy, _ = self.cmd if fresh else (0.0, 0.0, 0.0)
            if vx == 0 and vy == 0:
                if self.standing_sent:
                    return
                if self.cmd_time is not None:
                    rospy.loginfo('gurdy_walker: stop (%s)', 'zero command' if fresh else 'cmd_vel timeout')
                self.standing_sent, self.gait_time = True, 0.0
                targets = self.gait.stand()
            else:
                self.standing_sent = False
                self.gait_time += dt
                targets = self.gait.targets(self.gait_time, vx, vy)
        for joint, value in targets.items():
            self.pubs[joint].publish(Float64(value))


def main():
    rospy.init_node('gurdy_walker')
    try:
        config = load_walk_config(rospy.get_param('~config', str(WALK_YAML)))
        rate = float(rospy.get_param('~rate', 50.0))
        if not rate > 0:
            raise GurdyError('~rate must be > 0, got %r' % rate)
        walker = Walker(rospy.get_param('~namespace', '/gurdy'), config)
    except GurdyError as exc:
        rospy.logerr('gurdy_walker: %s', exc)
        return 1
    rospy.Timer(rospy.Duration(1.0 / rate), walker.tick)
    rospy.spin()
    return 0
