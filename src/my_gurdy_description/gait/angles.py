"""Angle maths for arrival checks: readings and targets compared modulo 2 pi.

`math.remainder` gives the signed difference in [-pi, pi] without the acos/int tricks of the course's
script, so it is exact near +-pi, across the 2 pi wrap, for 0.0 and -0.0 readings.
"""
import math

TWO_PI = 2.0 * math.pi


def angle_error(reading, target):
    """Unsigned distance in [0, pi] between two angles (rad), modulo 2 pi; inf if either is not finite."""
    if reading is None or not (math.isfinite(reading) and math.isfinite(target)):
        return math.inf
    return abs(math.remainder(reading - target, TWO_PI))


def within_tolerance(reading, target, tolerance):
    """True when `reading` is within `tolerance` rad of `target` modulo 2 pi (a missing reading is not)."""
    return angle_error(reading, target) <= tolerance
