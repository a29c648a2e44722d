"""What effort_controllers/JointPositionController computes, shared by its two backends
(control/backends.py: the scalar reference, with pid.Pid, and a slot of control/bank.py's
vectorised kernel).

The error on a joint of each kind (ros_controllers noetic, joint_position_controller.cpp):
  REVOLUTE    angles::shortest_angular_distance_with_large_limits(current, target, lower, upper)
  CONTINUOUS  angles::shortest_angular_distance(current, target)
  LINEAR      target - current (prismatic and any other type)
then control_toolbox::Pid (control/pid.py). A state snapshot (control_msgs/JointControllerState)
is made every STATE_EVERY-th update (upstream publishes on every 10th loop count).
"""
from typing import NamedTuple

from ..angles import shortest_angular_distance, shortest_angular_distance_with_large_limits

REVOLUTE, CONTINUOUS, LINEAR = 0, 1, 2
KINDS = {'revolute': REVOLUTE, 'continuous': CONTINUOUS}     # anything else: LINEAR
STATE_EVERY = 10


def joint_kind(joint_type):
    """The error kind of a URDF joint type."""
    return KINDS.get(joint_type, LINEAR)


def position_error(kind, current, target, lower, upper):
    """The controller's error for a joint of `kind` at `current` commanded to `target`."""
    if kind == REVOLUTE:
        return shortest_angular_distance_with_large_limits(current, target, lower, upper)[1]
    if kind == CONTINUOUS:
        return shortest_angular_distance(current, target)
    return target - current


class JointStateSnapshot(NamedTuple):
    """control_msgs/JointControllerState contents (without the header)."""
    time: float
    set_point: float
    process_value: float
    process_value_dot: float
    error: float
    time_step: float
    command: float
    p: float
    i: float
    d: float
    i_clamp: float
    antiwindup: bool
