"""The leg map: Gurdy's legs read from its URDF (description/urdf_model.py), for every gait.

A leg is a chain from the root link to a leaf link with exactly two revolute joints whose axes
are horizontal with every joint at 0: the first is the hip (role `upper`: it swings the upper
leg), the second the knee (role `lower`); a revolute joint about the vertical before the hip is
the leg's `yaw` joint, a prismatic joint after the knee its `foot` joint. Derived, with every
joint at 0 (the legs hanging straight down, which the gaits assume and which is checked):
  direction    the outward horizontal direction of the leg's plane (base_link frame, rad)
  hip_radius   the hip's distance from the body's vertical axis along that direction, hip_z its
               height in base_link
  upper, lower the in-plane lengths hip axis -> knee axis -> foot centre; foot_radius the foot
               sphere's radius (0 without one)
  signs        per joint, the joint angle that swings the foot outward (hip, knee) or turns the
               leg counter-clockwise seen from above (yaw) is `sign` times the gait's angle.
Legs are named by what tells their hip joints apart (head_upperlegM1_joint ... -> M1, M2, M3).
"""
import math
import os
from dataclasses import dataclass
from typing import Dict, Optional, Tuple

from .. import sim_math
from ..description.urdf_model import parse_urdf
from ..errors import GurdyError

ROLES = ('yaw', 'upper', 'lower', 'foot')
EPS = 1e-6


@dataclass(frozen=True)
class LegJoint:
    name: str
    lower: float
    upper: float
    sign: float            # +1 / -1, see the module docstring

    def clamp(self, value):
        return min(max(value, self.lower), self.upper)


@dataclass(frozen=True)
class Leg:
    name: str
    direction: float
    hip_radius: float
    hip_z: float
    upper: float
    lower: float
    foot_radius: float
    foot_link: str
    hip: LegJoint
    knee: LegJoint
    yaw: Optional[LegJoint] = None
    foot: Optional[LegJoint] = None

    def joint(self, role) -> Optional[LegJoint]:
        return {'yaw': self.yaw, 'upper': self.hip, 'lower': self.knee, 'foot': self.foot}[role]


class LegMap:
    """The legs of a robot by name (sorted), with joint lookup by role."""

    def __init__(self, legs):
        self.legs: Dict[str, Leg] = {leg.name: leg for leg in sorted(legs, key=lambda l: l.name)}

    @classmethod
    def from_model(cls, model):
        legs = _find_legs(model)
        if not legs:
            raise GurdyError('robot %s has no legs (chains from %s to a foot with a hip and a '
                             'knee joint about horizontal axes)' % (model.name, model.root_link))
        return cls(legs)

    @classmethod
    def from_urdf(cls, xml, source='robot_description'):
        return cls.from_model(parse_urdf(xml, source))

    @property
    def names(self) -> Tuple[str, ...]:
        return tuple(self.legs)

    @property
    def has_yaw(self):
        return all(leg.yaw is not None for leg in self.legs.values())

    def __getitem__(self, name) -> Leg:
        try:
            return self.legs[name]
        except KeyError:
            raise GurdyError('no leg %s (the robot has %s)' % (name, ', '.join(self.legs))) from None

    def __iter__(self):
        return iter(self.legs.values())

    def __len__(self):
        return len(self.legs)

    def joints(self, *roles):
        """Joint names of the given roles (default upper and lower), leg by leg."""
        roles = roles or ('upper', 'lower')
        return [j.name for leg in self for role in roles for j in [leg.joint(role)] if j]

    def roles(self):
        """{joint name: role} of every leg joint."""
        return {j.name: role for leg in self for role in ROLES for j in [leg.joint(role)] if j}

    def standing_height(self):
        """base_link's height above flat ground with every joint at 0: the legs hanging straight
        down, the lowest foot touching."""
        return max(leg.upper + leg.lower + leg.foot_radius - leg.hip_z for leg in self)

    def check_order(self, order, where):
        """`order` (leg names) as a tuple; GurdyError unless it names every leg once."""
        order = tuple(str(v) for v in order)
        if sorted(order) != sorted(self.legs):
            raise GurdyError('%s: must name every leg of the robot (%s) once, got %r'
                             % (where, ', '.join(self.legs), list(order)))
        return order


# ------------------------------------------------------------------------------ derivation
def _forward(model):
    """{link: (position, quaternion)} in the root link's frame, every joint at 0."""
    poses = {model.root_link: ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0))}
    todo = [model.root_link]
    while todo:
        link = todo.pop()
        pos, q = poses[link]
        for joint in model.child_joints(link):
            local = sim_math.quaternion_from_rpy(*joint.origin.rpy)
            poses[joint.child] = sim_math.compose_pose(pos, q, joint.origin.xyz, local)
            todo.append(joint.child)
    return poses


