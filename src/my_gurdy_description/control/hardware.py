"""The hardware interface between the simulator and the controllers (ROS-free).

A robot's joints are `JointData` records with plain attributes (fast to read and write from a
1 kHz Python loop). The simulator fills position/velocity/effort in `RobotHW.read()` and applies
`command` in `RobotHW.write()`; controllers read the state and set `command`.

Sensor handles (read-only; after read() their first access reads the simulator):
  ImuSensorData    hardware_interface::ImuSensorHandle: orientation (world, x y z w), angular
                   velocity and linear acceleration (body frame, gravity included: REP 145)
  BaseStateData    the base link's ground-truth pose and twist in the world (what the p3d
                   plugin publishes as odom), for controllers that close loops on the body

Interfaces (as ros_control's hardware_interface names them):
  'effort'   -> command is a joint effort (N m or N), saturated and gated by the simulator
  'position' -> command is a joint position target
  'velocity' -> command is a joint velocity target
"""
from dataclasses import dataclass
from typing import Dict, Optional, Tuple

Vec3 = Tuple[float, float, float]

INTERFACES = {
    'hardware_interface/EffortJointInterface': 'effort',
    'EffortJointInterface': 'effort',  # deprecated bare name, accepted with a warning upstream
    'hardware_interface/PositionJointInterface': 'position',
    'PositionJointInterface': 'position',
    'hardware_interface/VelocityJointInterface': 'velocity',
    'VelocityJointInterface': 'velocity',
}
INTERFACE_NAMES = {
    'effort': 'hardware_interface::EffortJointInterface',
    'position': 'hardware_interface::PositionJointInterface',
    'velocity': 'hardware_interface::VelocityJointInterface',
}


@dataclass(eq=False)
class JointData:
    """One actuated joint: URDF limits, the measured state and the controller's command."""
    name: str
    type: str                      # 'revolute' | 'continuous' | 'prismatic'
    lower: float = float('-inf')
    upper: float = float('inf')
    effort_limit: float = float('inf')
    velocity_limit: float = float('inf')
    interface: Optional[str] = None  # 'effort' | 'position' | 'velocity' (from the transmission)
    position: float = 0.0
    velocity: float = 0.0
    effort: float = 0.0            # the applied (saturated/gated) command, as gazebo_ros_control reports
    command: float = 0.0
    hold_position: Optional[float] = None  # set_model_configuration's value, until a start

    def take_hold_position(self):
        """Where a position controller starting now holds the joint: the value the joint was
        last set to by set_model_configuration (spawn_model -J), once, else its position. This
        is the fix of gazebo_ros_pkgs #93 (-J positions undone when the controllers start)."""
        held, self.hold_position = self.hold_position, None
        return self.position if held is None else held

    @property
    def has_position_limits(self):
        return self.type != 'continuous' and self.lower < self.upper


class _SensorHandle:
    """A read-only handle whose values the hardware fills on demand: read() only marks them
    stale, the first access after it reads them (the simulator's cost stays with the
    controllers that look, at the rate they look)."""
    FIELDS = ()

    def __init__(self, name, values):
        self.name = name
        self._values = values
        self._stale = False
        self.active = False
        self.source = None           # fn(handle) -> values, set by the hardware

    def _get(self, index):
        if self._stale:
            self._stale = False
            self._values = self.source(self)
        return self._values[index]


class ImuSensorData(_SensorHandle):
    """hardware_interface::ImuSensorHandle's data (see the module docstring)."""

    def __init__(self, name, frame_id, body=''):
        super().__init__(name, ((0.0, 0.0, 0.0, 1.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)))
        self.frame_id, self.body = frame_id, body      # body: the link the IMU is fixed to

    orientation = property(lambda self: self._get(0))            # x, y, z, w (world)
    angular_velocity = property(lambda self: self._get(1))       # rad/s, body frame
    linear_acceleration = property(lambda self: self._get(2))    # m/s^2, body frame, + gravity


class BaseStateData(_SensorHandle):
    """The base link's ground truth in the world frame (see the module docstring)."""

    def __init__(self, name):
        super().__init__(name, ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0), (0.0, 0.0, 0.0),
                                (0.0, 0.0, 0.0)))

    position = property(lambda self: self._get(0))
    orientation = property(lambda self: self._get(1))
    linear_velocity = property(lambda self: self._get(2))
    angular_velocity = property(lambda self: self._get(3))


class RobotHW:
    """The joints of one robot, in URDF order. Subclasses implement read() and write().

    `model` is the robot's description (description.urdf_model.Model, parsed from `urdf_xml`
    on first use; GurdyError when there is none); `imu_sensors` and `base_states` are the
    sensor handles by name."""

    def __init__(self, joints, model=None, urdf_xml=None):
        self.joints: Dict[str, JointData] = {j.name: j for j in joints}
        self._model = model
        self.urdf_xml = urdf_xml
        self.imu_sensors: Dict[str, ImuSensorData] = {}
        self.base_states: Dict[str, BaseStateData] = {}

    @property
    def model(self):
        if self._model is None:
            from ..description.urdf_model import parse_urdf
            from ..errors import GurdyError
            if not self.urdf_xml:
                raise GurdyError('the hardware has no robot description')
            self._model = parse_urdf(self.urdf_xml, 'the robot description')
        return self._model

    def imu_sensor(self, name=None) -> ImuSensorData:
        """ImuSensorInterface::getHandle (name None: the robot's only IMU); activates it."""
        return _handle(self.imu_sensors, name, 'hardware_interface::ImuSensorInterface')

    def base_state(self, name=None) -> BaseStateData:
        """The base state handle (name None: the only one); activates it."""
        return _handle(self.base_states, name, 'base state')

    def joint(self, name) -> JointData:
        from ..errors import GurdyError
        try:
            return self.joints[name]
        except KeyError:
            raise GurdyError("joint '%s' not found in the robot (has: %s)"
                             % (name, ', '.join(self.joints) or 'none')) from None

    def read(self):
        """Copy the simulator's joint state into position/velocity/effort (and the active
        sensor handles)."""

    def write(self):
        """Apply every joint's command to the simulator."""


def _handle(handles, name, interface):
    from ..errors import GurdyError
    if name is None and len(handles) == 1:
        name = next(iter(handles))
    handle = handles.get(name)
    if handle is None:
        if name is None:
            raise GurdyError("No resource in '%s': the robot has %s" % (
                interface, 'none' if not handles else 'several (%s): name one' % ', '.join(handles)))
        raise GurdyError("Could not find resource '%s' in '%s'." % (name, interface))
    handle.active = True
    return handle
