"""URDF XML rewritten (ROS-free): the part a viewer draws, the joint dynamics a robot's author
adds for Gazebo, the simulator loader's edits (set_inertial, to_text). Text is read with the
package's one reader (urdf_model.parse_xml); no module outside description/ reads or writes URDF
XML (test/unit/test_urdf_reading.py).
"""
import xml.etree.ElementTree as ET

from .urdf_model import parse_xml

# What a viewer draws (the browser view's urdf-loader reads these), element by element with its
# attributes: every other element and attribute (collision, inertial, gazebo, transmission,
# unknown ones) is left out. A URDF carrying a 20 MB unknown element went whole to every page.
DRAWN = {'robot': ('name',), 'link': ('name',), 'visual': ('name',),
         'origin': ('xyz', 'rpy'), 'geometry': (), 'box': ('size',),
         'cylinder': ('radius', 'length'), 'sphere': ('radius',), 'mesh': ('filename', 'scale'),
         'material': ('name',), 'color': ('rgba',), 'joint': ('name', 'type'),
         'parent': ('link',), 'child': ('link',), 'axis': ('xyz',),
         'limit': ('lower', 'upper')}
CHILDREN = {'robot': ('link', 'joint', 'material'), 'link': ('visual',),
            'visual': ('origin', 'geometry', 'material'),
            'geometry': ('box', 'cylinder', 'sphere', 'mesh'), 'material': ('color',),
            'joint': ('origin', 'parent', 'child', 'axis', 'limit')}


def _copy(element):
    out = ET.Element(element.tag, {k: v for k, v in element.attrib.items()
                                   if k in DRAWN[element.tag]})
    out.text = '\n' if len(element) else None
    for child in element:
        if child.tag in CHILDREN.get(element.tag, ()):
            out.append(_copy(child))
            out[-1].tail = '\n'
    return out


def visual_urdf(xml_text, mesh_url, max_chars):
    """(URDF text with only what a viewer draws (DRAWN), meshes named by URL; hidden mesh
    filenames). mesh_url(filename) gives the served URL or None (the visual is dropped and its
    filename listed). A text longer than `max_chars` goes as its links and joints only, listed
    as "(visuals: N characters)", and as the bare <robot> if that is still longer."""
    robot = _copy(parse_xml(xml_text, 'visual URDF'))
    hidden = []
    for link in robot.findall('link'):
        for visual in link.findall('visual'):
            mesh = visual.find('geometry/mesh')
            if mesh is None:
                continue
            url = mesh_url(mesh.get('filename', ''))
            if url is None:
                hidden.append(mesh.get('filename', ''))
                link.remove(visual)
            else:
                mesh.set('filename', url)
    text = ET.tostring(robot, encoding='unicode')
    if len(text) > max_chars:
        hidden.append('(visuals: %d characters)' % len(text))
        for link in robot.findall('link'):
            for visual in link.findall('visual'):
                link.remove(visual)
        text = ET.tostring(robot, encoding='unicode')
        if len(text) > max_chars:
            text = ET.tostring(ET.Element('robot', robot.attrib), encoding='unicode')
    return text, hidden


def with_joint_friction(urdf_xml, friction):
    """The URDF with `<dynamics friction=...>` on every revolute/continuous joint that has no
    <dynamics> (what a URDF author would add for servo friction; Gazebo honours it too)."""
    robot = parse_xml(urdf_xml, 'URDF')
    for joint in robot.findall('joint'):
        if joint.get('type') in ('revolute', 'continuous') and joint.find('dynamics') is None:
            ET.SubElement(joint, 'dynamics', damping='0', friction=repr(float(friction)))
    return ET.tostring(robot, encoding='unicode')


def with_joint_dynamics(urdf_xml, damping, friction=0.0, implicit=True):
    """The URDF with `<dynamics damping friction>` on every revolute/continuous joint (replacing
    its own) and, with `implicit`, `<implicitSpringDamper>true` in a `<gazebo reference>` for
    each: a user's robot package as written for Gazebo (sim/joint_dynamics.py)."""
    robot = parse_xml(urdf_xml, 'URDF')
    for joint in robot.findall('joint'):
        if joint.get('type') not in ('revolute', 'continuous'):
            continue
        for old in joint.findall('dynamics'):
            joint.remove(old)
        ET.SubElement(joint, 'dynamics', damping=repr(float(damping)),
                      friction=repr(float(friction)))
        if implicit:
            gazebo = ET.SubElement(robot, 'gazebo', reference=joint.get('name'))
            ET.SubElement(gazebo, 'implicitSpringDamper').text = 'true'
    return ET.tostring(robot, encoding='unicode')


def set_inertial(link, mass, inertia):
    """Replace the <inertial> of a <link> element with `mass` (kg) at its origin and the
    diagonal `inertia` (kg m^2) about it."""
    for old in link.findall('inertial'):
        link.remove(old)
    inertial = ET.SubElement(link, 'inertial')
    ET.SubElement(inertial, 'origin', xyz='0 0 0', rpy='0 0 0')
    ET.SubElement(inertial, 'mass', value=repr(mass))
    ET.SubElement(inertial, 'inertia', ixx=repr(inertia), iyy=repr(inertia), izz=repr(inertia),
                  ixy='0', ixz='0', iyz='0')


def to_text(element):
    """An element (a <robot> parse_xml or urdf_model.parse_urdf_tree gave, edited) as text."""
    return ET.tostring(element, encoding='unicode')
