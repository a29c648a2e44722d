"""geometry_msgs <-> plain tuples (the simulator core speaks tuples)."""
import math

from geometry_msgs.msg import Pose, Twist


def pose_to_msg(position, orientation, msg=None):
    msg = msg or Pose()
    msg.position.x, msg.position.y, msg.position.z = position
    msg.orientation.x, msg.orientation.y, msg.orientation.z, msg.orientation.w = orientation
    return msg


def twist_to_msg(linear, angular, msg=None):
    msg = msg or Twist()
    msg.linear.x, msg.linear.y, msg.linear.z = linear
    msg.angular.x, msg.angular.y, msg.angular.z = angular
    return msg


def pose_from_msg(msg):
    """(position, orientation) tuples; a zero quaternion (an unset Pose) becomes identity. The
    length is hypot's, which does not overflow: (1e200, 1e200, 1e200, 1e200) is (0.5, ...)."""
    p, o = msg.position, msg.orientation
    q = (o.x, o.y, o.z, o.w)
    norm = math.hypot(*q)
    q = (0.0, 0.0, 0.0, 1.0) if norm < 1e-9 else tuple(c / norm for c in q)
    return (p.x, p.y, p.z), q


def twist_from_msg(msg):
    return (msg.linear.x, msg.linear.y, msg.linear.z), (msg.angular.x, msg.angular.y, msg.angular.z)


def is_finite(*values):
    return all(v == v and abs(v) != float('inf') for v in values)
