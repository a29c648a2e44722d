"""SDF models, the subset a Gazebo user writes by hand, for the pybullet world (ROS-free).

A model is `<model name>` with `<static>`, `<pose>` and ONE `<link>`: its `<pose>`,
`<inertial>` (mass, pose, inertia), `<collision>`s (box / cylinder / sphere geometry,
`<surface><friction><ode><mu>/<mu2>` and `<surface><contact><ode><kp>/<kd>`) and `<visual>`s
(the same geometries, `<material>` ambient / diffuse or a Gazebo/<Colour> script). `to_urdf()`
turns it into the URDF the World loads like any robot (friction as `<gazebo reference>` tags);
a static model whose only shape is a `<plane>` is a ground plane (World.add_ground).

The link's `<pose>` is folded into its shapes and inertial: the model frame is the link frame.
Anything that would simulate differently if it were skipped (joints, plugins, sensors, meshes,
more links, relative_to poses, ...) raises SdfError with one line naming it; purely visual
elements are accepted (the visuals' colours are kept for pictures).
"""
import math
from dataclasses import dataclass, field
from typing import List, Optional, Tuple
from xml.sax.saxutils import quoteattr

from lxml import etree

from ..errors import GurdyError
from ..sim_math import compose_pose, quaternion_from_rpy, rpy_from_quaternion
from .params import sim_params

IDENTITY = ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0))
# Gazebo's material scripts users put in SDF most (Gazebo/<Name>), as RGBA.
GAZEBO_COLOURS = {
    'Gazebo/White': (1.0, 1.0, 1.0, 1.0), 'Gazebo/Black': (0.0, 0.0, 0.0, 1.0),
    'Gazebo/Grey': (0.7, 0.7, 0.7, 1.0), 'Gazebo/Gray': (0.7, 0.7, 0.7, 1.0),
    'Gazebo/DarkGrey': (0.175, 0.175, 0.175, 1.0), 'Gazebo/Red': (1.0, 0.0, 0.0, 1.0),
    'Gazebo/Green': (0.0, 1.0, 0.0, 1.0), 'Gazebo/Blue': (0.0, 0.0, 1.0, 1.0),
    'Gazebo/Yellow': (1.0, 1.0, 0.0, 1.0), 'Gazebo/Orange': (1.0, 0.5088, 0.0468, 1.0),
    'Gazebo/Purple': (1.0, 0.0, 1.0, 1.0), 'Gazebo/Turquoise': (0.0, 1.0, 1.0, 1.0),
    'Gazebo/Wood': (0.6, 0.4, 0.2, 1.0),
}
DEFAULT_RGBA = (0.7, 0.7, 0.7, 1.0)
# Elements accepted but not simulated: they change nothing pybullet computes.
VISUAL_ONLY = {
    'model': {'allow_auto_disable', 'enable_wind', 'self_collide'},
    'link': {'self_collide', 'enable_wind', 'must_be_base_link'},
    'collision': {'laser_retro', 'max_contacts'},
    'visual': {'cast_shadows', 'transparency', 'laser_retro', 'meta', 'plugin'},
}


class SdfError(GurdyError):
    """An SDF text this simulator cannot load as Gazebo would (one line)."""


@dataclass
class Geometry:
    kind: str                              # box | cylinder | sphere | plane
    size: Tuple[float, ...] = ()           # box (x, y, z); cylinder (radius, length); sphere (r,)
    normal: Tuple[float, float, float] = (0.0, 0.0, 1.0)   # plane

    def urdf(self):
        if self.kind == 'box':
            return '<box size="%r %r %r"/>' % self.size
        if self.kind == 'cylinder':
            return '<cylinder radius="%r" length="%r"/>' % self.size
        return '<sphere radius="%r"/>' % self.size


@dataclass
class Shape:
    """A collision or a visual of the link (pose in the model frame)."""
    name: str
    pose: Tuple
    geometry: Geometry
    mu: Optional[float] = None
    mu2: Optional[float] = None
    kp: Optional[float] = None
    kd: Optional[float] = None
    rgba: Optional[Tuple[float, float, float, float]] = None


@dataclass
class Inertial:
    mass: float = 1.0                      # SDF's defaults
    pose: Tuple = IDENTITY
    inertia: Tuple[float, ...] = (1.0, 0.0, 0.0, 1.0, 0.0, 1.0)   # ixx ixy ixz iyy iyz izz


