"""Joint controllers of ros_controllers (noetic-devel), ROS-free.

Each controller reads and writes `JointData` records of a `RobotHW`; the ROS side (topics,
dynamic_reconfigure) is attached by `ros_manager` through the `on_state` / `on_publish` hooks and
the command setters. Setters only store one float or tuple (an atomic swap), so rospy callback
threads may call them while the control loop runs.

Types (upstream names):
  effort_controllers/JointPositionController   PID on position error -> joint effort
  effort_controllers/JointGroupPositionController  the same for a group of joints, one command
                                               (all targets change in the same control update)
  effort_controllers/JointEffortController      forwards the command as effort
  position_controllers/JointPositionController  forwards the command as a position target
  joint_state_controller/JointStateController   samples every joint at publish_rate (sim time)
"""
import math

from ..errors import GurdyError
from .hardware import INTERFACE_NAMES
from .backends import group_backend, position_backend
from .pid import pid_from_params
from .position_law import joint_kind

BASE_CLASS = 'controller_interface::ControllerBase'
JOINT_STATE_INTERFACE = 'hardware_interface::JointStateInterface'

# ControllerState.state strings of controller_manager (noetic)
INITIALIZED, RUNNING, STOPPED = 'initialized', 'running', 'stopped'


def is_finite(value):
    return isinstance(value, (int, float)) and -math.inf < value < math.inf


def to_nsec(t):
    """ros::Time(double) in integer nanoseconds (so rate decisions match roscpp's)."""
    sec = math.floor(t)
    return int(sec) * 1000000000 + int(math.floor((t - sec) * 1e9 + 0.5))


class Controller:
    """Base: lifecycle (init -> starting / update / stopping) and the claimed resources.

    Subclasses set TYPE and INTERFACE (a hardware_interface C++ type name) and implement
    _init(params, namespace, hw); state is one of 'initialized', 'running', 'stopped'."""
    TYPE = None
    INTERFACE = None

    def __init__(self):
        self.name = None
        self.namespace = None
        self.state = None
        self.resources = []
        self.rejected_commands = 0   # NaN/inf commands ignored (the ROS side warns, throttled)

    def init(self, name, params, hw, namespace=None):
        """Read params (the controller's parameter dict) and bind joints; GurdyError on failure."""
        self.name = name
        self.namespace = namespace or '/' + name
        if not isinstance(params, dict):
            params = {}
        self._init(params, self.namespace, hw)
        self.state = INITIALIZED

    def _init(self, params, namespace, hw):
        raise NotImplementedError

    @property
    def claimed_resources(self):
        """[(hardware_interface, [resources])], as controller_manager lists them."""
        return [(self.INTERFACE, list(self.resources))]

    def starting(self, time):
        pass

    def update(self, time, period):
        raise NotImplementedError

    def stopping(self, time):
        pass

    def release(self):
        """The controller is unloaded: give back what it holds (see EffortJointPositionController)."""

    # True when the hardware's ControlBank updates this controller (the manager then leaves its
    # update() out of the per-controller calls)
    vectorised = False

    def _reject(self, value):
        if is_finite(value):
            return False
        self.rejected_commands += 1
        return True


def _joint_param(params, namespace):
    joint = params.get('joint')
    if not isinstance(joint, str) or not joint:
        raise GurdyError('No joint given (namespace: %s)' % namespace)
    return joint


def _command_joint(hw, name, interface):
    """hardware_interface getHandle(): the joint must exist and offer this command interface."""
    joint = hw.joints.get(name)
    if joint is None or INTERFACE_NAMES.get(joint.interface) != interface:
        raise GurdyError("Could not find resource '%s' in '%s'." % (name, interface))
    return joint


