"""The simulation server node: Gazebo's ROS API (gazebo_ros_api_plugin) over the pybullet world.

ROS API (node name `gazebo`, so `~x` is `/gazebo/x`):
  Services  ~spawn_urdf_model (gazebo_msgs/SpawnModel)   ~delete_model (gazebo_msgs/DeleteModel)
            ~get_model_state (GetModelState)   ~set_model_state (SetModelState)
            ~set_model_configuration (SetModelConfiguration)   ~get_world_properties
            ~reset_simulation ~reset_world ~pause_physics ~unpause_physics (std_srvs/Empty)
            ~step_physics (gurdy_msgs/StepPhysics: N steps while paused, run by the loop in
            slices with the other services answered between them; requests queue, pause,
            unpause and reset cancel them: see gazebo/stepping.py)
  Topics    /clock (rosgraph_msgs/Clock)   ~model_states (gazebo_msgs/ModelStates)
  Params    ~world_name (worlds/empty.world: its physics and models, see gazebo/worlds.py)
            ~time_step, ~real_time_factor (0 = as fast as possible): override the world's
            ~paused (false)  ~gui (false)  ~pub_clock_frequency (0 = every step)  ~verbose (false)
            ~web (false) ~web_host ~web_port ~web_rate: the browser view (web/view.py)
  Sets      /use_sim_time true (unless already set false).
The rest of gazebo_ros' API is gazebo/api.py's. Per spawned model, its <gazebo> plugins get
their own ROS interfaces (see gazebo/plugins.py).

Lockstep: sim time advances only with physics steps; while paused nothing steps or publishes, but
the services answer. Services and the stepping loop share one lock, so a service sees a whole step;
the loop holds it for one batch of steps at most (FAST_BATCH), a step request too. The ROS
endpoints a service makes or removes (a spawned model's plugins) are made and unregistered after
the lock is released (ros_util.endpoints_after): the loop never waits on the master.
"""
import logging
import os
import threading
import time

import rospy
from rosgraph_msgs.msg import Clock
from std_srvs.srv import Empty, EmptyResponse
from gazebo_msgs import msg as gmsg, srv as gsrv
from gurdy_msgs.srv import StepPhysics, StepPhysicsResponse

from ..control import bank as control_bank
from ..errors import GurdyError
from ..sim.world import World, give_back_memory
from ..sim.simulation import Simulation
from .. import sim_math
from ..ros_util import (check_model_name, check_ros_name, endpoints_after, init_node,
                        sim_publisher)
from . import conversions as conv
from .plugins import attach_plugins
from . import bounds
from . import stepping
from .pacing import Pacer, Throttle
from . import worlds
from .api import GazeboApi
from ..web import view as web_view


# /clock is due every step (or at pub_clock_frequency), but is sent at most once per this much
# wall time: every node with use_sim_time subscribes to it, and each subscriber costs a socket
# write and the node a wake-up. Real time: every 4 ms, once per burst of steps between two sleeps
# of the loop (pacing.SLACK); a publish to 3 subscribers cost ~45 us of CPU, about a physics
# step (python3 -m my_gurdy_description.bench.speed prints the server's CPU). Fast mode: 500 per
# wall second, i.e. sim time seen in ~0.04 s increments at 20x.
CLOCK_WALL_PERIOD = {'real_time': 0.004, 'fast': 0.002}   # s
FAST_BATCH = 20             # fast mode: steps per lock hold, between two yields to services
# Fast mode steps on the CPU its nodes leave (the loop thread at nice 10): a node that is due
# runs at once, so its reaction costs less sim time, and a test's own processes are not slowed
# by a server spinning beside them on a two-core machine. Real time: the niceness it started
# with.
FAST_NICE = 10
# s of wall time after the server starts at which numba loads the controller kernels if no
# controller started before: importing numba and loading its cache take ~0.5 s of CPU, which
# would slow a launch's spawn and controller loading on two cores (python3 -m
# my_gurdy_description.bench.launch prints the launch's parts)
KERNEL_LOAD_DELAY = 3.0


