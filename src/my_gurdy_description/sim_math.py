"""Small rotation helpers shared by the simulator and its ROS adapters (pure Python, no ROS)."""
import math


def quaternion_from_rpy(roll, pitch, yaw):
    """(x, y, z, w) of the fixed-axis roll-pitch-yaw rotation (URDF / Gazebo convention)."""
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    return (sr * cp * cy - cr * sp * sy,
            cr * sp * cy + sr * cp * sy,
            cr * cp * sy - sr * sp * cy,
            cr * cp * cy + sr * sp * sy)


def rpy_from_quaternion(q):
    """Roll, pitch, yaw of an (x, y, z, w) quaternion."""
    x, y, z, w = q
    roll = math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    pitch = math.asin(max(-1.0, min(1.0, 2 * (w * y - z * x))))
    yaw = math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    return roll, pitch, yaw


def tilt_from_quaternion(q):
    """Angle (rad) between the body's Z axis and the world's Z axis."""
    x, y, _, _ = q
    cos_tilt = 1 - 2 * (x * x + y * y)
    return math.acos(max(-1.0, min(1.0, cos_tilt)))