def _chain(model, link):
    joints = []
    while True:
        joint = model.parent_joint(link)
        if joint is None:
            return joints[::-1]
        joints.append(joint)
        link = joint.parent


def _label(names):
    """What tells names apart: the common prefix and suffix stripped, extended left over
    capital letters (head_upperlegM1_joint, ...M2... -> M1, M2)."""
    if len(names) < 2:
        return list(names)
    prefix = os.path.commonprefix(names)
    suffix = os.path.commonprefix([n[::-1] for n in names])[::-1]
    while prefix and prefix[-1].isupper():
        prefix = prefix[:-1]
    labels = [n[len(prefix):len(n) - len(suffix)] or n for n in names]
    return labels if len(set(labels)) == len(labels) else list(names)


def _sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def _dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _limits(joint):
    if joint.type == 'continuous' or joint.limit is None:
        return -math.inf, math.inf
    return joint.limit.lower, joint.limit.upper


def _find_legs(model):
    poses = _forward(model)
    leaves = [name for name in model.links if not model.child_joints(name)]
    found = []
    for leaf in leaves:
        chain = [j for j in _chain(model, leaf) if j.movable]
        axes = {j.name: sim_math.rotate(poses[j.child][1], j.axis) for j in chain}
        pitch = [j for j in chain if j.type == 'revolute' and abs(axes[j.name][2]) < EPS]
        if len(pitch) != 2:
            continue
        found.append(_leg(model, poses, leaf, chain, axes, pitch[0], pitch[1]))
    labels = _label([hip.name for hip, _ in found])
    return [leg_fn(label) for label, (_, leg_fn) in zip(labels, found)]


def _leg(model, poses, leaf, chain, axes, hip, knee):
    where = 'leg of %s' % hip.name
    h, k = poses[hip.child][0], poses[knee.child][0]
    foot_pos, foot_radius = poses[leaf][0], 0.0
    for c in model.links[leaf].collisions:
        if c.geometry.kind == 'sphere':
            q = poses[leaf][1]
            foot_pos = tuple(a + b for a, b in zip(foot_pos, sim_math.rotate(q, c.origin.xyz)))
            foot_radius = c.geometry.radius
            break
    a = axes[hip.name]
    u = _cross(a, (0.0, 0.0, 1.0))
    n = math.hypot(u[0], u[1])
    u = (u[0] / n, u[1] / n, 0.0)
    if _dot(u, (h[0], h[1], 0.0)) < 0:
        u = (-u[0], -u[1], 0.0)
    plane = lambda p: (_dot(_sub(p, h), u), h[2] - p[2])          # noqa: E731 (out, down)
    ko, kd = plane(k)
    fo, fd = plane(foot_pos)
    if abs(ko) > EPS or abs(fo) > EPS or kd <= 0 or fd <= kd:
        raise GurdyError('%s: with its joints at 0 the leg must hang straight down (knee %.4f m '
                         'out, foot %.4f m out)' % (where, ko, fo))
    down = (0.0, 0.0, -1.0)

    def joint(j, sign):
        lo, hi = _limits(j)
        return LegJoint(j.name, lo, hi, 1.0 if sign > 0 else -1.0)
    yaw = [j for j in chain[:chain.index(hip)] if j.type in ('revolute', 'continuous')
           and abs(abs(axes[j.name][2]) - 1.0) < EPS]
    foot = [j for j in chain[chain.index(knee) + 1:] if j.type == 'prismatic']
    hip_joint = joint(hip, _dot(_cross(a, down), u))
    knee_joint = joint(knee, _dot(_cross(axes[knee.name], down), u))
    yaw_joint = joint(yaw[-1], axes[yaw[-1].name][2]) if yaw else None
    foot_joint = joint(foot[0], 1.0) if foot else None
    hip_radius = _dot((h[0], h[1], 0.0), u)

    def make(label):
        return Leg(label, math.atan2(u[1], u[0]), hip_radius, h[2], kd, fd - kd, foot_radius,
                   leaf, hip_joint, knee_joint, yaw_joint, foot_joint)
    return hip, make


def model_legs(**xacro_args):
    """The leg map of this package's model (urdf/gurdy.urdf.xacro with these xacro args, e.g.
    yaw_joints='true')."""
    from ..description.generate import run_xacro
    from ..resources import resource
    return LegMap.from_urdf(run_xacro(resource('urdf', 'gurdy.urdf.xacro'),
                                      {k: str(v).lower() for k, v in xacro_args.items()}),
                            'urdf/gurdy.urdf.xacro')