def _number_param(name, default):
    """A number parameter; absent or '' (the launch file's empty default, which also replaces a
    value an earlier run left on the parameter server) gives the world file's value."""
    value = rospy.get_param(name, '')
    if value == '':
        return float(default)
    try:
        return float(value)
    except (TypeError, ValueError):
        raise GurdyError('%s must be a number, got %r' % (rospy.resolve_name(name), value))


class GazeboServer:
    """The /gazebo services and topics; see the module docstring for the ROS API."""

    def __init__(self):
        spec = worlds.load_spec(rospy.get_param('~world_name', 'worlds/empty.world'))
        self.time_step = _number_param('~time_step', spec.time_step)
        self.real_time_factor = _number_param('~real_time_factor', spec.real_time_factor)
        self.paused = bool(rospy.get_param('~paused', False))
        self.verbose = bool(rospy.get_param('~verbose', False))
        if self.real_time_factor < 0:
            raise GurdyError('real_time_factor must be >= 0, got %g' % self.real_time_factor)
        bounds.check_time_step('time_step', self.time_step)
        if rospy.get_param('/use_sim_time', None) is None:
            rospy.set_param('/use_sim_time', True)
        # numba loads the compiled controller kernels in the background once the first
        # controller starts, or after KERNEL_LOAD_DELAY (the Python ones serve until then)
        control_bank.load_compiled_kernels(background=True, delay=KERNEL_LOAD_DELAY)
        self.world = World(time_step=self.time_step, gravity=spec.gravity, ground=False,
                           solver_iterations=spec.ode['sor_pgs_iters'],
                           gui=bool(rospy.get_param('~gui', False)))
        self.sim = Simulation(self.world)
        self.world.subscribe(self._on_world_event)
        self.lock = threading.RLock()
        self.plugins = {}  # model name -> list of plugin objects
        self.step_queue = stepping.StepQueue()     # step_physics requests, run by the loop
        self.closed = False
        self.clock_pub = sim_publisher('/clock', Clock)
        self.states_pub = sim_publisher('~model_states', gmsg.ModelStates)
        self.clock_throttle_hz = float(rospy.get_param('~pub_clock_frequency', 0))
        # the plugins' noise streams (gazebo/more_plugins.py noise_rng)
        self.noise_seed = rospy.get_param('/gazebo/noise_seed', 0)
        self.clock_throttle = Throttle(self.clock_throttle_hz, self.time_step)
        self.states_throttle = Throttle(0, self.time_step)
        self._clock_msg = Clock()
        self._clock_wall = 0.0
        self.refresh_pacing()
        with self.lock:
            self.api = GazeboApi(self, spec)    # the world file's models: in before any service
        # spawn_urdf_model first: spawn_model waits for it (on spawn_gurdy.launch's critical
        # path) and a call is served at once, while the other services are being advertised
        self._advertise()
        self.api.advertise()
        self._publish_clock(force=True)
        self.web = web_view.start(self)

    def refresh_pacing(self):
        """After a change of time_step or real_time_factor (the loop picks them up)."""
        fast = self.real_time_factor == 0
        self._clock_wall_period = CLOCK_WALL_PERIOD['fast' if fast else 'real_time']
        set_priority(FAST_NICE if fast else 0)

    # ---- services ---------------------------------------------------------------------------
    def _advertise(self):
        s = rospy.Service
        self.services = [
            s('~spawn_urdf_model', gsrv.SpawnModel, self._locked(self.spawn_urdf_model)),
            s('~delete_model', gsrv.DeleteModel, self._locked(self.delete_model)),
            s('~get_model_state', gsrv.GetModelState, self._locked(self.get_model_state)),
            s('~set_model_state', gsrv.SetModelState, self._locked(self.set_model_state)),
            s('~set_model_configuration', gsrv.SetModelConfiguration,
              self._locked(self.set_model_configuration)),
            s('~get_world_properties', gsrv.GetWorldProperties, self._locked(self.get_world_properties)),
            s('~reset_simulation', Empty, self._locked(self.reset_simulation)),
            s('~reset_world', Empty, self._locked(self.reset_world)),
            s('~pause_physics', Empty, self._locked(self.pause_physics)),
            s('~unpause_physics', Empty, self._locked(self.unpause_physics)),
            s('~step_physics', StepPhysics, self.step_physics),   # takes the lock itself
        ]

    def _locked(self, handler):
        """handler under the lock; the ROS endpoints it makes or removes (a spawned model's
        plugins, a deleted one's) are made and unregistered after the lock is released. A
        spawned model whose endpoints cannot be made is removed again: the spawn fails."""
        def call(req):
            with endpoints_after(self.lock) as batch:
                if self.verbose:
                    rospy.loginfo('service %s', handler.__name__)
                resp = handler(req)
            if batch.errors and handler == self.spawn_urdf_model and resp.success:
                with endpoints_after(self.lock):
                    if req.model_name in self.world.models:
                        self._remove(req.model_name)
                return self._spawn_failed(req.model_name, batch.errors[0])
            for error in batch.errors:
                rospy.logerr('%s: %s', handler.__name__, error)
            return resp
        return call

    def spawn_urdf_model(self, req):
        name = req.model_name
        try:        # names first: a robot that cannot get its ROS interface is not spawned
            check_model_name(name)
            if req.robot_namespace:
                check_ros_name(req.robot_namespace, 'robot namespace')
        except GurdyError as e:
            return gsrv.SpawnModelResponse(False, 'SpawnModel: Failure - %s.' % e)
        if name in self.world.models:
            return gsrv.SpawnModelResponse(
                False, 'SpawnModel: Failure - entity [%s] already exists.' % name)
        pos, q = conv.pose_from_msg(req.initial_pose)
        if req.reference_frame not in ('', 'world', 'map', '/map'):
            try:
                ref = self._frame(req.reference_frame)
            except GurdyError as e:
                return gsrv.SpawnModelResponse(False, 'SpawnModel: Failure - %s' % e)
            pos, q = sim_math.compose_pose(ref[0], ref[1], pos, q)
        try:
            robot = self.world.spawn(name, req.model_xml, namespace=req.robot_namespace or None,
                                     pose=(pos, q))
            self.sim.add_robot(robot)
            self.plugins[name] = attach_plugins(self, robot)
        except (GurdyError, rospy.ServiceException) as e:
            return self._spawn_failed(name, str(e))
        except Exception as e:   # a model we cannot handle must not take the world down
            return self._spawn_failed(name, '%s: %s' % (type(e).__name__, e))
        rospy.loginfo('Spawned model [%s]', name)
        return gsrv.SpawnModelResponse(True, 'SpawnModel: Successfully spawned entity')

    def _spawn_failed(self, name, why):
        if name in self.world.models:
            self._remove(name)
        give_back_memory()
        rospy.logerr('SpawnModel: Failure - %s', why)
        return gsrv.SpawnModelResponse(False, 'SpawnModel: Failure - %s' % why)

    def _remove(self, name):
        for plugin in self.plugins.pop(name, []):
            plugin.shutdown()
        robot = self.world.models[name]
        self.sim.remove_robot(robot)
        self.world.delete(name)

    def delete_model(self, req):
        if req.model_name not in self.world.models:
            return gsrv.DeleteModelResponse(False, 'DeleteModel: model [%s] does not exist' % req.model_name)
        self._remove(req.model_name)
        give_back_memory()
        rospy.loginfo('Deleted model [%s]', req.model_name)
        return gsrv.DeleteModelResponse(True, 'DeleteModel: successfully deleted model')

    def _frame(self, name):
        """(position, orientation) of a model (or 'model::link' = the model's base) in the world."""
        model = name.split('::')[0]
        if model not in self.world.models:
            raise GurdyError('reference frame [%s] does not exist' % name)
        return self.world.models[model].base_pose()

    def get_model_state(self, req):
        resp = gsrv.GetModelStateResponse()
        robot = self.world.models.get(req.model_name)
        if robot is None:
            resp.success = False
            resp.status_message = 'GetModelState: model [%s] does not exist' % req.model_name
            return resp
        pos, q = robot.base_pose()
        lin, ang = robot.base_twist()
        frame = req.relative_entity_name
        if frame not in ('', 'world', 'map', '/map'):
            try:
                fpos, fq = self._frame(frame)
            except GurdyError as e:
                resp.success, resp.status_message = False, 'GetModelState: %s' % e
                return resp
            pos, q = sim_math.relative_pose(fpos, fq, pos, q)
            inv = sim_math.quaternion_conjugate(fq)
            lin, ang = sim_math.rotate(inv, lin), sim_math.rotate(inv, ang)
        resp.header.stamp = self._now()
        resp.header.frame_id = frame
        conv.pose_to_msg(pos, q, resp.pose)
        conv.twist_to_msg(lin, ang, resp.twist)
        resp.success, resp.status_message = True, 'GetModelState: got properties'
        return resp

    def set_model_state(self, req):
        st = req.model_state
        robot = self.world.models.get(st.model_name)
        if robot is None:
            return gsrv.SetModelStateResponse(
                False, 'SetModelState: model [%s] does not exist' % st.model_name)
        if robot.static:    # a static model does not move (Gazebo: it has no dynamics)
            return gsrv.SetModelStateResponse(
                False, 'SetModelState: model [%s] is static: it cannot be moved' % st.model_name)
        pos, q = conv.pose_from_msg(st.pose)
        lin, ang = conv.twist_from_msg(st.twist)
        if not conv.is_finite(*pos, *q, *lin, *ang):
            return gsrv.SetModelStateResponse(False, 'SetModelState: pose or twist is not finite')
        if st.reference_frame not in ('', 'world', 'map', '/map'):
            try:
                fpos, fq = self._frame(st.reference_frame)
            except GurdyError as e:
                return gsrv.SetModelStateResponse(False, 'SetModelState: %s' % e)
            pos, q = sim_math.compose_pose(fpos, fq, pos, q)
            lin, ang = sim_math.rotate(fq, lin), sim_math.rotate(fq, ang)
        try:
            robot.set_base_state(pos, q, lin, ang)
        except GurdyError as e:
            return gsrv.SetModelStateResponse(False, 'SetModelState: %s (nothing set)' % e)
        return gsrv.SetModelStateResponse(True, 'SetModelState: set model state done')

    def set_model_configuration(self, req):
        robot = self.world.models.get(req.model_name)
        if robot is None:
            return gsrv.SetModelConfigurationResponse(
                False, 'SetModelConfiguration: model [%s] does not exist' % req.model_name)
        if len(req.joint_names) != len(req.joint_positions):
            return gsrv.SetModelConfigurationResponse(
                False, 'SetModelConfiguration: joint_names and joint_positions differ in length')
        if not conv.is_finite(*req.joint_positions):
            return gsrv.SetModelConfigurationResponse(
                False, 'SetModelConfiguration: joint positions must be finite')
        try:
            robot.set_joint_positions(dict(zip(req.joint_names, req.joint_positions)))
        except GurdyError as e:
            return gsrv.SetModelConfigurationResponse(
                False, 'SetModelConfiguration: %s (no joint set)' % e)
        for name, value in zip(req.joint_names, req.joint_positions):
            if name in robot.hw.joints:
                robot.hw.joints[name].hold_position = value
        # gazebo_ros_pkgs #93 fixed: controllers on these joints now hold the new positions.
        for plugin in self.plugins.get(req.model_name, []):
            plugin.joints_set(self.world.time, req.joint_names)
        return gsrv.SetModelConfigurationResponse(True, 'SetModelConfiguration: success')

    def _on_world_event(self, event, robot):
        if event == 'restore':    # the guard put it back: its controllers hold the positions
            for plugin in self.plugins.get(robot.name, []):
                plugin.joints_set(self.world.time, list(robot.joints))

    def get_world_properties(self, req):
        resp = gsrv.GetWorldPropertiesResponse()
        resp.sim_time = self.world.time
        resp.model_names = list(self.world.models)
        resp.rendering_enabled = False
        resp.success, resp.status_message = True, 'GetWorldProperties: got properties'
        return resp

    def reset_simulation(self, req):
        self._cancel_steps('reset_simulation')
        self.world.reset_simulation()
        for robot in self.world.models.values():
            for joint in robot.hw.joints.values():
                joint.hold_position = None
        for plugins in self.plugins.values():
            for plugin in plugins:
                plugin.reset(self.world.time)
        self.clock_throttle.reset()
        self.states_throttle.reset()
        self._publish_clock(force=True)
        return EmptyResponse()

    def reset_world(self, req):
        self.world.reset_world()
        return EmptyResponse()

    def pause_physics(self, req):
        self.paused = True
        self._cancel_steps('pause_physics')
        self._publish_clock(force=True)
        return EmptyResponse()

    def unpause_physics(self, req):
        self.paused = False
        self._cancel_steps('unpause_physics')
        return EmptyResponse()

    def step_physics(self, req):
        """Queues the request for the loop (gazebo/stepping.py) and waits for its end without
        holding the lock: the other services are answered while it runs."""
        with self.lock:
            why = stepping.refusal(self.paused, req.steps)
            if why is not None:
                return StepPhysicsResponse(False, 'StepPhysics: %s' % why, self._sim_stamp(), 0)
            request = self.step_queue.submit(req.steps)
        while not request.wait(0.1):
            if self.closed or rospy.is_shutdown():
                with self.lock:
                    self._cancel_steps('shutdown')
        return StepPhysicsResponse(request.success, 'StepPhysics: %s' % request.message,
                                   rospy.Time(*divmod(request.stamp, 1000000000)), request.done)

    def _cancel_steps(self, why):
        """Under the lock: the running and queued step requests end here."""
        if self.step_queue.cancel(why, self.world.time_ns):
            self._publish_clock(force=True)

    def _step_requested(self):
        """Under the lock, paused: one slice of the head step request; False when none waits."""
        k = self.step_queue.next_slice(FAST_BATCH)
        if not k:
            return False
        self.step_once(k)
        if self.step_queue.took(k, self.world.time_ns) is not None:
            self._publish_clock(force=True)
        return True

    # ---- stepping ---------------------------------------------------------------------------
    def _sim_stamp(self):
        return rospy.Time(*divmod(self.world.time_ns, 1000000000))

    def _now(self):
        return rospy.Time.from_sec(self.world.time)

    def _publish_clock(self, force=False):
        # Due by sim time (pub_clock_frequency), and at most once per CLOCK_WALL_PERIOD.
        if force or (self.clock_throttle.due(self.world.steps)
                     and time.perf_counter() - self._clock_wall >= self._clock_wall_period):
            self._clock_wall = time.perf_counter()
            self._clock_msg.clock = self._sim_stamp()
            self.clock_pub.publish(self._clock_msg)
            set_own_time(self._clock_msg.clock)

    def _publish_model_states(self):
        if self.states_pub.get_num_connections() == 0 or not self.states_throttle.due(self.world.steps):
            return
        msg = gmsg.ModelStates()
        for name, robot in self.world.models.items():
            msg.name.append(name)
            msg.pose.append(conv.pose_to_msg(*robot.base_pose()))
            msg.twist.append(conv.twist_to_msg(*robot.base_twist()))
        self.states_pub.publish(msg)

    def step_once(self, n=1):
        """n physics steps with controllers and sensors, then the world topics."""
        self.sim.step(n)
        self._publish_clock()
        self._publish_model_states()
        self.api.after_step()

    def _per_step_topics(self):
        """Does a subscriber want the world's state after every step (Gazebo publishes
        model_states and link_states at every world update)?"""
        return (self.states_pub.get_num_connections() > 0
                or self.api.link_states_pub.get_num_connections() > 0)

    def spin(self):
        """Step until shutdown: paced to real_time_factor, or (0) as fast as possible in
        batches of FAST_BATCH steps per lock hold (services wait at most one batch). Paced,
        the steps due before the next sleep run as one batch (Pacer.burst: the same schedule as
        a wait after every step, with the per-batch work of the server done once), one step at
        a time while a subscriber wants the world's state after every step."""
        pacing = None
        while not rospy.is_shutdown():
            if pacing != (self.time_step, self.real_time_factor):   # set_physics_properties
                pacing = (self.time_step, self.real_time_factor)
                pacer = Pacer(*pacing)
            with self.lock:
                if self.closed:
                    self._cancel_steps('shutdown')
                    break
                paused = self.paused
                stepped = paused and self._step_requested()
                if not paused:
                    batch = pacer.burst(1 if self._per_step_topics() else FAST_BATCH)
                    try:
                        self.step_once(batch)
                    except (AttributeError, rospy.ROSException):
                        if rospy.is_shutdown():   # rospy closed the publishers under us
                            break
                        raise
            if stepped:
                pacer.restart()
                time.sleep(0)   # between two slices of a step request: services get the lock
            elif paused:
                pacer.restart()
                time.sleep(0.005)
            elif not pacer.period:
                time.sleep(0)   # let service threads waiting for the lock in
            else:
                pacer.wait(batch)

    def shutdown(self):
        """rospy's shutdown hook. It may run inside the loop (a signal handler in the main
        thread), so it only asks the loop to stop; close() runs when the loop has left."""
        self.closed = True

    def close(self):
        control_bank.wait_compiled(10.0)   # no interpreter shutdown in the middle of an import
        if self.web is not None:
            self.web.close()
        with self.lock:
            self.closed = True
            self.api.shutdown()
            for name in list(self.world.models):
                self._remove(name)
            self.world.close()


