"""Driving a simulation through ROS, as a user would, for the behaviour benchmarks and the
rostests: a private master and `roslaunch my_gurdy_description <launch>` (RosBench, benchmarks),
the /gazebo services, a robot's topics and the sim clock (SimDriver, both).

Two ways to let sim time pass (SimDriver.advance()):
  stepped    the world paused, /gazebo/step_physics in chunks (fast mode: as fast as the physics
             goes, and the same inputs at the same sim times every run)
  streaming  the world running at its real_time_factor, the driver waiting on /clock (how a user
             drives it at real time)
Before each chunk a callback may publish; a changed message is given DELIVERY s of wall time to
arrive while the world is paused. After each stepped chunk the driver waits for the message of
the chunk's end on its sync topic (the robot's odom or joint_states) so what it reads belongs to
that sim time.
"""
import argparse
import json
import math
import os
import time

from my_gurdy_description import sim_math
from my_gurdy_description.errors import GurdyError
from my_gurdy_description.timing import steps_in
from my_gurdy_description.tools import launching, ros_master, screenshot

DELIVERY = 0.1            # s wall for a changed command to reach the paused simulation
SYNC_PERIOD = 0.02        # s sim: Gurdy's p3d plugin and joint_state_controller publish at 50 Hz
WALL_TIMEOUT = 60.0


def say(text):
    print('bench: %s' % text, flush=True)


class RosBench:
    """A launch file on a private master and a SimDriver for it (a context manager)."""

    def __init__(self, launch_file, args, log_path, stepped, controller):
        self.launch_file, self.args, self.log_path = launch_file, list(args), log_path
        self.stepped, self.controller = stepped, controller
        self._master = self.sim = self.driver = None

    def __enter__(self):
        os.makedirs(os.path.dirname(self.log_path), exist_ok=True)
        os.environ.pop('ROS_MASTER_URI', None)                  # always a private master
        self._master = ros_master.ensure()
        uri = self._master.__enter__()
        say('private ROS master at %s' % uri)
        self.sim = launching.start_launch(self.launch_file, self.args, self.log_path, say)
        try:
            import rospy
            launching.wait_sim_time_param(self.sim, self.log_path)
            rospy.init_node('gurdy_bench', anonymous=True, disable_signals=True)
            launching.wait_ready(self.sim, self.log_path, say=say)
            self.driver = SimDriver(self.stepped, self.controller, self._check)
        except BaseException:
            self.__exit__(None, None, None)
            raise
        return self.driver

    def _check(self):
        if self.sim.poll() is not None:
            raise GurdyError('the simulation exited; see %s' % self.log_path)

    def __exit__(self, *exc):
        if self.sim is not None:
            import rospy
            rospy.signal_shutdown('bench done')
            screenshot.stop_process_group(self.sim)
            self.sim = None
        if self._master is not None:
            self._master.__exit__(None, None, None)
            self._master = None


