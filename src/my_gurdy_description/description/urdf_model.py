"""A small ROS-free URDF reader: links, joints, limits, inertials, transmissions and <gazebo> tags.

`load_urdf(path)` / `parse_urdf(text)` return a frozen `Model`; any malformed input raises
`GurdyError` with a one-line message. Used by the tests, the simulator's loader and the joint mover.
Only what URDF (and Gazebo's extensions) say is read; nothing is defaulted that the file does not
give, except URDF's own defaults (origin 0, axis 1 0 0).
"""
import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from typing import Dict, Optional, Tuple

from my_gurdy_description.errors import GurdyError

JOINT_TYPES = ('revolute', 'continuous', 'prismatic', 'fixed', 'floating', 'planar')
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
class Joint:
    name: str
    type: str
    parent: str
    child: str
    origin: Pose = Pose()
    axis: Vec3 = (1.0, 0.0, 0.0)
    limit: Optional[Limit] = None
    damping: float = 0.0
    friction: float = 0.0

    @property
    def movable(self):
        return self.type != 'fixed'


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
        """Merged simple properties of all <gazebo reference=...> for one link (later ones win)."""
        merged = {}
        for g in self.gazebo:
            if g.reference == reference:
                merged.update(dict(g.properties))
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


# --- parsing -------------------------------------------------------------------------------------

def _attr(elem, name, where):
    value = elem.get(name)
    if value is None:
        raise GurdyError('%s: <%s> has no %s attribute' % (where, elem.tag, name))
    return value


def _floats(text, count, where):
    parts = (text or '').split()
    try:
        values = tuple(float(p) for p in parts)
    except ValueError:
        raise GurdyError('%s: not numbers: %r' % (where, text)) from None
    if len(values) != count or not all(math.isfinite(v) for v in values):
        raise GurdyError('%s: expected %d finite numbers, got %r' % (where, count, text))
    return values


def _float(text, where):
    return _floats(text, 1, where)[0]


def _pose(elem, where):
    origin = elem.find('origin')
    if origin is None:
        return Pose()
    return Pose(_floats(origin.get('xyz', '0 0 0'), 3, where + ' origin xyz'),
                _floats(origin.get('rpy', '0 0 0'), 3, where + ' origin rpy'))


def _geometry(elem, where):
    geometry = elem.find('geometry')
    shapes = [] if geometry is None else [c for c in geometry if c.tag in SHAPES]
    if len(shapes) != 1:
        raise GurdyError('%s: <geometry> needs exactly one of %s' % (where, ', '.join(SHAPES)))
    shape = shapes[0]
    if shape.tag == 'box':
        return Geometry('box', size=_floats(_attr(shape, 'size', where), 3, where + ' box size'))
    if shape.tag == 'cylinder':
        return Geometry('cylinder', radius=_float(_attr(shape, 'radius', where), where + ' radius'),
                        length=_float(_attr(shape, 'length', where), where + ' length'))
    if shape.tag == 'sphere':
        return Geometry('sphere', radius=_float(_attr(shape, 'radius', where), where + ' radius'))
    scale = shape.get('scale')
    return Geometry('mesh', filename=_attr(shape, 'filename', where),
                    scale=_floats(scale, 3, where + ' mesh scale') if scale else None)


def _inertial(elem, where):
    inertial = elem.find('inertial')
    if inertial is None:
        return None
    mass = inertial.find('mass')
    tensor = inertial.find('inertia')
    if mass is None or tensor is None:
        raise GurdyError('%s: <inertial> needs <mass> and <inertia>' % where)
    values = tuple(_float(_attr(tensor, k, where), '%s inertia %s' % (where, k))
                   for k in ('ixx', 'ixy', 'ixz', 'iyy', 'iyz', 'izz'))
    return Inertial(_pose(inertial, where + ' inertial'),
                    _float(_attr(mass, 'value', where), where + ' mass'), values)


def _link(elem):
    name = _attr(elem, 'name', 'link')
    where = 'link %s' % name
    visuals = []
    for v in elem.findall('visual'):
        material = v.find('material')
        visuals.append(Visual(_pose(v, where + ' visual'), _geometry(v, where + ' visual'),
                              None if material is None else material.get('name')))
    collisions = tuple(Collision(_pose(c, where + ' collision'), _geometry(c, where + ' collision'))
                       for c in elem.findall('collision'))
    return Link(name, tuple(visuals), collisions, _inertial(elem, where))


def _joint(elem):
    name = _attr(elem, 'name', 'joint')
    where = 'joint %s' % name
    jtype = _attr(elem, 'type', where)
    if jtype not in JOINT_TYPES:
        raise GurdyError('%s: unknown type %r' % (where, jtype))
    parent, child = elem.find('parent'), elem.find('child')
    if parent is None or child is None:
        raise GurdyError('%s: needs <parent> and <child>' % where)
    axis = elem.find('axis')
    limit = elem.find('limit')
    if limit is None and jtype in ('revolute', 'prismatic'):
        raise GurdyError('%s: a %s joint needs <limit>' % (where, jtype))
    lim = None
    if limit is not None:
        get = lambda k, d: _float(limit.get(k, d), '%s limit %s' % (where, k))  # noqa: E731
        lim = Limit(get('lower', '0'), get('upper', '0'), get('effort', None),
                    get('velocity', None))
    dynamics = elem.find('dynamics')
    dyn = (lambda k: 0.0) if dynamics is None else (
        lambda k: _float(dynamics.get(k, '0'), '%s dynamics %s' % (where, k)))
    return Joint(name, jtype, _attr(parent, 'link', where), _attr(child, 'link', where),
                 _pose(elem, where),
                 _floats(axis.get('xyz'), 3, where + ' axis') if axis is not None else (1.0, 0.0, 0.0),
                 lim, dyn('damping'), dyn('friction'))


