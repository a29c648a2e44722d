"""Fill a Recording from a live simulation: joint_states, the base pose, what a mover sends.

The base pose is polled with /gazebo/get_model_state every `period` s of sim time (its stamp is the
sim time of the step it saw): /gazebo/model_states would come every 1 ms step.
"""
import threading

import rospy
from gazebo_msgs.srv import GetModelState
from sensor_msgs.msg import JointState

from my_gurdy_description.errors import GurdyError
from my_gurdy_description.record.recording import Recording


class RosRecorder:
    """Records a robot's run into `self.recording` between start() and stop().

    ROS API:
      Subscribes  NS/joint_states (sensor_msgs/JointState)
      Calls       /gazebo/get_model_state (gazebo_msgs/GetModelState), every `period` sim s
    Commands are added by the caller (`command(t, targets)`), e.g. from a mover's send().
    """

    def __init__(self, joint_names, limits=None, namespace='/gurdy', model='gurdy', period=0.02):
        if not period > 0:
            raise GurdyError('the base pose period must be > 0')
        self.recording = Recording(list(joint_names), dict(limits or {}))
        self.ns, self.model, self.period = namespace, model, period
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._thread = None
        self._sub = None
        self.error = None

    def start(self, wait=30.0):
        rospy.wait_for_service('/gazebo/get_model_state', timeout=wait)
        self._state = rospy.ServiceProxy('/gazebo/get_model_state', GetModelState, persistent=True)
        self._sub = rospy.Subscriber(self.ns + '/joint_states', JointState, self._on_joints,
                                     queue_size=50)
        self._thread = threading.Thread(target=self._poll, name='base_pose', daemon=True)
        self._thread.start()

    def _on_joints(self, msg):
        with self._lock:
            self.recording.add_joints(msg.header.stamp.to_sec(), dict(zip(msg.name, msg.position)))

    def command(self, t, targets):
        with self._lock:
            self.recording.add_command(t, targets)

    def _poll(self):
        cond = rospy.rostime.get_rostime_cond()
        due = rospy.get_time()
        while not self._stop.is_set() and not rospy.is_shutdown():
            now = rospy.get_time()
            if now < due - self.period:          # time went back (a reset): start again
                due = now
            if now < due:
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
                p, o = resp.pose.position, resp.pose.orientation
                with self._lock:
                    self.recording.add_base(resp.header.stamp.to_sec(), (p.x, p.y, p.z),
                                            (o.x, o.y, o.z, o.w))
            due += self.period
            if due < now:                        # fell behind (fast mode): skip, do not burst
                due = now + self.period

    def stop(self):
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout=5)
        if self._sub is not None:
            self._sub.unregister()
        if getattr(self, '_state', None) is not None:
            self._state.close()
        return self.recording
