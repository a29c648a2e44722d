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


def quaternion_multiply(a, b):
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
            aw * bw - ax * bx - ay * by - az * bz)


def quaternion_conjugate(q):
    return (-q[0], -q[1], -q[2], q[3])


def rotate(q, v):
    """The vector v rotated by the unit quaternion q."""
    x, y, z, _ = quaternion_multiply(quaternion_multiply(q, (v[0], v[1], v[2], 0.0)),
                                     quaternion_conjugate(q))
    return (x, y, z)


def relative_pose(frame_pos, frame_q, pos, q):
    """Pose (pos, q) given in the world, expressed in the frame (frame_pos, frame_q)."""
    inv = quaternion_conjugate(frame_q)
    d = (pos[0] - frame_pos[0], pos[1] - frame_pos[1], pos[2] - frame_pos[2])
    return rotate(inv, d), quaternion_multiply(inv, q)


def compose_pose(frame_pos, frame_q, pos, q):
    """Pose (pos, q) given in the frame, expressed in the world."""
    r = rotate(frame_q, pos)
    return ((frame_pos[0] + r[0], frame_pos[1] + r[1], frame_pos[2] + r[2]),
            quaternion_multiply(frame_q, q))
