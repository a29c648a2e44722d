"""The ROS side of one robot's controller manager (what gazebo_ros_control's ControllerManager
offers), over the ROS-free `ControllerManager`.

The simulator loop calls, every control period: hw.read(); ros_cm.update(time, period); hw.write()
(sim time and period in seconds). Nothing here builds a message unless one is due and someone
subscribes, so update() stays cheap at tens of thousands of calls per second.
"""
import threading
import time as _time

import rospy
from control_msgs.msg import JointControllerState
from control_toolbox.cfg import ParametersConfig
from controller_manager_msgs.msg import ControllerState, HardwareInterfaceResources
from controller_manager_msgs.srv import (
    ListControllers, ListControllersResponse, ListControllerTypes, ListControllerTypesResponse,
    LoadController, LoadControllerResponse, ReloadControllerLibraries,
    ReloadControllerLibrariesResponse, SwitchController, SwitchControllerResponse,
    UnloadController, UnloadControllerResponse)
from dynamic_reconfigure.encoding import encode_config, extract_params
from dynamic_reconfigure.server import Server
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64, Float64MultiArray

from ..errors import GurdyError
from ..ros_util import check_ros_name, sim_publisher, sim_service
from .controllers import (EffortJointGroupPositionController, EffortJointPositionController,
                          ForwardCommandController,
                          JointStateController, to_nsec)
from .manager import ControllerManager
from .pid import gain_refusal

WARN_PERIOD = 5.0        # s (wall) between two warnings about ignored NaN/inf commands


class RospyLog:
    """The manager's log as rosout."""
    error = staticmethod(rospy.logerr)
    warn = staticmethod(rospy.logwarn)
    info = staticmethod(rospy.loginfo)
    debug = staticmethod(rospy.logdebug)