_BASE_NICE = os.nice(0)


def set_priority(extra):
    """The stepping loop's (main thread's) niceness = the one the process started with + extra
    (Linux: per thread; the threads serving ROS keep theirs. Lowering it again may need
    privileges: then it stays)."""
    try:
        os.setpriority(os.PRIO_PROCESS, threading.main_thread().native_id, _BASE_NICE + extra)
    except OSError:
        pass


def set_own_time(stamp):
    """This node's rospy time (log stamps) = the sim time it just published on /clock."""
    if rospy.rostime.is_wallclock():
        return
    rospy.rostime._set_rostime(stamp)


class RosLogHandler(logging.Handler):
    """The library's `logging` records (warnings about unsupported tags, ...) as rosout."""
    LEVELS = ((logging.ERROR, rospy.logerr), (logging.WARNING, rospy.logwarn),
              (logging.INFO, rospy.loginfo))

    def emit(self, record):
        for level, log in self.LEVELS:
            if record.levelno >= level:
                log('%s', self.format(record))
                return
        rospy.logdebug('%s', self.format(record))


def main():
    init_node('gazebo')
    return serve()


def serve():
    """The server in this (initialised) node until shutdown; exit code."""
    package_log = logging.getLogger('my_gurdy_description')
    package_log.addHandler(RosLogHandler())
    package_log.setLevel(logging.INFO)
    package_log.propagate = False
    try:
        server = GazeboServer()
    except GurdyError as e:
        rospy.logfatal('gazebo: %s', e)
        return 1
    rospy.on_shutdown(server.shutdown)
    rospy.loginfo('simulation ready: step %.4f s, real time factor %s%s', server.time_step,
                  server.real_time_factor or 'max', ', paused' if server.paused else '')
    try:
        server.spin()
    except rospy.ROSInterruptException:
        pass
    finally:
        server.close()
    return 0
