"""Helpers shared by the rostest nodes: wait for topics, sample messages, call /gazebo services."""
import contextlib
import math
import os
import subprocess
import threading
import time

import rospy
from gazebo_msgs import srv as gsrv
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64
from std_srvs.srv import Empty

from my_gurdy_description import sim_math

WALL_TIMEOUT = 60.0
ARTIFACTS = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__)))),
                         'build', 'artifacts')
JOINTS = ['head_upperlegM%d_joint' % n for n in (1, 2, 3)] + \
    ['upperlegM%d_lowerlegM%d_joint' % (n, n) for n in (1, 2, 3)]


_FOUND = {}


def rosrun(package, executable):
    """The command `rosrun package executable` runs, as a list: rosrun finds the executable the
    first time (so a user's rosrun is what is tested), later commands run what it found, as
    rosrun would (Debian's rosrun costs ~0.5 s of CPU on its own: catkin_find up to 4 times)."""
    key = (package, executable)
    if key not in _FOUND:
        found = subprocess.run(['rosrun', '--prefix', 'echo', package, executable],
                               capture_output=True, text=True, timeout=60)
        path = found.stdout.strip()
        assert found.returncode == 0 and os.access(path, os.X_OK), found.stdout + found.stderr
        _FOUND[key] = path
    return [_FOUND[key]]


class Recorder:
    """Keeps every message of a topic (with its arrival sim time)."""

    def __init__(self, topic, msg_type):
        self.msgs = []
        self.lock = threading.Lock()
        self.sub = rospy.Subscriber(topic, msg_type, self._cb, queue_size=1000)

    def _cb(self, msg):
        with self.lock:
            self.msgs.append(msg)

    def clear(self):
        with self.lock:
            self.msgs = []

    def last(self):
        with self.lock:
            return self.msgs[-1] if self.msgs else None

    def wait(self, count=1, timeout=WALL_TIMEOUT):
        deadline = time.time() + timeout
        while time.time() < deadline:
            with self.lock:
                if len(self.msgs) >= count:
                    return list(self.msgs)
            time.sleep(0.01)
        raise AssertionError('%s: %d messages within %.0f s wall, wanted %d'
                             % (self.sub.name, len(self.msgs), timeout, count))

    def wait_connected(self, timeout=WALL_TIMEOUT):
        """Until a publisher is connected (messages sent from now on are received)."""
        deadline = time.time() + timeout
        while self.sub.get_num_connections() == 0:
            if time.time() > deadline:
                raise AssertionError('%s: no publisher connected' % self.sub.name)
            time.sleep(0.01)

    def unregister(self):
        self.sub.unregister()


def service(name, srv_type, timeout=WALL_TIMEOUT):
    rospy.wait_for_service(name, timeout)
    return rospy.ServiceProxy(name, srv_type)


def gazebo(name, srv_type=Empty):
    return service('/gazebo/' + name, srv_type)


@contextlib.contextmanager
def world_rate(max_update_rate):
    """The world's max_update_rate (steps per wall s; 0: as fast as it goes) set for a while with
    /gazebo/set_physics_properties, then put back. A test whose subject needs no sim time runs
    its world at real time, so that a world stepping as fast as it can does not take a core from
    the processes under test."""
    get = gazebo('get_physics_properties', gsrv.GetPhysicsProperties)
    put = gazebo('set_physics_properties', gsrv.SetPhysicsProperties)
    now = get()

    def set_rate(rate):
        reply = put(gsrv.SetPhysicsPropertiesRequest(now.time_step, rate, now.gravity,
                                                     now.ode_config))
        assert reply.success, reply.status_message
    set_rate(max_update_rate)
    try:
        yield
    finally:
        set_rate(now.max_update_rate)


def sim_now():
    msg = rospy.wait_for_message('/clock', Clock, timeout=WALL_TIMEOUT)
    return msg.clock.to_sec()


def wait_sim(seconds):
    """Let `seconds` of sim time pass (the world must be unpaused)."""
    start = sim_now()
    deadline = time.time() + WALL_TIMEOUT
    while sim_now() < start + seconds:
        if time.time() > deadline:
            raise AssertionError('sim time did not advance %.2f s' % seconds)
        time.sleep(0.002)


def joint_positions(ns='/gurdy'):
    msg = rospy.wait_for_message(ns + '/joint_states', JointState, timeout=WALL_TIMEOUT)
    return dict(zip(msg.name, msg.position)), msg


def command_publishers(joints, ns='/gurdy'):
    """Latched command publishers of the joints' position controllers, once every one of those
    controllers runs (a controller subscribes when loaded, and starting it replaces a command
    it got before with a hold of the current position, as upstream)."""
    pubs = {j: rospy.Publisher('%s/%s_position_controller/command' % (ns, j), Float64, queue_size=1,
                               latch=True) for j in joints}
    wait_controllers_running(['%s_position_controller' % j for j in joints], ns)
    deadline = time.time() + WALL_TIMEOUT
    while any(p.get_num_connections() == 0 for p in pubs.values()):
        if time.time() > deadline:
            raise AssertionError('command topics have no subscriber')
        time.sleep(0.05)
    return pubs


