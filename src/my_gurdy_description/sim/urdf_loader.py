"""URDF text -> what pybullet loads, plus the joint table (ROS-free apart from rospkg).

`parse_urdf(xml)` does what Gazebo's spawn path does before the physics sees the model:

* parses the XML (lxml; an unparsable text -> GurdyError "unparsable URDF: ...");
* resolves every `package://pkg/path` with rospkg (unknown package -> GurdyError
  "package 'pkg' not found (package://pkg/path)") and `file://` URIs;
* reads the `<gazebo>` extensions (`gazebo_tags.parse_gazebo_tags`) and strips them, with the
  `<transmission>` elements, from the text pybullet gets;
* gives every link without `<inertial>` a tiny mass and inertia (config/sim.yaml massless_link):
  pybullet would make it 1 kg with unit inertia, Gazebo lumps it into its fixed-joint child;
* builds the joint table: one `JointData` per non-fixed joint (URDF order) with the URDF limits
  and the transmission's interface (None = no transmission = not actuated, a passive joint).

`written(parsed)` is a context manager yielding the temporary file pybullet loads (removed after).
"""
import contextlib
import logging
import math
import os
import tempfile
from dataclasses import dataclass, field
from typing import Dict, List, Tuple

from lxml import etree

from ..control.hardware import INTERFACES, JointData
from ..errors import GurdyError
from .gazebo_tags import GazeboTags, parse_gazebo_tags
from .params import sim_params

LOG = logging.getLogger(__name__)
MOVING_JOINT_TYPES = ('revolute', 'continuous', 'prismatic')
KNOWN_JOINT_TYPES = MOVING_JOINT_TYPES + ('fixed', 'floating', 'planar')


@dataclass
class ParsedUrdf:
    """A URDF made ready for pybullet, and what the simulator needs to know about it."""
    name: str                                   # <robot name>
    xml: str                                    # text for pybullet (resolved, no <gazebo>)
    joints: List[JointData]                     # non-fixed joints, URDF order
    gazebo: GazeboTags
    links: List[str]                            # URDF order
    root_link: str
    parents: Dict[str, str]                     # child link -> parent link
    joint_children: Dict[str, str]              # joint -> child link
    joint_dynamics: Dict[str, Tuple[float, float]]  # joint -> (damping, friction), if given
    urdf_mass: float                            # sum of the URDF's <mass> values
    massless_links: List[str]                   # links given massless_link's tiny mass
    warnings: List[str] = field(default_factory=list)

    @property
    def actuated(self):
        return [j for j in self.joints if j.interface is not None]


# ----------------------------------------------------------------------------------- resolving
class PackageResolver:
    """package://pkg/rest -> absolute path, with rospkg (cached)."""

    def __init__(self, rospack=None):
        self._rospack = rospack
        self._cache = {}

    def _pack(self):
        if self._rospack is None:
            import rospkg
            self._rospack = rospkg.RosPack()
        return self._rospack

    def resolve(self, uri):
        if uri.startswith('file://'):
            return uri[len('file://'):]
        if not uri.startswith('package://'):
            return uri
        rest = uri[len('package://'):]
        pkg, _, path = rest.partition('/')
        if pkg not in self._cache:
            import rospkg
            try:
                self._cache[pkg] = self._pack().get_path(pkg)
            except rospkg.ResourceNotFound:
                raise GurdyError("package '%s' not found (%s)" % (pkg, uri)) from None
        return os.path.join(self._cache[pkg], path)


_DEFAULT_RESOLVER = PackageResolver()


# ------------------------------------------------------------------------------------- parsing
def _parse_xml(xml_text):
    if isinstance(xml_text, str):
        xml_bytes = xml_text.encode('utf-8')
    else:
        xml_bytes = xml_text
    try:
        root = etree.fromstring(xml_bytes, etree.XMLParser(remove_comments=True))
    except etree.XMLSyntaxError as e:
        raise GurdyError('unparsable URDF: %s' % e) from None
    if root.tag != 'robot':
        raise GurdyError('unparsable URDF: root element is <%s>, expected <robot>' % root.tag)
    return root


def _num(element, attr, default, what):
    text = element.get(attr) if element is not None else None
    if text is None:
        return default
    try:
        return float(text)
    except ValueError:
        raise GurdyError('unparsable URDF: %s %s=%r is not a number' % (what, attr, text)) \
            from None


