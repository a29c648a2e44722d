"""Fill a Recording from a live simulation: joint_states, the base pose, what a mover sends.

The base pose comes from one of three sources:
* 'odom': NS/odom, the URDF's gazebo_ros_p3d ground truth of base_link (50 Hz sim, stamped);
* 'topic': /gazebo/model_states (every 1 ms step while subscribed: about halves the fast mode's
  speed), kept every `period` s of sim time at its arrival time (within a few ms);
* 'service': /gazebo/get_model_state polled every `period` s of sim time (stamped); in fast mode
  a call can wait up to ~60 ms wall for the server's stepping lock: gaps of tenths of a sim second.
`auto_source(ns)` picks 'odom' when something publishes NS/odom, else 'topic'.
"""
import threading

import rosgraph
import rospy
from gazebo_msgs.msg import ModelStates
from gazebo_msgs.srv import GetModelState
from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState

from my_gurdy_description.errors import GurdyError
from my_gurdy_description.record.recording import Recording


def auto_source(namespace='/gurdy'):
    """'odom' when NS/odom is published (a p3d plugin on the robot), else 'topic'."""
    topic = namespace.rstrip('/') + '/odom'
    published = dict(rosgraph.Master(rospy.get_name()).getPublishedTopics(''))
    return 'odom' if published.get(topic) == 'nav_msgs/Odometry' else 'topic'


class SimSchedule:
    """Samples every `period` s of sim time: due(t) says whether one is due at t (and books the next
    one); after a stall it does not burst to catch up, after time went back it starts again."""

    def __init__(self, period):
        self.period, self.next = period, None

    def due(self, t):
        if self.next is not None and self.next - 2 * self.period < t < self.next:
            return False
        on_time = self.next is not None and self.next <= t < self.next + self.period
        self.next = self.next + self.period if on_time else t + self.period
        return True


class RosRecorder:
    """Records a robot's run into `self.recording` between start() and stop().

    ROS API:
      Subscribes  NS/joint_states (sensor_msgs/JointState)
      Subscribes  NS/odom (nav_msgs/Odometry) (source 'odom'), or
                  /gazebo/model_states (gazebo_msgs/ModelStates) (source 'topic'), or
      Calls       /gazebo/get_model_state (gazebo_msgs/GetModelState) (source 'service')
    Commands are added by the caller (`command(t, targets)`), e.g. from a mover's send().
    """

    SOURCES = ('odom', 'topic', 'service')

    def __init__(self, joint_names, limits=None, namespace='/gurdy', model='gurdy', period=0.02,
                 source='service'):
        if not period > 0:
            raise GurdyError('the base pose period must be > 0')
        if source not in self.SOURCES:
            raise GurdyError('base pose source must be one of %s, got %r' % (', '.join(self.SOURCES), source))
        self.recording = Recording(list(joint_names), dict(limits or {}))
        self.ns, self.model, self.source = namespace, model, source
        self._schedule = SimSchedule(period)
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._thread = self._sub = self._states_sub = self._state = None
        self.error = None

    def start(self, wait=30.0):
        self._sub = rospy.Subscriber(self.ns + '/joint_states', JointState, self._on_joints,
                                     queue_size=50)
        if self.source == 'odom':
            self._states_sub = rospy.Subscriber(self.ns + '/odom', Odometry, self._on_odom,
                                                queue_size=50)
            return
        if self.source == 'topic':
            self._states_sub = rospy.Subscriber('/gazebo/model_states', ModelStates,
                                                self._on_model_states, queue_size=1)
            return
        rospy.wait_for_service('/gazebo/get_model_state', timeout=wait)
        self._state = rospy.ServiceProxy('/gazebo/get_model_state', GetModelState, persistent=True)
        self._thread = threading.Thread(target=self._poll, name='base_pose', daemon=True)
        self._thread.start()

    def _on_model_states(self, msg):
        t = rospy.get_time()
        if self.model not in msg.name or not self._schedule.due(t):
            return
        self._add_pose(t, msg.pose[msg.name.index(self.model)])

    def _on_odom(self, msg):
        self._add_pose(msg.header.stamp.to_sec(), msg.pose.pose)

    def _add_pose(self, t, pose):
        p, o = pose.position, pose.orientation
        with self._lock:
            self.recording.add_base(t, (p.x, p.y, p.z), (o.x, o.y, o.z, o.w))

    def _on_joints(self, msg):
        with self._lock:
            self.recording.add_joints(msg.header.stamp.to_sec(), dict(zip(msg.name, msg.position)))

    def command(self, t, targets):
        with self._lock:
            self.recording.add_command(t, targets)

    def _poll(self):
        cond = rospy.rostime.get_rostime_cond()
        while not self._stop.is_set() and not rospy.is_shutdown():
            if not self._schedule.due(rospy.get_time()):
                with cond:
                    cond.wait(0.05)
                continue
            try:
                resp = self._state(self.model, '')
            except (rospy.ServiceException, OSError) as exc:
                if not self._stop.is_set():
                    self.error = 'get_model_state failed: %s' % exc
                return
            if resp.success:
                self._add_pose(resp.header.stamp.to_sec(), resp.pose)

    def stop(self):
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout=5)
        for sub in (self._sub, self._states_sub):
            if sub is not None:
                sub.unregister()
        if self._state is not None:
            self._state.close()
        return self.recording