def _transmission(elem):
    name = _attr(elem, 'name', 'transmission')
    where = 'transmission %s' % name
    ttype = elem.findtext('type', '').strip()

    def interfaces(e):
        return tuple(h.text.strip() for h in e.findall('hardwareInterface') if h.text)

    joints = tuple(TransmissionJoint(_attr(j, 'name', where), interfaces(j))
                   for j in elem.findall('joint'))
    actuators = []
    for a in elem.findall('actuator'):
        reduction = a.findtext('mechanicalReduction')
        actuators.append(Actuator(_attr(a, 'name', where),
                                  None if reduction is None else _float(reduction, where + ' reduction'),
                                  interfaces(a)))
    if not joints:
        raise GurdyError('%s: names no joint' % where)
    return Transmission(name, ttype, joints, tuple(actuators))


def _leaves(elem, skip=(), prefix=''):
    """(path, text) of the leaf elements under elem, in order, skipping subtrees tagged in skip."""
    out = []
    for child in elem:
        if child.tag in skip or not isinstance(child.tag, str):
            continue
        path = prefix + child.tag
        if len(child):
            out.extend(_leaves(child, skip, path + '/'))
        else:
            out.append((path, (child.text or '').strip()))
    return tuple(out)


def _plugin(elem, where):
    return Plugin(_attr(elem, 'name', where), _attr(elem, 'filename', where), _leaves(elem))


def _gazebo(elem):
    reference = elem.get('reference')
    where = 'gazebo' + ('' if reference is None else ' reference=%s' % reference)
    sensors = []
    for s in elem.findall('sensor'):
        sensors.append(Sensor(_attr(s, 'name', where), _attr(s, 'type', where),
                              _leaves(s, skip=('plugin',)),
                              tuple(_plugin(p, where) for p in s.findall('plugin'))))
    return GazeboElement(reference, _leaves(elem, skip=('plugin', 'sensor')),
                         tuple(_plugin(p, where) for p in elem.findall('plugin')), tuple(sensors))


def _material(elem):
    color = elem.find('color')
    if color is None:
        return None
    return _floats(color.get('rgba'), 4, 'material %s color' % elem.get('name'))


def _unique(items, kind):
    out = {}
    for item in items:
        if item.name in out:
            raise GurdyError('two %ss named %s' % (kind, item.name))
        out[item.name] = item
    return out


def _check_tree(links, joints):
    parents = {}
    for joint in joints.values():
        for end in (joint.parent, joint.child):
            if end not in links:
                raise GurdyError('joint %s refers to unknown link %s' % (joint.name, end))
        if joint.child in parents:
            raise GurdyError('link %s has two parent joints (%s, %s)'
                             % (joint.child, parents[joint.child], joint.name))
        parents[joint.child] = joint.name
    roots = [name for name in links if name not in parents]
    if len(roots) != 1:
        raise GurdyError('expected one root link, found %d (%s)' % (len(roots), ', '.join(roots)))


def parse_urdf(text, source='<string>'):
    """Parse URDF XML text into a Model; GurdyError (prefixed with `source`) on bad input."""
    try:
        root = ET.fromstring(text)
    except ET.ParseError as exc:
        raise GurdyError('%s: not well-formed XML: %s' % (source, exc)) from None
    try:
        if root.tag != 'robot':
            raise GurdyError('root element is <%s>, not <robot>' % root.tag)
        links = _unique((_link(e) for e in root.findall('link')), 'link')
        if not links:
            raise GurdyError('no <link>')
        joints = _unique((_joint(e) for e in root.findall('joint')), 'joint')
        _check_tree(links, joints)
        materials = {_attr(m, 'name', 'material'): _material(m) for m in root.findall('material')}
        transmissions = tuple(_transmission(e) for e in root.findall('transmission'))
        for t in transmissions:
            for tj in t.joints:
                if tj.name not in joints:
                    raise GurdyError('transmission %s drives unknown joint %s' % (t.name, tj.name))
        return Model(_attr(root, 'name', 'robot'), links, joints, materials, transmissions,
                     tuple(_gazebo(e) for e in root.findall('gazebo')))
    except GurdyError as exc:
        raise GurdyError('%s: %s' % (source, exc)) from None


def load_urdf(path):
    """Read and parse a URDF file."""
    try:
        with open(path, encoding='utf-8') as f:
            text = f.read()
    except OSError as exc:
        raise GurdyError('cannot read %s: %s' % (path, exc.strerror)) from None
    return parse_urdf(text, str(path))