def sim_stamp(time):
    """Sim time in s -> rospy.Time, rounded to the ns (from_sec truncates: 0.021 -> ...999)."""
    ns = to_nsec(time)
    return rospy.Time(ns // 1000000000, ns % 1000000000)


class _Io:
    """The ROS endpoints of one controller; close() removes them all."""

    def __init__(self):
        self.subscribers, self.publishers, self.servers = [], [], []

    def close(self):
        for s in self.subscribers:
            s.unregister()
        for p in self.publishers:
            p.unregister()
        for server in self.servers:
            server.set_service.shutdown('controller unloaded')
            server.descr_topic.unregister()
            server.update_topic.unregister()


class _ReconfigureServer(Server):
    """dynamic_reconfigure's Server, starting from `initial` values over what the parameter
    server holds, with one parameter-server call per copy instead of one per parameter: loading
    a position controller made 25 calls to the master, 18 of them here, each a round trip to a
    (Python) master process that every node of the launch is calling at the same time."""

    def __init__(self, config_type, callback, namespace, initial):
        self._initial = initial
        super().__init__(config_type, callback, namespace)

    def _names(self):
        return [param['name'] for param in extract_params(self.type.config_description)]

    def _stored(self):
        stored = rospy.get_param(self.ns.rstrip('/'), {})
        return stored if isinstance(stored, dict) else {}

    def _copy_from_parameter_server(self):
        stored = self._stored()
        for name in self._names():
            if name in self._initial:
                self.config[name] = self._initial[name]
            elif name in stored:
                self.config[name] = stored[name]

    def _copy_to_parameter_server(self):
        stored = self._stored()      # the namespace is written whole: keep what else it holds
        stored.update((name, self.config[name]) for name in self._names())
        rospy.set_param(self.ns.rstrip('/'), stored)

    def _set_callback(self, req):
        """A request with a NaN, infinite or out-of-range gain is refused (the answer is the
        configuration as it stays): the range clamp would turn inf or 1e300 into the range's end
        (p 100000) and let NaN through, silently."""
        bad = [gain_refusal(d.name, d.value) for d in req.config.doubles]
        bad = [why for why in bad if why]
        if bad:
            rospy.logwarn('%s: reconfigure rejected: %s; the configuration stays as it was'
                          % (self.ns.rstrip('/'), '; '.join(bad)))
            return encode_config(self.config)
        return super()._set_callback(req)


class PidReconfigure:
    """dynamic_reconfigure server `<ctrl>/pid` (control_toolbox/Parameters) over a Pid: starts
    showing the loaded gains; a set_parameters call swaps the Pid's gains live (non-finite
    values refused, see _ReconfigureServer._set_callback)."""

    def __init__(self, pid, namespace):
        self._pid = pid
        self.server = _ReconfigureServer(ParametersConfig, self._callback, namespace,
                                         self._current())
        self._live = True

    _live = False

    def _current(self):
        g = self._pid.gains
        return {'p': g.p, 'i': g.i, 'd': g.d, 'i_clamp_min': g.i_min, 'i_clamp_max': g.i_max,
                'antiwindup': g.antiwindup}

    def _callback(self, config, _level):
        if not self._live:
            return config
        self._pid.set_gains(config['p'], config['i'], config['d'], config['i_clamp_max'],
                            config['i_clamp_min'], config['antiwindup'])
        return config


def _command_subscriber(controller, set_command):
    """`<ctrl>/command` (std_msgs/Float64, queue 1); NaN/inf ignored with a throttled warning."""
    topic = controller.namespace + '/command'
    last_warn = [-WARN_PERIOD]

    def callback(msg):
        if not set_command(msg.data):
            now = _time.monotonic()
            if now - last_warn[0] >= WARN_PERIOD:
                last_warn[0] = now
                rospy.logwarn('%s: ignoring non-finite command %r (%d ignored so far)'
                              % (topic, msg.data, controller.rejected_commands))
    return rospy.Subscriber(topic, Float64, callback, queue_size=1)


def _attach_group_position(controller, io, _root):
    topic = controller.namespace + '/command'
    last_warn = [-WARN_PERIOD]

    def callback(msg):
        if not controller.set_command(list(msg.data)):
            now = _time.monotonic()
            if now - last_warn[0] >= WARN_PERIOD:
                last_warn[0] = now
                rospy.logerr('%s: %s' % (topic, controller.WRONG_SIZE
                                         if len(msg.data) != len(controller.members)
                                         else 'ignoring a command with a non-finite value'))
    io.subscribers.append(rospy.Subscriber(topic, Float64MultiArray, callback, queue_size=1))


def _attach_effort_position(controller, io, _root):
    io.subscribers.append(_command_subscriber(controller, controller.set_command))
    pub = sim_publisher(controller.namespace + '/state', JointControllerState)
    io.publishers.append(pub)
    io.servers.append(PidReconfigure(controller.pid, controller.namespace + '/pid').server)
    impl, msg = pub.impl, JointControllerState()

    def on_state(s):
        if impl.connections:
            msg.header.stamp = sim_stamp(s.time)
            (msg.set_point, msg.process_value, msg.process_value_dot, msg.error, msg.time_step,
             msg.command, msg.p, msg.i, msg.d, msg.i_clamp, msg.antiwindup) = s[1:]
            pub.publish(msg)
    controller.on_state = on_state
    controller.state_wanted = lambda: bool(impl.connections)   # no snapshot built for nobody


def _attach_forward(controller, io, _root):
    io.subscribers.append(_command_subscriber(controller, controller.set_command))


def _attach_joint_state(controller, io, root):
    pub = sim_publisher(root + '/joint_states', JointState)
    io.publishers.append(pub)
    impl, msg = pub.impl, JointState()
    msg.name = list(controller.names)

    def on_publish(time, _names, positions, velocities, efforts):
        if impl.connections:
            msg.header.stamp = sim_stamp(time)
            msg.position, msg.velocity, msg.effort = positions, velocities, efforts
            pub.publish(msg)
    controller.on_publish = on_publish


JOINT_ATTACH = ((EffortJointPositionController, _attach_effort_position),
                (EffortJointGroupPositionController, _attach_group_position),
                (ForwardCommandController, _attach_forward),
                (JointStateController, _attach_joint_state))
JOINT_CLASSES = tuple(cls for cls, _attach in JOINT_ATTACH)


def attach_table(controller):
    """The (class, attach) pairs to look `controller` up in: the joint controllers', and the
    behaviour controllers' (control/ros_behaviours.py, imported with them on first use) for the
    others."""
    if isinstance(controller, JOINT_CLASSES):
        return JOINT_ATTACH
    from .ros_behaviours import ATTACH
    return ATTACH + JOINT_ATTACH


class RosControllerManager:
    """controller_manager for one robot namespace `<ns>`.

    Services (controller_manager_msgs): <ns>/controller_manager/{list_controllers,
      list_controller_types, load_controller, unload_controller, switch_controller,
      reload_controller_libraries}.
    Params: <ns>/<ctrl>/type and the controller's own (joint, pid/..., publish_rate).
    Per loaded controller:
      effort_controllers/JointPositionController: sub <ns>/<ctrl>/command (std_msgs/Float64),
        pub <ns>/<ctrl>/state (control_msgs/JointControllerState, every 10th update),
        dynamic_reconfigure <ns>/<ctrl>/pid (p, i, d, i_clamp_min, i_clamp_max, antiwindup).
      effort_controllers/JointEffortController, position_controllers/JointPositionController:
        sub <ns>/<ctrl>/command (std_msgs/Float64).
      joint_state_controller/JointStateController: pub <ns>/joint_states (sensor_msgs/JointState).
      the behaviour controllers: see control/ros_behaviours.py.
    Stamps are sim time (the `time` given to update())."""

    def __init__(self, namespace, hw, manager=None):
        self.manager = manager or ControllerManager(
            hw, namespace, lambda ns: rospy.get_param(ns, None), RospyLog())
        self.root = '/' + self.manager.namespace if self.manager.namespace else ''
        self.manager.on_load = self._attach
        self.manager.on_unload = self._detach
        self.update = self.manager.update     # the simulator's per-period call
        self._io = {}
        self._services_lock = threading.Lock()
        prefix = self.root + '/controller_manager/'
        check_ros_name(prefix + 'list_controllers', 'controller manager service')
        self._services = [sim_service(prefix + name, srv, self._serialised(handler))
                          for name, srv, handler in (
                              ('list_controllers', ListControllers, self._list),
                              ('list_controller_types', ListControllerTypes, self._types),
                              ('load_controller', LoadController, self._load),
                              ('unload_controller', UnloadController, self._unload),
                              ('switch_controller', SwitchController, self._switch),
                              ('reload_controller_libraries', ReloadControllerLibraries,
                               self._reload))]

    def shutdown(self):
        """Remove every ROS endpoint (services, controllers' topics); waiting switches fail."""
        self.manager.close()
        for s in self._services:
            s.shutdown('controller manager shut down')
        for name in list(self._io):
            self._io.pop(name).close()

    # -- controller I/O ----------------------------------------------------------------------
    def _attach(self, controller):
        io = _Io()
        try:
            for cls, attach in attach_table(controller):
                if isinstance(controller, cls):
                    attach(controller, io, self.root)
                    break
        except (rospy.ROSException, ValueError, TypeError) as exc:
            io.close()
            raise GurdyError('cannot set up the ROS interface of %s: %s'
                             % (controller.name, exc)) from None
        self._io[controller.name] = io

    def _detach(self, controller):
        io = self._io.pop(controller.name, None)
        if io is not None:
            io.close()

    # -- services ----------------------------------------------------------------------------
    def _serialised(self, handler):
        def serve(req):
            with self._services_lock:
                return handler(req)
        return serve

    def _list(self, _req):
        return ListControllersResponse([
            ControllerState(c.name, c.state, c.type,
                            [HardwareInterfaceResources(iface, res)
                             for iface, res in c.claimed_resources])
            for c in self.manager.list()])

    def _types(self, _req):
        pairs = self.manager.list_types()
        return ListControllerTypesResponse([t for t, _ in pairs], [b for _, b in pairs])

    def _load(self, req):
        return LoadControllerResponse(self.manager.load(req.name))

    def _unload(self, req):
        return UnloadControllerResponse(self.manager.unload(req.name))

    def _switch(self, req):
        return SwitchControllerResponse(self.manager.switch(
            req.start_controllers, req.stop_controllers, req.strictness, req.start_asap,
            req.timeout))

    def _reload(self, req):
        return ReloadControllerLibrariesResponse(self.manager.reload_libraries(req.force_kill))