@dataclass
class SdfModel:
    name: str
    static: bool = False
    pose: Tuple = IDENTITY                 # the model frame in its parent (world / include)
    link: str = 'link'
    inertial: Inertial = field(default_factory=Inertial)
    collisions: List[Shape] = field(default_factory=list)
    visuals: List[Shape] = field(default_factory=list)

    @property
    def plane(self) -> Optional[Shape]:
        """The plane collision of a ground-plane model, else None."""
        planes = [c for c in self.collisions if c.geometry.kind == 'plane']
        return planes[0] if planes else None

    def to_urdf(self, contact=None):
        """The URDF text of this model (root link = the model frame). A dynamic model whose
        collisions give no kp / kd gets config/sim.yaml's sdf_contact values (see there)."""
        out = ['<robot name=%s>' % quoteattr(self.name), '  <link name=%s>' % quoteattr(self.link)]
        i = self.inertial
        out.append('    <inertial>%s<mass value="%r"/><inertia ixx="%r" ixy="%r" ixz="%r" '
                   'iyy="%r" iyz="%r" izz="%r"/></inertial>' % ((_origin(i.pose), i.mass)
                                                               + tuple(i.inertia)))
        for c in self.collisions:
            out.append('    <collision name=%s>%s<geometry>%s</geometry></collision>'
                       % (quoteattr(c.name), _origin(c.pose), c.geometry.urdf()))
        for v in self.visuals:
            rgba = v.rgba or DEFAULT_RGBA
            out.append('    <visual name=%s>%s<geometry>%s</geometry><material name=%s>'
                       '<color rgba="%r %r %r %r"/></material></visual>'
                       % ((quoteattr(v.name), _origin(v.pose), v.geometry.urdf(),
                           quoteattr('%s_%s' % (self.name, v.name))) + tuple(rgba)))
        out.append('  </link>')
        surface = self.collisions[0] if self.collisions else None
        tags = []
        if surface is not None:
            values = dict((t, getattr(surface, t)) for t in ('mu', 'mu2', 'kp', 'kd'))
            if not self.static and values['kp'] is None and values['kd'] is None:
                contact = contact or sim_params()['sdf_contact']
                values['kp'] = contact['kp_per_kg'] * self.inertial.mass
                values['kd'] = contact['kd_per_kg'] * self.inertial.mass
            for tag in ('mu', 'mu2', 'kp', 'kd'):
                value = values[tag]
                if value is not None:
                    name = 'mu1' if tag == 'mu' else tag
                    tags.append('<%s>%r</%s>' % (name, value, name))
        if tags:
            out.append('  <gazebo reference=%s>%s</gazebo>' % (quoteattr(self.link), ''.join(tags)))
        out.append('</robot>')
        return '\n'.join(out)


def _origin(pose):
    (x, y, z), q = pose
    r, p, yaw = rpy_from_quaternion(q)
    return '<origin xyz="%r %r %r" rpy="%r %r %r"/>' % (x, y, z, r, p, yaw)


# ---------------------------------------------------------------------------------- parsing
def parse_xml(text, what='SDF'):
    """The root element of an XML text (comments dropped); SdfError when unparsable."""
    data = text.encode('utf-8') if isinstance(text, str) else text
    try:
        return etree.fromstring(data, etree.XMLParser(remove_comments=True))
    except etree.XMLSyntaxError as exc:
        raise SdfError('unparsable %s: %s' % (what, exc)) from None


def numbers(text, count, what):
    """`count` floats from a whitespace-separated text (SdfError otherwise, or if not finite)."""
    try:
        values = tuple(float(v) for v in (text or '').split())
    except ValueError:
        raise SdfError('%s: %r is not %d numbers' % (what, text, count)) from None
    if len(values) != count or not all(math.isfinite(v) for v in values):
        raise SdfError('%s: %r is not %d finite numbers' % (what, text, count))
    return values


def number(element, tag, default, what, positive=False):
    child = element.find(tag)
    if child is None:
        return default
    value = numbers(child.text, 1, '%s <%s>' % (what, tag))[0]
    if positive and value <= 0:
        raise SdfError('%s <%s> must be > 0, got %g' % (what, tag, value))
    return value


def boolean(element, tag, default, what):
    child = element.find(tag)
    if child is None:
        return default
    text = (child.text or '').strip().lower()
    if text in ('1', 'true'):
        return True
    if text in ('0', 'false'):
        return False
    raise SdfError('%s <%s>: %r is not a boolean' % (what, tag, child.text))


def parse_pose(element, what):
    """The <pose> child of element as (xyz, quaternion), identity when absent."""
    pose = element.find('pose')
    if pose is None:
        return IDENTITY
    if pose.get('relative_to'):
        raise SdfError('%s <pose relative_to=%r>: only poses relative to the parent are '
                       'supported' % (what, pose.get('relative_to')))
    if pose.get('rotation_format', 'euler_rpy') == 'quat_xyzw':
        v = numbers(pose.text, 7, '%s <pose>' % what)
        n = math.hypot(*v[3:])      # no overflow for huge components
        if n < 1e-9:
            raise SdfError('%s <pose>: zero quaternion' % what)
        return v[:3], tuple(c / n for c in v[3:])
    v = numbers(pose.text, 6, '%s <pose>' % what)
    rpy = v[3:]
    if (pose.get('degrees') or '').strip().lower() in ('1', 'true'):
        rpy = tuple(math.radians(a) for a in rpy)
    return v[:3], quaternion_from_rpy(*rpy)