def _link_mass(link):
    inertial = link.find('inertial')
    if inertial is None:
        return None
    return _num(inertial.find('mass'), 'value', 0.0, "link '%s' <mass>" % link.get('name'))


def _add_tiny_inertial(link, mass, inertia):
    for old in link.findall('inertial'):
        link.remove(old)
    inertial = etree.SubElement(link, 'inertial')
    etree.SubElement(inertial, 'origin', xyz='0 0 0', rpy='0 0 0')
    etree.SubElement(inertial, 'mass', value=repr(mass))
    etree.SubElement(inertial, 'inertia', ixx=repr(inertia), iyy=repr(inertia),
                     izz=repr(inertia), ixy='0', ixz='0', iyz='0')


def _transmissions(robot, warnings):
    """joint name -> interface ('effort' | 'position' | 'velocity'), as gazebo_ros_control reads
    transmissions (one joint each; the joint's <hardwareInterface>, else the actuator's)."""
    result = {}
    for tr in robot.findall('transmission'):
        joints = tr.findall('joint')
        if len(joints) != 1:
            warnings.append("transmission '%s' has %d joints: gazebo_ros_control supports one "
                            "(skipped)" % (tr.get('name'), len(joints)))
            continue
        joint = joints[0]
        names = [h.text.strip() for h in joint.findall('hardwareInterface') if h.text]
        if not names:
            names = [h.text.strip() for h in tr.findall('actuator/hardwareInterface') if h.text]
            if names:
                warnings.append("transmission '%s': <hardwareInterface> in <actuator> is "
                                "deprecated (put it in <joint>)" % tr.get('name'))
        if not names:
            warnings.append("transmission '%s' has no <hardwareInterface> (skipped)"
                            % tr.get('name'))
            continue
        name = names[0]
        if name not in INTERFACES:
            warnings.append("transmission '%s': hardware interface '%s' is not supported "
                            "(joint not actuated)" % (tr.get('name'), name))
            continue
        if '/' not in name:
            warnings.append("transmission '%s': bare '%s' is deprecated (use "
                            "hardware_interface/%s)" % (tr.get('name'), name, name))
        result[joint.get('name')] = INTERFACES[name]
    return result


def _joint_data(joint, jtype, interface):
    limit = joint.find('limit')
    what = "joint '%s' <limit>" % joint.get('name')
    data = JointData(name=joint.get('name'), type=jtype, interface=interface)
    if limit is not None:
        if jtype != 'continuous':
            data.lower = _num(limit, 'lower', 0.0, what)
            data.upper = _num(limit, 'upper', 0.0, what)
        data.effort_limit = _num(limit, 'effort', 0.0, what)
        data.velocity_limit = _num(limit, 'velocity', 0.0, what)
    elif jtype != 'continuous':
        raise GurdyError("unparsable URDF: %s joint '%s' needs a <limit>"
                         % (jtype, joint.get('name')))
    return data


