"""The hardware interface between the simulator and the controllers (ROS-free).

A robot's joints are `JointData` records with plain attributes (fast to read and write from a
1 kHz Python loop). The simulator fills position/velocity/effort in `RobotHW.read()` and applies
`command` in `RobotHW.write()`; controllers read the state and set `command`.

Interfaces (as ros_control's hardware_interface names them):
  'effort'   -> command is a joint effort (N m or N), saturated and gated by the simulator
  'position' -> command is a joint position target
  'velocity' -> command is a joint velocity target
"""
from dataclasses import dataclass, field
from typing import Dict, Optional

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


class RobotHW:
    """The joints of one robot, in URDF order. Subclasses implement read() and write()."""

    def __init__(self, joints):
        self.joints: Dict[str, JointData] = {j.name: j for j in joints}

    def joint(self, name) -> JointData:
        from ..errors import GurdyError
        try:
            return self.joints[name]
        except KeyError:
            raise GurdyError("joint '%s' not found in the robot (has: %s)"
                             % (name, ', '.join(self.joints) or 'none')) from None

    def read(self):
        """Copy the simulator's joint state into position/velocity/effort."""

    def write(self):
        """Apply every joint's command to the simulator."""