def _check_children(element, known, what):
    """SdfError for a child element that is neither handled nor visual-only."""
    allowed = set(known) | VISUAL_ONLY.get(element.tag, set())
    for child in element:
        if not isinstance(child.tag, str):
            continue
        if child.tag not in allowed:
            raise SdfError('%s: <%s> is not supported by this simulator' % (what, child.tag))


def _geometry(element, what, allow_plane):
    geometry = element.find('geometry')
    if geometry is None:
        raise SdfError('%s has no <geometry>' % what)
    shapes = [g for g in geometry if isinstance(g.tag, str)]
    if len(shapes) != 1:
        raise SdfError('%s <geometry> must hold exactly one shape' % what)
    g = shapes[0]
    where = '%s <%s>' % (what, g.tag)
    if g.tag == 'box':
        size = numbers(g.findtext('size', '1 1 1'), 3, where + ' <size>')
        if min(size) <= 0:
            raise SdfError('%s <size> must be > 0' % where)
        return Geometry('box', size)
    if g.tag == 'cylinder':
        return Geometry('cylinder', (number(g, 'radius', 1.0, where, True),
                                     number(g, 'length', 1.0, where, True)))
    if g.tag == 'sphere':
        return Geometry('sphere', (number(g, 'radius', 1.0, where, True),))
    if g.tag == 'plane' and allow_plane:
        normal = numbers(g.findtext('normal', '0 0 1'), 3, where + ' <normal>')
        n = math.sqrt(sum(c * c for c in normal))
        if n < 1e-9:
            raise SdfError('%s <normal> has zero length' % where)
        return Geometry('plane', (), tuple(c / n for c in normal))
    if g.tag == 'plane':
        raise SdfError('%s: a plane must be the only collision of a static model' % what)
    raise SdfError('%s: <%s> geometry is not supported (box, cylinder, sphere, plane)'
                   % (what, g.tag))


def _surface(collision, shape, what):
    surface = collision.find('surface')
    if surface is None:
        return
    ode = surface.find('friction/ode')
    if ode is not None:
        shape.mu = number(ode, 'mu', None, what + ' friction')
        shape.mu2 = number(ode, 'mu2', None, what + ' friction')
        for value in (shape.mu, shape.mu2):
            if value is not None and value < 0:
                raise SdfError('%s friction must be >= 0, got %g' % (what, value))
    contact = surface.find('contact/ode')
    if contact is not None:
        shape.kp = number(contact, 'kp', None, what + ' contact', positive=True)
        shape.kd = number(contact, 'kd', None, what + ' contact')
        if shape.kd is not None and shape.kd < 0:
            raise SdfError('%s contact kd must be >= 0, got %g' % (what, shape.kd))


def _rgba(visual, what):
    material = visual.find('material')
    if material is None:
        return None
    for tag in ('diffuse', 'ambient'):
        text = material.findtext(tag)
        if text is not None:
            values = numbers(text, 4, '%s <material><%s>' % (what, tag))
            return tuple(min(max(v, 0.0), 1.0) for v in values)
    script = material.findtext('script/name')
    return GAZEBO_COLOURS.get((script or '').strip())


def _inertial(link, link_pose, what):
    element = link.find('inertial')
    if element is None:
        return Inertial(pose=link_pose)
    mass = number(element, 'mass', 1.0, what + ' <inertial>', positive=True)
    inertia = element.find('inertia')
    values = [1.0, 0.0, 0.0, 1.0, 0.0, 1.0]
    if inertia is not None:
        for k, tag in enumerate(('ixx', 'ixy', 'ixz', 'iyy', 'iyz', 'izz')):
            values[k] = number(inertia, tag, values[k], what + ' <inertia>')
        if min(values[0], values[3], values[5]) <= 0:
            raise SdfError('%s <inertia>: ixx, iyy, izz must be > 0' % what)
    pose = compose(link_pose, parse_pose(element, what + ' <inertial>'))
    return Inertial(mass, pose, tuple(values))


def compose(outer, inner):
    return compose_pose(outer[0], outer[1], inner[0], inner[1])


