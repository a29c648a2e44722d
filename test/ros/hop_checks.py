"""Checks on recorded joint_states for the hop rostests: were these poses reached, in this order?"""
from my_gurdy_description.angles import angle_error

UPPER = ['head_upperlegM%d_joint' % n for n in (1, 2, 3)]
LOWER = ['upperlegM%d_lowerlegM%d_joint' % (n, n) for n in (1, 2, 3)]
BASIC = -1.55


def pose(upper, lower):
    """{joint: rad}: every upper leg at `upper`, every lower leg at `lower`."""
    return dict({j: upper for j in UPPER}, **{j: lower for j in LOWER})


def course_poses(c, hops):
    """The course's init sequence then `hops` hop moves with angle change c (upper_delta +1, -1, ...)."""
    poses = [pose(BASIC, 0.0), pose(BASIC, BASIC)]
    for i in range(hops):
        poses.append(pose(BASIC, BASIC - 2 * c) if i % 2 == 0 else pose(BASIC + c, BASIC + 2 * c))
    return poses


def reached_in_order(msgs, poses, tolerance=0.1):
    """Sim stamps at which the joint_states `msgs` first had every joint of poses[0] within
    tolerance, then (later) poses[1], ...; stops at the first pose never reached."""
    stamps, k = [], 0
    for msg in msgs:
        if k == len(poses):
            break
        positions = dict(zip(msg.name, msg.position))
        if all(j in positions and angle_error(positions[j], v) <= tolerance for j, v in poses[k].items()):
            stamps.append(msg.header.stamp.to_sec())
            k += 1
    return stamps


def describe(poses, stamps):
    lines = []
    for i, p in enumerate(poses):
        at = 'reached at %.3f s sim' % stamps[i] if i < len(stamps) else 'NOT reached'
        lines.append('pose %d (upper %.3f, lower %.3f): %s' % (i, p[UPPER[0]], p[LOWER[0]], at))
    return '\n'.join(lines)
