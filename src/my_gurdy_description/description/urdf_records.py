"""The records of a parsed URDF (frozen dataclasses): Model, its links, joints, limits,
inertials, transmissions and `<gazebo>` elements, and the queries on them.

`description.urdf_model.parse_urdf` / `load_urdf` build them; nothing here reads XML.
"""
from dataclasses import dataclass, field
from typing import Dict, Optional, Tuple

JOINT_TYPES = ('revolute', 'continuous', 'prismatic', 'fixed', 'floating', 'planar')
MOVING_JOINT_TYPES = ('revolute', 'continuous', 'prismatic')
SHAPES = ('box', 'cylinder', 'sphere', 'mesh')
Vec3 = Tuple[float, float, float]


@dataclass(frozen=True)
class Pose:
    """An <origin>: translation (m) and roll-pitch-yaw (rad)."""
    xyz: Vec3 = (0.0, 0.0, 0.0)
    rpy: Vec3 = (0.0, 0.0, 0.0)


@dataclass(frozen=True)
class Geometry:
    """A <geometry>: kind is box (size), cylinder (radius, length), sphere (radius) or mesh
    (filename, scale)."""
    kind: str
    size: Optional[Vec3] = None
    radius: Optional[float] = None
    length: Optional[float] = None
    filename: Optional[str] = None
    scale: Optional[Vec3] = None


@dataclass(frozen=True)
class Visual:
    origin: Pose
    geometry: Geometry
    material: Optional[str] = None


@dataclass(frozen=True)
class Collision:
    origin: Pose
    geometry: Geometry
    name: Optional[str] = None      # the <collision name>, if given


@dataclass(frozen=True)
class Inertial:
    """Mass (kg) at `origin`, inertia (kg m^2) ixx, ixy, ixz, iyy, iyz, izz about it."""
    origin: Pose
    mass: float
    inertia: Tuple[float, float, float, float, float, float]

    def matrix(self):
        """The 3x3 inertia tensor as nested lists."""
        ixx, ixy, ixz, iyy, iyz, izz = self.inertia
        return [[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]]


@dataclass(frozen=True)
class Link:
    name: str
    visuals: Tuple[Visual, ...] = ()
    collisions: Tuple[Collision, ...] = ()
    inertial: Optional[Inertial] = None


@dataclass(frozen=True)
class Limit:
    lower: float
    upper: float
    effort: float
    velocity: float


@dataclass(frozen=True)
class Dynamics:
    """A joint's <dynamics>: viscous damping and Coulomb friction (missing attributes: 0)."""
    damping: float = 0.0
    friction: float = 0.0


@dataclass(frozen=True)
class Joint:
    name: str
    type: str
    parent: str
    child: str
    origin: Pose = Pose()
    axis: Vec3 = (1.0, 0.0, 0.0)
    limit: Optional[Limit] = None
    dynamics: Optional[Dynamics] = None     # None: the joint has no <dynamics>

    @property
    def movable(self):
        return self.type != 'fixed'

    @property
    def damping(self):
        return 0.0 if self.dynamics is None else self.dynamics.damping

    @property
    def friction(self):
        return 0.0 if self.dynamics is None else self.dynamics.friction


@dataclass(frozen=True)
class TransmissionJoint:
    name: str
    hardware_interfaces: Tuple[str, ...]


@dataclass(frozen=True)
class Actuator:
    name: str
    mechanical_reduction: Optional[float] = None
    hardware_interfaces: Tuple[str, ...] = ()


@dataclass(frozen=True)
class Transmission:
    name: str
    type: str
    joints: Tuple[TransmissionJoint, ...]
    actuators: Tuple[Actuator, ...]


def _first(params, tag, default=None):
    for key, value in params:
        if key == tag:
            return value
    return default


@dataclass(frozen=True)
class Plugin:
    """A <plugin>; `params` are its leaf elements as (path, text) in file order (duplicates kept,
    nested tags as 'a/b')."""
    name: str
    filename: str
    params: Tuple[Tuple[str, str], ...] = ()

    def get(self, tag, default=None):
        """Text of the first `tag` (a path like 'a/b' for nested tags)."""
        return _first(self.params, tag, default)

    def get_all(self, tag):
        return [value for key, value in self.params if key == tag]


@dataclass(frozen=True)
class Sensor:
    """A <sensor> inside <gazebo reference>; `values` as in Plugin.params (without its plugins)."""
    name: str
    type: str
    values: Tuple[Tuple[str, str], ...] = ()
    plugins: Tuple[Plugin, ...] = ()

    def get(self, tag, default=None):
        return _first(self.values, tag, default)


@dataclass(frozen=True)
class GazeboElement:
    """One <gazebo> (reference None = model level): its simple properties (kp, mu1, material, ...)
    as (path, text), its plugins and sensors."""
    reference: Optional[str]
    properties: Tuple[Tuple[str, str], ...] = ()
    plugins: Tuple[Plugin, ...] = ()
    sensors: Tuple[Sensor, ...] = ()

    def get(self, tag, default=None):
        return _first(self.properties, tag, default)


@dataclass(frozen=True)
class Model:
    """A parsed robot: links and joints keyed by name, in file order."""
    name: str
    links: Dict[str, Link]
    joints: Dict[str, Joint]
    materials: Dict[str, Optional[Tuple[float, float, float, float]]] = field(default_factory=dict)
    transmissions: Tuple[Transmission, ...] = ()
    gazebo: Tuple[GazeboElement, ...] = ()

    @property
    def root_link(self):
        children = {j.child for j in self.joints.values()}
        roots = [name for name in self.links if name not in children]
        return roots[0]

    def parent_joint(self, link):
        """The joint whose child is `link`, or None for the root."""
        for joint in self.joints.values():
            if joint.child == link:
                return joint
        return None

    def child_joints(self, link):
        return [j for j in self.joints.values() if j.parent == link]

    def movable_joints(self):
        """Names of the non-fixed joints, in file order."""
        return [j.name for j in self.joints.values() if j.movable]

    def actuated_joints(self):
        """Names of the joints that a transmission drives, in transmission order."""
        return [tj.name for t in self.transmissions for tj in t.joints]

    def transmission_for(self, joint):
        for t in self.transmissions:
            if any(tj.name == joint for tj in t.joints):
                return t
        return None

    def gazebo_properties(self, reference):
        """Merged simple properties of all <gazebo reference=...> for one link or joint: within
        one element the first of a repeated tag counts (as sdformat reads it), a later element
        overrides an earlier one (the rule the simulator applies, sim/gazebo_tags.py)."""
        merged = {}
        for g in self.gazebo:
            if g.reference == reference:
                first = {}
                for key, value in g.properties:
                    first.setdefault(key, value)
                merged.update(first)
        return merged

    def plugins(self, filename=None):
        """Every <plugin> of every <gazebo> (model-level and in sensors), optionally by filename."""
        found = []
        for g in self.gazebo:
            found.extend(g.plugins)
            for s in g.sensors:
                found.extend(s.plugins)
        return [p for p in found if filename is None or p.filename == filename]

    def sensors(self, type=None):
        """(reference link, Sensor) pairs, optionally of one sensor type."""
        return [(g.reference, s) for g in self.gazebo for s in g.sensors
                if type is None or s.type == type]

    @property
    def total_mass(self):
        return sum(l.inertial.mass for l in self.links.values() if l.inertial is not None)


