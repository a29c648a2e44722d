"""Contact sensors as Gazebo classic reports them (ROS-free, pybullet-free): the collision names
a URDF's links get in Gazebo, and gazebo_msgs/ContactsState contents from contact points.

Collision names (sdformat parser_urdf.cc, URDF -> SDF): a link joined to its parent by a fixed
joint is lumped into that parent (recursively, unless the joint's <gazebo reference> sets
<disableFixedJointLumping> or <preserveFixedJoint> true); each SDF link lists its own URDF
collisions, then those of the links lumped into it (URDF order); the n-th of them is named
`<name>_collision` plus `_<n>` for n > 0, where <name> is the link's own name, or
`<parent>_fixed_joint_lump__<child>` for a lumped child's. So Gurdy's foot, fixed to its lower
leg, is `lowerlegM1_link_fixed_joint_lump__footM1_link_collision_1` of link `lowerlegM1_link`.
A contact sensor's `<contact><collision>footM1_link_collision</collision>` (the name the foot
would have unlumped) is renamed so too (parser_urdf.cc ReduceSDFExtensionContactSensorFrame-
Replace); the message names are scoped `model::link::collision`.

Contact values (gazebo/sensors/ContactSensor.cc, gazebo/physics/ode/ODEPhysics.cc,
gazebo_plugins/src/gazebo_ros_bumper.cpp), per pair (sensor collision, other collision):
  collision1_name  the sensor's collision, collision2_name the other (both scoped)
  contact_positions, contact_normals (normal from the other body towards the sensor's, so a
                   foot on the ground has +z), depths (penetration >= 0), all in the world frame
  wrenches         force and torque on the sensor's link from each point, in that link's frame
                   (ODEPhysics: "set force torque in link frame"), torque about the link's
                   centre of mass
  total_wrench     the sum of the wrenches; `info` names the pair.
A point is (position, normal, depth, force): force the world-frame force on the sensor's body.
The sensor reports the contacts of the physics step it updates at (Gazebo also queues the
earlier steps' contacts since its last update: the same pairs, repeated).
"""
from typing import Dict, List, NamedTuple, Sequence, Tuple

from .. import sim_math

Vec3 = Tuple[float, float, float]
LUMP = '_fixed_joint_lump__'
COLLISION = '_collision'
NO_LUMP_TAGS = ('disableFixedJointLumping', 'preserveFixedJoint')


class CollisionName(NamedTuple):
    """Where a URDF link's collisions live in Gazebo: the SDF link and the collisions' names."""
    link: str
    names: Tuple[str, ...]


def _lumped(joint, joint_tags):
    if joint is None or joint.type != 'fixed':
        return False
    tags = joint_tags.get(joint.name, {})
    return not any(str(tags.get(t, '')).strip().lower() in ('true', '1') for t in NO_LUMP_TAGS)


def sdf_collisions(model, joint_tags=None) -> Dict[str, CollisionName]:
    """URDF link name -> CollisionName (see the module docstring), for every link."""
    joint_tags = joint_tags or {}
    into = {}           # URDF link -> the SDF link it is (lumped into)
    for name in model.links:                      # parents come before children in a walk
        link, joint = name, model.parent_joint(name)
        while _lumped(joint, joint_tags):
            link = joint.parent
            joint = model.parent_joint(link)
        into[name] = link
    order = {}
    _walk(model, model.root_link, order)
    counts, out = {}, {}
    for name in order:                            # depth-first: own collisions, then lumped
        sdf_link = into[name]
        prefix = name if sdf_link == name else sdf_link + LUMP + name
        names = []
        for _ in model.links[name].collisions:
            n = counts.get(sdf_link, 0)
            names.append(prefix + COLLISION + ('_%d' % n if n else ''))
            counts[sdf_link] = n + 1
        out[name] = CollisionName(sdf_link, tuple(names))
    return out


def _walk(model, link, order):
    order[link] = None
    for joint in model.child_joints(link):
        _walk(model, joint.child, order)


def sensor_collision(name, link, collisions):
    """The SDF collision name a contact sensor's `<collision>` NAME means, for a sensor in
    `<gazebo reference="link">` (the unlumped name `<link>_collision[_n]` is renamed as the
    link's collisions are); None when the link has no such collision."""
    record = collisions.get(link)
    if record is None:
        return None
    if name in record.names:
        return name
    own = [link + COLLISION + ('_%d' % i if i else '') for i in range(len(record.names))]
    return record.names[own.index(name)] if name in own else None


class ContactPoint(NamedTuple):
    position: Vec3
    normal: Vec3          # from the other body towards the sensor's
    depth: float
    force: Vec3           # on the sensor's body, world frame


class ContactState(NamedTuple):
    """gazebo_msgs/ContactState contents."""
    info: str
    collision1_name: str
    collision2_name: str
    wrenches: Tuple[Tuple[Vec3, Vec3], ...]      # (force, torque) per point, link frame
    total_wrench: Tuple[Vec3, Vec3]
    contact_positions: Tuple[Vec3, ...]
    contact_normals: Tuple[Vec3, ...]
    depths: Tuple[float, ...]


def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _add(a, b):
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


def contact_state(own, other, points: Sequence[ContactPoint], link_q, com) -> ContactState:
    """One ContactState for the points between collision `own` (the sensor's, scoped) and
    `other`: link_q the sensor link's world orientation (x y z w), com its centre of mass."""
    inv = sim_math.quaternion_conjugate(link_q)
    wrenches = []
    total_f = total_t = (0.0, 0.0, 0.0)
    for pt in points:
        r = tuple(p - c for p, c in zip(pt.position, com))
        torque = _cross(r, pt.force)
        f_link = sim_math.rotate(inv, pt.force)
        t_link = sim_math.rotate(inv, torque)
        wrenches.append((f_link, t_link))
        total_f, total_t = _add(total_f, f_link), _add(total_t, t_link)
    return ContactState('my geom:%s   other geom:%s' % (own, other), own, other, tuple(wrenches),
                        (total_f, total_t), tuple(p.position for p in points),
                        tuple(p.normal for p in points), tuple(p.depth for p in points))


def point_from_pybullet(c) -> ContactPoint:
    """A pybullet getContactPoints(bodyA=sensor's body, linkIndexA=its link) entry: positionOnA
    c[5], positionOnB c[6], contactNormalOnB c[7] (from B towards A), contactDistance c[8]
    (negative = penetration), normalForce c[9], lateral friction c[10] along c[11] and c[12]
    along c[13]. The point is the middle of the two surface points; the force on A is the
    normal force along the normal plus the two friction forces."""
    pos = tuple(0.5 * (a + b) for a, b in zip(c[5], c[6]))
    n, fn, f1, d1, f2, d2 = c[7], c[9], c[10], c[11], c[12], c[13]
    force = tuple(fn * n[i] + f1 * d1[i] + f2 * d2[i] for i in range(3))
    return ContactPoint(pos, tuple(n), max(0.0, -c[8]), force)


def group(pairs) -> List[Tuple[str, List[ContactPoint]]]:
    """(other collision name, point) pairs -> [(name, points)] in first-seen order."""
    out = {}
    for name, point in pairs:
        out.setdefault(name, []).append(point)
    return list(out.items())
