"""A small ROS-free URDF reader: links, joints, limits, inertials, transmissions and <gazebo> tags.

`load_urdf(path)` / `parse_urdf(text)` return a frozen `Model` (the records are in
description/urdf_records.py); any malformed input raises `GurdyError` with a one-line message.
Used by the tests, the simulator's loader and the joint mover; description/urdf_edit.py
rewrites a URDF's XML (the web view's visual part, added joint dynamics) from parse_xml. Only what URDF (and Gazebo's
extensions) say is read; nothing is defaulted that the file does not give, except URDF's own
defaults (origin 0, axis 1 0 0).
"""
import math
import xml.etree.ElementTree as ET

from my_gurdy_description.description.urdf_records import (  # noqa: F401 (the reader's API)
    JOINT_TYPES, MOVING_JOINT_TYPES, SHAPES, Actuator, Collision, Dynamics, GazeboElement,
    Geometry, Inertial, Joint, Limit, Link, Model, Plugin, Pose, Sensor, Transmission,
    TransmissionJoint, Visual)
from my_gurdy_description.errors import GurdyError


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
    collisions = tuple(Collision(_pose(c, where + ' collision'), _geometry(c, where + ' collision'),
                                 c.get('name')) for c in elem.findall('collision'))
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
    dyn = None if dynamics is None else Dynamics(
        *(_float(dynamics.get(k, '0'), '%s dynamics %s' % (where, k))
          for k in ('damping', 'friction')))
    return Joint(name, jtype, _attr(parent, 'link', where), _attr(child, 'link', where),
                 _pose(elem, where),
                 _floats(axis.get('xyz'), 3, where + ' axis') if axis is not None else (1.0, 0.0, 0.0),
                 lim, dyn)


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


# Elements nested deeper than this are refused (a URDF's deepest, a <gazebo> plugin's or sensor's
# settings, is ~8 levels): the readers and writers of the tree recurse once per level, and
# 100 000 levels ended in a RecursionError.
MAX_DEPTH = 100


def _check_depth(root):
    stack = [(root, 1)]
    while stack:
        elem, depth = stack.pop()
        if depth > MAX_DEPTH:
            raise GurdyError('<%s> is nested %d elements deep: at most %d' % (
                elem.tag, depth, MAX_DEPTH))
        stack.extend((child, depth + 1) for child in elem)


def parse_urdf(text, source='<string>'):
    """Parse URDF XML text (str or bytes) into a Model; GurdyError (prefixed with `source`) on
    bad input."""
    return parse_urdf_tree(text, source)[0]


def parse_xml(text, source='<string>'):
    """The root element of URDF XML text (str or bytes), nested at most MAX_DEPTH deep;
    GurdyError (prefixed with `source`) when the text is not well-formed. The one place the
    package parses URDF text: description/urdf_edit.py rewrites what this returns."""
    try:
        root = ET.fromstring(text)
    except ET.ParseError as exc:
        raise GurdyError('%s: not well-formed XML: %s' % (source, exc)) from None
    try:
        _check_depth(root)
    except GurdyError as exc:
        raise GurdyError('%s: %s' % (source, exc)) from None
    return root


def parse_urdf_tree(text, source='<string>'):
    """(Model, the parsed <robot> element): for a caller that rewrites the XML it read (the
    simulator's loader), so that one reading gives both."""
    root = parse_xml(text, source)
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
                     tuple(_gazebo(e) for e in root.findall('gazebo'))), root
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