class EffortJointPositionController(Controller):
    """effort_controllers/JointPositionController.

    Params: joint, pid/{p, i, d, i_clamp, i_clamp_min, i_clamp_max, antiwindup}.
    The position command is clamped to the URDF limits (revolute, prismatic) when it is set
    (the same as upstream's clamping in every update, the limits being fixed); the error is
    shortest_angular_distance_with_large_limits (revolute), shortest_angular_distance
    (continuous) or linear (prismatic). starting() holds the current (clamped) position and
    resets the PID. Every 10th update a JointStateSnapshot goes to `on_state` (when
    `state_wanted` is None or returns true).

    The target, the gains and the PID state live in a backend chosen at init
    (control/backends.py): on a simulated robot (a hardware whose `bank` is a
    control.bank.ControlBank) a slot of the bank, which updates every such controller of every
    robot in one call per step (`vectorised`; `pid` is a bank.BankPid); on any other RobotHW
    pid.Pid, computed in update(): the same operations, bit for bit."""
    TYPE = 'effort_controllers/JointPositionController'
    INTERFACE = INTERFACE_NAMES['effort']

    def _init(self, params, namespace, hw):
        joint_name = _joint_param(params, namespace)
        pid = pid_from_params(params.get('pid'), namespace + '/pid')
        self.joint = _command_joint(hw, joint_name, self.INTERFACE)
        self.resources = [joint_name]
        self._limited = self.joint.type in ('revolute', 'prismatic')
        self.on_state = None
        self.state_wanted = None
        hold = (self.enforce_joint_limits(self.joint.position), 0.0, False)
        self.backend = position_backend(self, hw, joint_kind(self.joint.type), pid, hold)
        self.pid = self.backend.pid
        self.vectorised = self.backend.vectorised

    def enforce_joint_limits(self, command):
        j = self.joint
        if self._limited:
            if command > j.upper:
                return j.upper
            if command < j.lower:
                return j.lower
        return command

    def set_command(self, position, velocity=None):
        """Position target (and optional velocity target); NaN/inf ignored -> False."""
        command = self.make_command(position, velocity)
        if command is None:
            return False
        self.backend.set_target(command)     # one swap: position and velocity target together
        return True

    def make_command(self, position, velocity=None):
        """The command tuple set_command would store, or None for a NaN/inf value."""
        if self._reject(position) or (velocity is not None and self._reject(velocity)):
            return None
        position = self.enforce_joint_limits(float(position))
        if velocity is None:
            return (position, 0.0, False)
        return (position, float(velocity), True)

    @property
    def command(self):
        return self.backend.target()

    def starting(self, time):
        self.backend.start(self.enforce_joint_limits(self.joint.take_hold_position()))

    def stopping(self, time):
        self.backend.stop()

    def release(self):
        self.backend.release()

    def update(self, time, period):
        """One update now (on a bank, the stepping loop uses bank.compute() instead)."""
        if self.backend.update(time, period) is not None:
            self._publish()

    def update_with(self, command, time, period):
        """update() with `command` (a make_command tuple), which becomes this controller's
        command: a group controller hands each member its share of one group command this way."""
        self.backend.set_target(command)
        self.update(time, period)

    @property
    def snapshot(self):
        """The JointStateSnapshot of the last 10th update (None before the first update)."""
        return self.backend.snapshot

    def state_updated(self):
        """The bank made a snapshot update: the state callback, if wanted."""
        self.backend.snapped()
        self._publish()

    def _publish(self):
        if self.on_state is not None and (self.state_wanted is None or self.state_wanted()):
            self.on_state(self.snapshot)


class ForwardCommandController(Controller):
    """forward_command_controller: update() writes the last command to the joint."""

    def _init(self, params, namespace, hw):
        joint_name = _joint_param(params, namespace)
        self.joint = _command_joint(hw, joint_name, self.INTERFACE)
        self.resources = [joint_name]
        self.command = 0.0

    def set_command(self, value):
        if self._reject(value):
            return False
        self.command = float(value)
        return True

    def starting(self, time):
        self.command = 0.0

    def update(self, time, period):
        self.joint.command = self.command


class EffortJointEffortController(ForwardCommandController):
    """effort_controllers/JointEffortController (param: joint); starts with effort 0."""
    TYPE = 'effort_controllers/JointEffortController'
    INTERFACE = INTERFACE_NAMES['effort']


class PositionJointPositionController(ForwardCommandController):
    """position_controllers/JointPositionController (param: joint); starts holding the current
    position."""
    TYPE = 'position_controllers/JointPositionController'
    INTERFACE = INTERFACE_NAMES['position']

    def starting(self, time):
        self.command = self.joint.take_hold_position()