def parse_model(element, name=None, pose=None, static=None, outer=None) -> SdfModel:
    """An SdfModel from a <model> element; name / pose / static replace the file's (as an
    <include>'s do); `outer` is composed outside the model pose (spawn_sdf_model's
    initial_pose and reference frame, as Gazebo composes them)."""
    name = name or element.get('name')
    if not name:
        raise SdfError('<model> has no name')
    what = "SDF model '%s'" % name
    _check_children(element, ('static', 'pose', 'link'), what)
    links = element.findall('link')
    if len(links) != 1:
        raise SdfError('%s has %d links: only single-link models are supported'
                       % (what, len(links)))
    link = links[0]
    lname = link.get('name') or 'link'
    lwhat = "%s link '%s'" % (what, lname)
    _check_children(link, ('pose', 'inertial', 'collision', 'visual', 'gravity', 'kinematic',
                           'velocity_decay'), lwhat)
    if not boolean(link, 'gravity', True, lwhat):
        raise SdfError('%s: <gravity>false is not supported' % lwhat)
    if boolean(link, 'kinematic', False, lwhat):
        raise SdfError('%s: <kinematic>true is not supported' % lwhat)
    decay = link.find('velocity_decay')
    if decay is not None and (number(decay, 'linear', 0.0, lwhat) or
                              number(decay, 'angular', 0.0, lwhat)):
        raise SdfError('%s: <velocity_decay> is not supported' % lwhat)
    model_pose = parse_pose(element, what) if pose is None else pose
    if outer is not None:
        model_pose = compose(outer, model_pose)
    is_static = boolean(element, 'static', False, what) if static is None else bool(static)
    link_pose = parse_pose(link, lwhat)
    model = SdfModel(name, is_static, model_pose, lname, _inertial(link, link_pose, lwhat))
    collisions = link.findall('collision')
    for k, c in enumerate(collisions):
        cname = c.get('name') or 'collision_%d' % k
        cwhat = "%s collision '%s'" % (lwhat, cname)
        _check_children(c, ('pose', 'geometry', 'surface'), cwhat)
        shape = Shape(cname, compose(link_pose, parse_pose(c, cwhat)),
                      _geometry(c, cwhat, allow_plane=is_static and len(collisions) == 1))
        _surface(c, shape, cwhat)
        model.collisions.append(shape)
    for k, v in enumerate(link.findall('visual')):
        vname = v.get('name') or 'visual_%d' % k
        vwhat = "%s visual '%s'" % (lwhat, vname)
        _check_children(v, ('pose', 'geometry', 'material'), vwhat)
        geometry = _geometry(v, vwhat, allow_plane=True)
        if geometry.kind != 'plane':
            model.visuals.append(Shape(vname, compose(link_pose, parse_pose(v, vwhat)), geometry,
                                       rgba=_rgba(v, vwhat)))
    if len(model.collisions) > 1 and len({(c.mu, c.mu2, c.kp, c.kd)
                                          for c in model.collisions}) > 1:
        raise SdfError('%s: collisions with different surfaces (pybullet has one per link)'
                       % lwhat)
    return model


def model_from_text(text, name=None, outer=None) -> SdfModel:
    """The model of an SDF text <sdf><model>, named `name`, its own pose composed inside
    `outer`."""
    root = parse_xml(text)
    if root.tag not in ('sdf', 'gazebo'):
        raise SdfError('root element is <%s>, expected <sdf>' % root.tag)
    models = root.findall('model')
    if len(models) != 1:
        raise SdfError('expected one <model> in <sdf>, found %d' % len(models))
    return parse_model(models[0], name=name, outer=outer)


def drop_rebounds(heights=(0.5, 1.0), masses=(0.1, 1.0, 10.0), steps=(0.001, 0.002)):
    """[(time step, mass, height, rebound mm, sink at rest mm)] of a 10 cm box dropped on the
    ground plane (the figures of config/sim.yaml's sdf_contact)."""
    from .simulation import Simulation
    from .world import World
    rows = []
    for dt in steps:
        for mass in masses:
            for height in heights:
                model = SdfModel('box', pose=((0.0, 0.0, height), IDENTITY[1]),
                                 inertial=Inertial(mass, IDENTITY, (mass / 600.0, 0.0, 0.0,
                                                                    mass / 600.0, 0.0,
                                                                    mass / 600.0)),
                                 collisions=[Shape('c', IDENTITY, Geometry('box', (0.1,) * 3))])
                with World(time_step=dt) as world:
                    robot = world.spawn('box', model.to_urdf(), pose=model.pose)
                    sim, zs = Simulation(world), []
                    for _ in range(int(round(1.5 / dt))):
                        sim.step()
                        zs.append(robot.base_pose()[0][2])
                landed = next(i for i, z in enumerate(zs) if z < 0.05)
                rows.append((dt, mass, height, 1000 * max(0.0, max(zs[landed:]) - 0.05),
                             1000 * (0.05 - zs[-1])))
    return rows


if __name__ == '__main__':
    for row in drop_rebounds():
        print('step %.3f s, %5.1f kg box from %.1f m: rebound %.2f mm, sink at rest %.3f mm' % row)
