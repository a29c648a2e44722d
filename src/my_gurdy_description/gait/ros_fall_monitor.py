"""The gurdy_fall_monitor node: gait/fall.py's classifier and recovery machine on ROS topics.

    rosrun my_gurdy_description gurdy_fall_monitor [_namespace:=/gurdy] [_config:=fall.yaml]
        [_rate:=50] [_recover:=true]

Subscribes <ns>/imu/data (sensor_msgs/Imu: orientation = base_link's world orientation).
Publishes <ns>/fall_state (std_msgs/String, latched: upright | tilted | on_side | upside_down, on
every IMU reading), <ns>/recovering (std_msgs/Bool, latched, on change: True while the recovery
routine owns the legs; the walker pauses on it) and, while recovering, the targets on
<ns>/<joint>_position_controller/command (std_msgs/Float64). Times are sim time (/clock).
"""
import threading

import rospy
from sensor_msgs.msg import Imu
from std_msgs.msg import Bool, Float64, String

from my_gurdy_description.errors import GurdyError
from my_gurdy_description.ros_util import run_timer_node
from my_gurdy_description.gait.fall import FALL_YAML, FallClassifier, RecoveryMachine, load_fall_config


class FallMonitor:
    """The node's state: see the module docstring for the ROS API."""

    def __init__(self, namespace='/gurdy', config=None, recover=True):
        self.config = config or load_fall_config()
        self.ns = '/' + namespace.strip('/')
        self.classifier = FallClassifier(self.config.classifier)
        self.machine = RecoveryMachine(self.config.recovery)
        self.recover = recover
        self.lock = threading.Lock()
        self.state = None
        self.state_pub = rospy.Publisher(self.ns + '/fall_state', String, queue_size=10, latch=True)
        self.recovering_pub = rospy.Publisher(self.ns + '/recovering', Bool, queue_size=10, latch=True)
        joints = [j for n in self.config.recovery.legs for j in self.config.recovery.leg_joints(n)]
        self.cmd = {j: rospy.Publisher('%s/%s_position_controller/command' % (self.ns, j),
                                       Float64, queue_size=1) for j in joints}
        self._recovering = None
        self._publish_recovering(False)
        self.sub = rospy.Subscriber(self.ns + '/imu/data', Imu, self._on_imu, queue_size=1)

    def _on_imu(self, msg):
        o = msg.orientation
        try:
            with self.lock:
                state = self.classifier.update((o.x, o.y, o.z, o.w), msg.header.stamp.to_sec())
        except GurdyError as exc:
            rospy.logwarn_throttle(5.0, 'fall monitor: IMU reading ignored: %s' % exc)
            return
        if state != self.state:
            rospy.loginfo('fall monitor: %s (tilt %.1f deg)', state, self.classifier.tilt)
        self.state = state
        self.state_pub.publish(String(state))

    def _publish_recovering(self, value):
        if value != self._recovering:
            self._recovering = value
            self.recovering_pub.publish(Bool(value))

    def tick(self, _event=None):
        if not self.recover:
            return
        now = rospy.get_time()
        with self.lock:
            before = len(self.machine.log)
            targets = self.machine.update(now, self.state)
            events = self.machine.log[before:]
        for _, event in events:
            rospy.loginfo('fall monitor: %s', event)
        self._publish_recovering(self.machine.recovering)
        for joint, value in (targets or {}).items():
            self.cmd[joint].publish(Float64(value))


def main():
    return run_timer_node('gurdy_fall_monitor', lambda: FallMonitor(
        rospy.get_param('~namespace', '/gurdy'),
        load_fall_config(rospy.get_param('~config', str(FALL_YAML))),
        bool(rospy.get_param('~recover', True))))
