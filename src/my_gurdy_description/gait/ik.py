"""Leg inverse kinematics on the leg map (gait/legs.py): foot positions -> joint angles.

In a leg's plane a foot is at `radius` from the body's vertical axis (along the leg's direction)
and `depth` below base_link; the two-link solution keeps the knee bent outward and up (the
course's stand pose branch). With a yaw joint the plane first turns about the hip onto the foot.
Angles come out as joint positions (the leg map's signs applied).
"""
import math

from my_gurdy_description.angles import normalize_angle
from my_gurdy_description.errors import GurdyError

REACH_SHARE = 0.98           # yaw gait: feet no further from the hip than this share of the leg


def leg_ik(leg, radius, depth):
    """(hip, knee) joint positions putting `leg`'s foot at `radius`, `depth`; GurdyError if out
    of reach."""
    x, z = radius - leg.hip_radius, depth + leg.hip_z        # from the hip: out, down
    d2 = x * x + z * z
    c = (d2 - leg.upper ** 2 - leg.lower ** 2) / (2 * leg.upper * leg.lower)
    if not -1.0 <= c <= 1.0:
        raise GurdyError('leg %s: foot at radius %.3f m, depth %.3f m is out of reach'
                         % (leg.name, radius, depth))
    bend = math.acos(c)                                      # knee bend (>= 0)
    phi = math.atan2(x, z)                                   # foot from the hip: down -> out
    alpha = math.atan2(leg.lower * math.sin(bend), leg.upper + leg.lower * math.cos(bend))
    return leg.hip.sign * (phi + alpha), leg.knee.sign * -bend


def leg_angles(leg, x, y, depth):
    """(yaw, hip, knee) joint positions putting `leg`'s foot at (x, y, depth) in base_link: the
    yaw stops at its URDF limit (as the controller would) and a foot beyond reach goes as far out
    as the leg goes."""
    d = leg.direction
    hx, hy = x - leg.hip_radius * math.cos(d), y - leg.hip_radius * math.sin(d)
    yaw = leg.yaw.clamp(leg.yaw.sign * normalize_angle(math.atan2(hy, hx) - d))
    z = depth + leg.hip_z
    reach = math.sqrt(max(0.0, (REACH_SHARE * (leg.upper + leg.lower)) ** 2 - z * z))
    hip, knee = leg_ik(leg, leg.hip_radius + min(reach, math.hypot(hx, hy)), depth)
    return yaw, hip, knee


def foot_position(leg, hip, knee, yaw=0.0):
    """(x, y, depth) in base_link of `leg`'s foot at these joint positions (forward
    kinematics, the inverse of leg_angles within reach)."""
    t1 = hip * leg.hip.sign
    t2 = t1 + knee * leg.knee.sign
    radius = leg.upper * math.sin(t1) + leg.lower * math.sin(t2)
    depth = -leg.hip_z + leg.upper * math.cos(t1) + leg.lower * math.cos(t2)
    d = leg.direction
    a = d + (yaw * leg.yaw.sign if leg.yaw is not None else 0.0)
    return (leg.hip_radius * math.cos(d) + radius * math.cos(a),
            leg.hip_radius * math.sin(d) + radius * math.sin(a), depth)