def wait_controllers_running(names, ns='/gurdy'):
    """Until every controller in `names` runs in ns's controller manager (AssertionError after
    WALL_TIMEOUT)."""
    from controller_manager_msgs.srv import ListControllers
    listing = service(ns + '/controller_manager/list_controllers', ListControllers)
    deadline = time.time() + WALL_TIMEOUT
    while True:
        running = {c.name for c in listing().controller if c.state == 'running'}
        missing = sorted(set(names) - running)
        if not missing:
            return
        if time.time() > deadline:
            raise AssertionError('controllers not running: %s' % ', '.join(missing))
        time.sleep(0.05)


def send_paused(pubs, targets):
    """Pause, publish the targets, let them arrive, unpause: the commands take effect at a known
    sim time (returned), whatever the test's own latency."""
    from gazebo_msgs.srv import GetWorldProperties
    gazebo('pause_physics')()
    for joint, value in targets.items():
        pubs[joint].publish(value)
    time.sleep(0.3)
    start = gazebo('get_world_properties', GetWorldProperties)().sim_time
    gazebo('unpause_physics')()
    return start


def wait_joints_at(targets, tolerance=0.1, sim_timeout=0.5, ns='/gurdy', start=None):
    """Sim seconds until every joint is within tolerance of its target (AssertionError if never),
    from `start` (sim s) or else from the first joint_states seen."""
    deadline = time.time() + WALL_TIMEOUT
    while time.time() < deadline:
        pos, msg = joint_positions(ns)
        t = msg.header.stamp.to_sec()
        start = t if start is None else start
        errors = {j: abs(pos[j] - v) for j, v in targets.items()}
        if max(errors.values()) <= tolerance:
            return t - start
        if t - start > sim_timeout:
            raise AssertionError('not at target after %.2f s sim: %s' % (
                t - start, ', '.join('%s off by %.3f' % kv for kv in errors.items() if kv[1] > tolerance)))
    raise AssertionError('no joint_states progress')


def tilt_deg(q):
    """The tilt of a geometry_msgs/Quaternion, in degrees."""
    return math.degrees(sim_math.tilt_from_quaternion((q.x, q.y, q.z, q.w)))


def model_state(name='gurdy'):
    return gazebo('get_model_state', gsrv.GetModelState)(name, '')


def run_command_script(ns, seconds=1.5):
    """Paused: reset the simulation, send two commands; then run `seconds` of sim time and
    return {stamp ns: positions} of ns/joint_states (the world is left paused)."""
    pause, unpause = gazebo('pause_physics'), gazebo('unpause_physics')
    pause()
    gazebo('reset_simulation')()
    pubs = command_publishers(['head_upperlegM1_joint', 'upperlegM1_lowerlegM1_joint'], ns=ns)
    pubs['head_upperlegM1_joint'].publish(-1.2)
    pubs['upperlegM1_lowerlegM1_joint'].publish(-1.0)
    time.sleep(0.5)   # delivered while paused
    rec = Recorder(ns + '/joint_states', JointState)
    rec.wait_connected()
    unpause()
    deadline = time.time() + WALL_TIMEOUT
    while time.time() < deadline:
        msgs = list(rec.msgs)
        if msgs and msgs[-1].header.stamp.to_sec() >= seconds:
            break
        time.sleep(0.01)
    pause()
    rec.unregister()
    for p in pubs.values():
        p.unregister()
    return {m.header.stamp.to_nsec(): tuple(m.position) for m in rec.msgs
            if m.header.stamp.to_sec() <= seconds}


def assert_same_script_same_joint_states(test, ns):
    """The same command script, run twice from a reset, gives bit-identical joint_states."""
    a = run_command_script(ns)
    b = run_command_script(ns)
    common = sorted(set(a) & set(b))
    test.assertGreater(len(common), 60)   # 50 Hz over 1.5 s, both runs
    test.assertGreater(abs(a[common[-1]][0] - a[common[0]][0]), 0.5)  # it really moved
    for stamp in common:
        test.assertEqual(a[stamp], b[stamp], 'differs at t=%.3f' % (stamp * 1e-9))
    gazebo('unpause_physics')()


def walker_session(ns='/gurdy'):
    """(odom Recorder, cmd_vel publisher) once odom arrives and the walker subscribes cmd_vel,
    after 2 s sim for the walker's stand pose to settle."""
    from geometry_msgs.msg import Twist
    from nav_msgs.msg import Odometry
    odom = Recorder(ns + '/odom', Odometry)
    cmd = rospy.Publisher(ns + '/cmd_vel', Twist, queue_size=1)
    odom.wait()
    deadline = time.time() + WALL_TIMEOUT
    while cmd.get_num_connections() == 0 and time.time() < deadline:
        time.sleep(0.05)
    wait_sim(2.0)
    return odom, cmd


def yaw_of(q):
    """The yaw of a geometry_msgs/Quaternion, rad."""
    return sim_math.rpy_from_quaternion((q.x, q.y, q.z, q.w))[2]