def parse_urdf(xml_text, model_name=None, robot_namespace=None, resolver=None) -> ParsedUrdf:
    """Parse and prepare a URDF (see the module docstring). `model_name` (default the robot's
    name) is gazebo_ros_control's default namespace; `robot_namespace` overrides every plugin's."""
    robot = _parse_xml(xml_text)
    resolver = resolver or _DEFAULT_RESOLVER
    params = sim_params()['massless_link']
    warnings = []
    name = robot.get('name') or 'robot'
    model_name = model_name or name

    links = [e.get('name') for e in robot.findall('link')]
    if not links:
        raise GurdyError('unparsable URDF: no <link>')
    if len(set(links)) != len(links):
        raise GurdyError('unparsable URDF: duplicate link names')
    parents, joint_children, joint_types, joint_elems = {}, {}, {}, []
    for joint in robot.findall('joint'):
        jname, jtype = joint.get('name'), joint.get('type')
        if jtype not in KNOWN_JOINT_TYPES:
            raise GurdyError("unparsable URDF: joint '%s' has type %r" % (jname, jtype))
        parent, child = joint.find('parent'), joint.find('child')
        if parent is None or child is None:
            raise GurdyError("unparsable URDF: joint '%s' needs <parent> and <child>" % jname)
        p, c = parent.get('link'), child.get('link')
        if p not in links or c not in links:
            raise GurdyError("unparsable URDF: joint '%s' refers to an unknown link" % jname)
        if c in parents:
            raise GurdyError("unparsable URDF: link '%s' has two parents" % c)
        parents[c] = p
        joint_children[jname] = c
        joint_types[jname] = jtype
        joint_elems.append(joint)
    roots = [l for l in links if l not in parents]
    if len(roots) != 1:
        raise GurdyError('unparsable URDF: expected one root link, found %d' % len(roots))

    gazebo = parse_gazebo_tags(robot, model_name, robot_namespace)
    interfaces = _transmissions(robot, warnings)
    for jname in interfaces:
        if jname not in joint_types:
            warnings.append("transmission for unknown joint '%s' (skipped)" % jname)
        elif joint_types[jname] not in MOVING_JOINT_TYPES:
            warnings.append("transmission for %s joint '%s' (skipped)"
                            % (joint_types[jname], jname))

    joints, dynamics = [], {}
    for joint in joint_elems:
        jname, jtype = joint.get('name'), joint.get('type')
        if jtype in ('floating', 'planar'):
            warnings.append("%s joint '%s' is not supported by pybullet (treated as fixed)"
                            % (jtype, jname))
            continue
        if jtype == 'fixed':
            continue
        joints.append(_joint_data(joint, jtype, interfaces.get(jname)))
        dyn = joint.find('dynamics')
        if dyn is None:
            continue   # the simulator's joints.default_friction_share applies (config/sim.yaml)
        dynamics[jname] = (_num(dyn, 'damping', 0.0, "joint '%s' <dynamics>" % jname),
                           _num(dyn, 'friction', 0.0, "joint '%s' <dynamics>" % jname))

    urdf_mass, massless = 0.0, []
    for link in robot.findall('link'):
        lname = link.get('name')
        mass = _link_mass(link)
        if mass is not None and mass > 0:
            urdf_mass += mass
            continue
        massless.append(lname)
        _add_tiny_inertial(link, params['mass'], params['inertia'])
        parent_joint = next((j for j, c in joint_children.items() if c == lname), None)
        if parent_joint is not None and joint_types[parent_joint] != 'fixed':
            warnings.append("link '%s' has no mass and a moving joint: Gazebo drops such a "
                            "link, here it gets %g kg" % (lname, params['mass']))

    for mesh in robot.iter('mesh'):
        uri = mesh.get('filename')
        if uri:
            path = resolver.resolve(uri)
            if not os.path.isfile(path):    # pybullet would only say "Cannot load URDF file."
                raise GurdyError('%s: mesh file not found: %s%s' % (
                    _mesh_owner(mesh), uri, '' if path == uri else ' (%s)' % path))
            mesh.set('filename', path)
    for tag in ('gazebo', 'transmission'):
        for element in robot.findall(tag):
            robot.remove(element)

    return ParsedUrdf(
        name=name, xml=etree.tostring(robot, encoding='unicode'), joints=joints, gazebo=gazebo,
        links=links, root_link=roots[0], parents=parents, joint_children=joint_children,
        joint_dynamics=dynamics, urdf_mass=urdf_mass, massless_links=massless,
        warnings=warnings + gazebo.warnings)


def _mesh_owner(mesh):
    """"link 'x' <visual>" for a <mesh> element (its link and visual/collision element)."""
    owner, link = None, mesh.getparent()
    while link is not None and link.tag != 'link':
        if link.tag in ('visual', 'collision'):
            owner = link.tag
        link = link.getparent()
    name = "link '%s'" % link.get('name') if link is not None else 'a <mesh>'
    return '%s <%s>' % (name, owner) if owner else name


@contextlib.contextmanager
def written(parsed: ParsedUrdf):
    """The prepared URDF as a temporary file (for pybullet.loadURDF), removed afterwards."""
    fd, path = tempfile.mkstemp(prefix='gurdy_%s_' % parsed.name, suffix='.urdf')
    try:
        with os.fdopen(fd, 'w') as f:
            f.write(parsed.xml)
        yield path
    finally:
        with contextlib.suppress(OSError):
            os.remove(path)


def check_total_mass(parsed: ParsedUrdf, loaded_mass: float):
    """GurdyError unless the loaded model's mass (tiny masses of inertial-less links included)
    equals the URDF's sum within config/sim.yaml's massless_link.total_mass_tolerance."""
    tol = sim_params()['massless_link']['total_mass_tolerance']
    expected = parsed.urdf_mass
    if expected <= 0:
        return
    if not math.isclose(loaded_mass, expected, rel_tol=tol):
        raise GurdyError("model '%s': loaded mass %.6g kg differs from the URDF's %.6g kg by "
                         "more than %g %%" % (parsed.name, loaded_mass, expected, 100 * tol))