class JointStateController(Controller):
    """joint_state_controller/JointStateController (param: publish_rate, required).

    Joints in alphabetical order (hardware_interface's ResourceManager is a std::map). A sample
    is due when publish_rate > 0 and last + 1/publish_rate < time (sim time, in ns as roscpp);
    then last += 1/publish_rate and `on_publish(time, names, positions, velocities, efforts)`."""
    TYPE = 'joint_state_controller/JointStateController'
    INTERFACE = JOINT_STATE_INTERFACE

    def _init(self, params, namespace, hw):
        rate = params.get('publish_rate')
        if isinstance(rate, bool) or not isinstance(rate, (int, float)):
            raise GurdyError("Parameter 'publish_rate' not set")
        self.publish_rate = float(rate)
        self.names = sorted(hw.joints)
        self.joints = [hw.joints[n] for n in self.names]
        self._period_ns = to_nsec(1.0 / self.publish_rate) if self.publish_rate > 0.0 else 0
        self._last_ns = 0
        self._due = math.inf      # a float just below the next due time: the cheap first test
        self.on_publish = None
        self.published = 0

    def starting(self, time):
        self._last_ns = to_nsec(time)
        self._set_due()

    def _set_due(self):
        due = (self._last_ns + self._period_ns) * 1e-9
        self._due = due - 1e-6 if self.publish_rate > 0.0 else math.inf

    def update(self, time, period):
        if time > self._due and self._last_ns + self._period_ns < to_nsec(time):
            self._last_ns += self._period_ns
            self._set_due()
            self.published += 1
            if self.on_publish is not None:
                joints = self.joints
                self.on_publish(time, self.names, [j.position for j in joints],
                                [j.velocity for j in joints], [j.effort for j in joints])


class EffortJointGroupPositionController(Controller):
    """effort_controllers/JointGroupPositionController (ros_controllers noetic).

    Params: joints (list), <joint>/pid/{p, i, d, i_clamp...} per joint. One command (a list with
    a position per joint, in `joints` order) sets every target at once; a command of the wrong
    length is refused ("Dimension of command does not match number of joints! Not
    executing!"). Targets are clamped to the URDF limits; the error and PID are those of
    effort_controllers/JointPositionController (one member per joint, with its backend);
    starting() holds the current positions."""
    TYPE = 'effort_controllers/JointGroupPositionController'
    INTERFACE = INTERFACE_NAMES['effort']
    WRONG_SIZE = 'Dimension of command does not match number of joints! Not executing!'

    def _init(self, params, namespace, hw):
        names = params.get('joints')
        if not isinstance(names, list) or not names or not all(isinstance(n, str) for n in names):
            raise GurdyError('List of joint names is empty. (namespace: %s)' % namespace)
        self.members = []
        for name in names:
            member = EffortJointPositionController()
            member.init(name, {'joint': name, 'pid': (params.get(name) or {}).get('pid')}, hw,
                        '%s/%s' % (namespace, name))
            self.members.append(member)
        self.resources = list(names)
        self.wrong_size = 0
        self.backend = group_backend(self.members)
        self.vectorised = self.backend.vectorised

    def set_command(self, positions):
        """All targets at once; False (nothing changed) for a wrong length or a non-finite value.
        The whole command is swapped in at once (upstream's realtime buffer): an update running
        meanwhile sees either the previous command or this one."""
        if len(positions) != len(self.members):
            self.wrong_size += 1
            return False
        if any(self._reject(v) for v in positions):
            return False
        self.backend.set_targets([m.make_command(v) for m, v in zip(self.members, positions)])
        return True

    @property
    def commands(self):
        """The current targets, in `joints` order."""
        return self.backend.targets()

    def starting(self, time):
        for member in self.members:
            member.starting(time)
        self.backend.start()

    def stopping(self, time):
        for member in self.members:
            member.stopping(time)

    def release(self):
        for member in self.members:
            member.release()

    def update(self, time, period):
        self.backend.update(time, period)


CONTROLLER_TYPES = {c.TYPE: c for c in (
    EffortJointPositionController, EffortJointGroupPositionController,
    EffortJointEffortController, PositionJointPositionController, JointStateController)}
