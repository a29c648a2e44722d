"""Every angle wrap of the package: ROS's `angles` package semantics (angles/angles.h, noetic)
and the arrival check's unsigned error.

The controllers use the `angles` functions exactly as ros_controllers does, so errors across
+-pi and limits behave the same as under Gazebo; gaits, mover and benchmarks wrap headings and
compare joint readings with the same functions.
"""
import math

TWO_PI = 2.0 * math.pi


def normalize_angle_positive(angle):
    """The angle in [0, 2 pi)."""
    result = math.fmod(angle, TWO_PI)
    if result < 0:
        return result + TWO_PI
    return result


def normalize_angle(angle):
    """The angle in (-pi, pi]."""
    result = math.fmod(angle + math.pi, TWO_PI)
    if result <= 0.0:
        return result + math.pi
    return result - math.pi


def shortest_angular_distance(from_angle, to_angle):
    """The signed shortest turn from `from_angle` to `to_angle`, in (-pi, pi]."""
    return normalize_angle(to_angle - from_angle)


def two_pi_complement(angle):
    """The same turn the other way round the circle (in [-2 pi, 2 pi])."""
    if angle > TWO_PI or angle < -TWO_PI:
        angle = math.fmod(angle, TWO_PI)
    if angle < 0:
        return TWO_PI + angle
    if angle > 0:
        return -TWO_PI + angle
    return TWO_PI


def shortest_angular_distance_with_large_limits(from_angle, to_angle, left_limit, right_limit):
    """(ok, delta): the shortest turn from `from_angle` towards `to_angle` (mod 2 pi) that stays
    within [left_limit, right_limit]; limits may exceed +-pi. `ok` is False when `from_angle`
    lies outside the limits, no turn stays within them, or left_limit > right_limit; `delta` is
    then still upstream's "coherent" fallback (the shorter turn), which the controllers use."""
    delta = math.fmod(to_angle - from_angle + math.pi, TWO_PI)   # normalize_angle, inlined
    delta = delta + math.pi if delta <= 0.0 else delta - math.pi  # (a 1 kHz x 6 hot path)
    delta_2pi = two_pi_complement(delta)
    if abs(delta) > abs(delta_2pi):
        delta, delta_2pi = delta_2pi, delta
    if left_limit > right_limit:
        return False, delta
    inside = left_limit <= from_angle <= right_limit
    if left_limit <= from_angle + delta <= right_limit:
        return inside, delta
    if left_limit <= from_angle + delta_2pi <= right_limit:
        return inside, delta_2pi
    return False, delta


def angle_error(reading, target):
    """Unsigned distance in [0, pi] between two angles (rad), modulo 2 pi; inf if either is
    missing or not finite. (`math.remainder` is exact near +-pi, across the 2 pi wrap, for 0.0
    and -0.0 readings, unlike the acos tricks of the course's script.)"""
    if reading is None or not (math.isfinite(reading) and math.isfinite(target)):
        return math.inf
    return abs(math.remainder(reading - target, TWO_PI))


def within_tolerance(reading, target, tolerance):
    """True when `reading` is within `tolerance` rad of `target` modulo 2 pi (a missing reading
    is not)."""
    return angle_error(reading, target) <= tolerance