class SimDriver:
    """The /gazebo services, a robot's odom and joint_states and the sim clock of a running
    simulation (see the module docstring); rospy is initialised. `controller`: a controller of
    the robot's manager to wait for until it runs; `sync`: the robot's topic ('odom' or
    'joint_states', published every SYNC_PERIOD s sim) a stepped chunk waits for."""

    def __init__(self, stepped=True, controller=None, check=lambda: None, ns='/gurdy',
                 sync='odom'):
        import rospy
        from gazebo_msgs.srv import GetPhysicsProperties, SetModelState
        from gurdy_msgs.srv import StepPhysics
        from nav_msgs.msg import Odometry
        from sensor_msgs.msg import JointState
        from std_srvs.srv import Empty
        self.rospy, self.stepped, self._check, self.ns = rospy, stepped, check, ns
        self.sim_elapsed = 0.0          # s sim the driver let pass (advance)
        self.odom = self.joint_states = None
        # no queue limit: rospy keeps a connection's first queue_size for every subscriber of the
        # topic in this process, and a stepped chunk delivers its messages in one burst
        self._subs = [rospy.Subscriber(ns + '/odom', Odometry, self._on_odom, queue_size=None),
                      rospy.Subscriber(ns + '/joint_states', JointState, self._on_joint_states,
                                       queue_size=None)]
        self._sync = sync
        names = ('reset_simulation', 'pause_physics', 'unpause_physics', 'set_model_state',
                 'step_physics', 'get_physics_properties')
        for name in names:
            rospy.wait_for_service('/gazebo/' + name, timeout=WALL_TIMEOUT)
        self.reset_simulation = rospy.ServiceProxy('/gazebo/reset_simulation', Empty)
        self.pause = rospy.ServiceProxy('/gazebo/pause_physics', Empty)
        self.unpause = rospy.ServiceProxy('/gazebo/unpause_physics', Empty)
        self.set_model_state = rospy.ServiceProxy('/gazebo/set_model_state', SetModelState)
        self.step = rospy.ServiceProxy('/gazebo/step_physics', StepPhysics)
        self.time_step = rospy.ServiceProxy('/gazebo/get_physics_properties',
                                            GetPhysicsProperties)().time_step
        self.wait_for(lambda: self._synced() is not None, 'no %s/%s' % (ns, sync))
        if controller:
            self.wait_running(controller)
        if self.stepped:
            self.pause()
        self.time = self.sim_time()
        self.started = time.monotonic()

    def wait_running(self, name):
        """Until controller `name` runs (its behaviour spawner has switched it in)."""
        from controller_manager_msgs.srv import ListControllers
        service = self.ns + '/controller_manager/list_controllers'
        self.rospy.wait_for_service(service, timeout=WALL_TIMEOUT)
        listing = self.rospy.ServiceProxy(service, ListControllers)
        self.wait_for(lambda: any(c.name == name and c.state == 'running'
                                  for c in listing().controller), '%s running' % name)

    def speed(self):
        """(sim s let pass, wall s since ready, their ratio)."""
        wall = time.monotonic() - self.started
        return self.sim_elapsed, wall, self.sim_elapsed / wall

    def close(self):
        """Stop listening and leave the world running."""
        for sub in self._subs:
            sub.unregister()
        self.unpause()

    # -- waiting ---------------------------------------------------------------------------
    def _on_odom(self, msg):
        self.odom = msg

    def _on_joint_states(self, msg):
        self.joint_states = msg

    def _synced(self):
        return self.odom if self._sync == 'odom' else self.joint_states

    def wait_for(self, check, what, timeout=WALL_TIMEOUT):
        deadline = time.monotonic() + timeout
        while not check():
            self._check()
            if time.monotonic() > deadline:
                raise GurdyError('%s within %.0f s wall' % (what, timeout))
            time.sleep(0.001)

    def sim_time(self):
        return self.rospy.get_rostime().to_sec()

    def subscriber_ready(self, publisher):
        self.wait_for(lambda: publisher.get_num_connections() > 0,
                      '%s has no subscriber' % publisher.name)

    # -- sim time ----------------------------------------------------------------------------
    def restart(self):
        """/gazebo/reset_simulation: time 0, the robot at its spawn state, every controller
        restarted (so a behaviour starts afresh at a known sim time)."""
        self.reset_simulation()
        self.time = 0.0
        if not self.stepped:
            self.wait_for(lambda: self.sim_time() < 1.0, '/clock back to 0 after the reset')

    def steps(self, count):
        """`count` physics steps (paused); the sim time reached, once the sync topic's message
        of that time has arrived."""
        reply = self.step(count)
        if not reply.success:
            raise GurdyError('step_physics: %s' % reply.status_message)
        self.time = reply.sim_time.to_sec()
        # the topic's last message up to this time is stamped within one period of it (whatever
        # the phase of its publishing; for a topic published at multiples of the period, the
        # first message that passes is the one at or before the time reached)
        last = self.time - SYNC_PERIOD
        self.wait_for(lambda: self._synced().header.stamp.to_sec() >= last - 1e-6,
                      '%s/%s at %.3f s sim' % (self.ns, self._sync, last))
        return self.time

    def advance(self, seconds, before=None, after=None, chunk=0.1):
        """Let `seconds` of sim time pass in chunks; before() may publish (returns True when
        what it sent changed), after() reads."""
        for _ in range(max(1, int(round(seconds / chunk)))):
            self.sim_elapsed += chunk
            changed = before() if before else False
            target = self.time + chunk
            if self.stepped:
                if changed:
                    time.sleep(DELIVERY)
                self.steps(steps_in(chunk, self.time_step))
            else:
                self.wait_for(lambda: self.sim_time() >= target - 1e-9,
                              'sim time %.2f s' % target)
                self.time = self.sim_time()
            if after:
                after()

    # -- commands and readings ---------------------------------------------------------------
    @staticmethod
    def send(pubs, targets, delivery=0.3):
        """Publish {joint: value} on pubs {joint: publisher} (paused) and give the messages
        `delivery` s of wall time to arrive."""
        for joint, value in targets.items():
            pubs[joint].publish(value)
        time.sleep(delivery)

    def joints(self):
        """{joint: position} of the latest joint_states."""
        msg = self.joint_states
        return dict(zip(msg.name, msg.position))

    def joints_at(self, targets, tolerance=0.1, sim_timeout=0.5, every=20):
        """Sim seconds (stepped in `every`-step chunks) until every joint is within tolerance of
        its target; AssertionError if not within sim_timeout."""
        taken = 0
        while taken * self.time_step <= sim_timeout + 1e-9:
            taken += every
            self.steps(every)
            errors = {j: abs(self.joints()[j] - v) for j, v in targets.items()}
            if max(errors.values()) <= tolerance:
                return taken * self.time_step
        raise AssertionError('not at target after %.2f s sim: %s' % (
            taken * self.time_step, ', '.join(
                '%s off by %.3f' % kv for kv in errors.items() if kv[1] > tolerance)))

    def pose(self):
        """(x, y, yaw, tilt deg) of base_link from the latest odom."""
        p, q = self.odom.pose.pose.position, self.odom.pose.pose.orientation
        quat = (q.x, q.y, q.z, q.w)
        return (p.x, p.y, sim_math.rpy_from_quaternion(quat)[2],
                math.degrees(sim_math.tilt_from_quaternion(quat)))

    def put(self, z, rpy):
        """/gazebo/set_model_state: Gurdy at (0, 0, z) in orientation rpy, at rest."""
        from gazebo_msgs.msg import ModelState
        state = ModelState(model_name='gurdy', reference_frame='world')
        state.pose.position.z = z
        q = sim_math.quaternion_from_rpy(*rpy)
        o = state.pose.orientation
        o.x, o.y, o.z, o.w = q
        reply = self.set_model_state(state)
        if not reply.success:
            raise GurdyError('set_model_state: %s' % reply.status_message)


def mode_args(stepped):
    """The launch args of a mode: fast (real_time_factor 0) when stepped, else real time."""
    return ['gui:=false', 'real_time_factor:=%s' % ('0' if stepped else '1')]


def mode_name(stepped):
    return 'fast mode (stepped)' if stepped else 'real time'


def mode_parser(description):
    """The command line every ROS benchmark shares: --mode, and --rows for bench_behaviours."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument('--mode', choices=('fast', 'real'), default='fast',
                        help='fast: stepped at real_time_factor 0; real: real time')
    parser.add_argument('--rows', metavar='JSON', help=argparse.SUPPRESS)
    return parser


def write_rows(path, rows, speed):
    """The figures of a run and its (sim s, wall s) for bench/behaviours.py."""
    if path:
        with open(path, 'w') as f:
            json.dump({'rows': rows, 'sim': speed[0], 'wall': speed[1]}, f)
