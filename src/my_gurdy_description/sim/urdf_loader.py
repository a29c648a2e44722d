"""URDF text -> what pybullet loads, plus the joint table (ROS-free apart from rospkg).

`prepare_for_pybullet(xml)` does what Gazebo's spawn path does before the physics sees the
model:

* reads the text with the package's one URDF reader (description/urdf_model.py): any malformed
  text -> GurdyError "unparsable URDF: ...";
* resolves every `package://pkg/path` with rospkg (unknown package -> GurdyError
  "package 'pkg' not found (package://pkg/path)") and `file://` URIs;
* interprets the `<gazebo>` records (`gazebo_tags.parse_gazebo_tags`) and keeps only the
  `<link>`, `<joint>` and `<material>` elements in the text pybullet gets;
* gives every link without `<inertial>` a tiny mass and inertia (config/sim.yaml massless_link):
  pybullet would make it 1 kg with unit inertia, Gazebo lumps it into its fixed-joint child;
* builds the joint table: one `JointData` per non-fixed joint (URDF order) with the URDF limits
  and the transmission's interface, read as gazebo_ros_control reads transmissions (None = no
  transmission = not actuated, a passive joint).

`written(parsed)` is a context manager yielding the temporary file pybullet loads (removed after).
"""
import contextlib
import hashlib
import logging
import math
import os
import re
import tempfile
import threading
from dataclasses import dataclass, field
from typing import Dict, List, Tuple

from ..control.hardware import INTERFACES, JointData
from ..description import urdf_edit
from ..description.urdf_model import MOVING_JOINT_TYPES, Model, parse_urdf_tree
from ..errors import GurdyError
from .gazebo_tags import GazeboTags, parse_gazebo_tags
from .mesh_check import check_mesh
from .params import sim_params

LOG = logging.getLogger(__name__)
# Links of one model, the base included: pybullet's getJointState and getLinkState fail for every
# link of a body with more (MAX_DEGREE_OF_FREEDOM = MAX_NUM_LINKS = 128 in bullet3's
# SharedMemoryPublic.h; measured: 128 links load and answer, 129 do not)
PYBULLET_MAX_LINKS = 128
# The <robot> children pybullet, the properties services and the web view read; the others
# (<gazebo> and <transmission>, read above, and unknown ones, which urdfdom ignores) are not
# kept: a 20 MB unknown element stayed in the server's memory and went to every web page
KEPT_ELEMENTS = ('link', 'joint', 'material')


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
    model: Model = None                         # the description reader's record of the URDF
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


# ------------------------------------------------------------------------------ interpretation
def _transmissions(model, warnings):
    """joint name -> interface ('effort' | 'position' | 'velocity'), as gazebo_ros_control reads
    transmissions (one joint each; the joint's <hardwareInterface>, else the actuator's)."""
    result = {}
    for tr in model.transmissions:
        if len(tr.joints) != 1:
            warnings.append("transmission '%s' has %d joints: gazebo_ros_control supports one "
                            "(skipped)" % (tr.name, len(tr.joints)))
            continue
        joint = tr.joints[0]
        names = list(joint.hardware_interfaces)
        if not names:
            names = [h for a in tr.actuators for h in a.hardware_interfaces]
            if names:
                warnings.append("transmission '%s': <hardwareInterface> in <actuator> is "
                                "deprecated (put it in <joint>)" % tr.name)
        if not names:
            warnings.append("transmission '%s' has no <hardwareInterface> (skipped)" % tr.name)
            continue
        name = names[0]
        if name not in INTERFACES:
            warnings.append("transmission '%s': hardware interface '%s' is not supported "
                            "(joint not actuated)" % (tr.name, name))
            continue
        if '/' not in name:
            warnings.append("transmission '%s': bare '%s' is deprecated (use "
                            "hardware_interface/%s)" % (tr.name, name, name))
        if model.joints[joint.name].type not in MOVING_JOINT_TYPES:
            warnings.append("transmission for %s joint '%s' (skipped)"
                            % (model.joints[joint.name].type, joint.name))
            continue
        result[joint.name] = INTERFACES[name]
    return result


def _joint_data(joint, interface):
    data = JointData(name=joint.name, type=joint.type, interface=interface)
    if joint.limit is not None:
        if joint.type != 'continuous':
            data.lower, data.upper = joint.limit.lower, joint.limit.upper
        data.effort_limit = joint.limit.effort
        data.velocity_limit = joint.limit.velocity
    return data


def prepare_for_pybullet(xml_text, model_name=None, robot_namespace=None,
                         resolver=None) -> ParsedUrdf:
    """Read a URDF and prepare it for pybullet (see the module docstring). `model_name` (default the robot's
    name) is gazebo_ros_control's default namespace; `robot_namespace` overrides every plugin's."""
    model, robot = parse_urdf_tree(xml_text, 'unparsable URDF')
    if len(model.links) > PYBULLET_MAX_LINKS:
        raise GurdyError('%d links: pybullet takes at most %d in one model (its state requests '
                         'fail for a larger body)' % (len(model.links), PYBULLET_MAX_LINKS))
    resolver = resolver or _DEFAULT_RESOLVER
    params = sim_params()['massless_link']
    warnings = []
    gazebo = parse_gazebo_tags(model, model_name or model.name, robot_namespace)
    interfaces = _transmissions(model, warnings)

    joints, dynamics = [], {}
    for joint in model.joints.values():
        if joint.type in ('floating', 'planar'):
            warnings.append("%s joint '%s' is not supported by pybullet (treated as fixed)"
                            % (joint.type, joint.name))
            continue
        if joint.type == 'fixed':
            continue
        joints.append(_joint_data(joint, interfaces.get(joint.name)))
        if joint.dynamics is not None:  # else joints.default_friction_share (config/sim.yaml)
            dynamics[joint.name] = (joint.dynamics.damping, joint.dynamics.friction)

    urdf_mass, massless = 0.0, []
    elements = {e.get('name'): e for e in robot.findall('link')}
    for link in model.links.values():
        if link.inertial is not None and link.inertial.mass > 0:
            urdf_mass += link.inertial.mass
            continue
        massless.append(link.name)
        urdf_edit.set_inertial(elements[link.name], params['mass'], params['inertia'])
        parent = model.parent_joint(link.name)
        if parent is not None and parent.type != 'fixed':
            warnings.append("link '%s' has no mass and a moving joint: Gazebo drops such a "
                            "link, here it gets %g kg" % (link.name, params['mass']))

    owners = {mesh: "link '%s' <%s>" % (link.get('name'), part.tag)
              for link in robot.findall('link') for part in link
              if part.tag in ('visual', 'collision') for mesh in part.iter('mesh')}
    for mesh in robot.iter('mesh'):
        uri = mesh.get('filename')
        if uri:
            path = resolver.resolve(uri)
            if not os.path.isfile(path):    # pybullet would only say "Cannot load URDF file."
                raise GurdyError('%s: mesh file not found: %s%s' % (
                    owners.get(mesh, 'a <mesh>'), uri, '' if path == uri else ' (%s)' % path))
            try:                            # pybullet would load it and give the link nothing
                check_mesh(path)
            except GurdyError as exc:
                raise GurdyError('%s: %s' % (owners.get(mesh, 'a <mesh>'), exc)) from None
            mesh.set('filename', path)
    for element in list(robot):     # <gazebo>, <transmission> and what nothing reads here
        if element.tag not in KEPT_ELEMENTS:
            robot.remove(element)

    return ParsedUrdf(
        name=model.name, xml=pybullet_lines(urdf_edit.to_text(robot)),
        joints=joints,
        gazebo=gazebo, links=list(model.links), root_link=model.root_link,
        parents={j.child: j.parent for j in model.joints.values()},
        joint_children={j.name: j.child for j in model.joints.values()},
        joint_dynamics=dynamics, urdf_mass=urdf_mass, massless_links=massless, model=model,
        warnings=warnings + gazebo.warnings)


# pybullet reads a URDF file in lines of at most this many characters and puts a line break
# after each piece (bullet3 BulletUrdfImporter::loadURDF: readLine into char destBuffer[8192]),
# so a longer line is cut wherever the piece ends: inside a name, a number or a tag ("fixe" +
# "d"), and a one-line URDF of ~150 links failed to load with "Cannot load URDF file.".
PYBULLET_LINE = 8191
_BETWEEN_TAGS = re.compile(r'>[ \t]*<')


def pybullet_lines(xml):
    """The serialised URDF with a line break between any two tags (ElementTree escapes every
    '>' in text and attributes, so each one ends a tag); GurdyError naming the element when one
    line is still longer than pybullet reads."""
    xml = _BETWEEN_TAGS.sub('>\n<', xml)
    if len(xml) <= PYBULLET_LINE:
        return xml
    for line in xml.split('\n'):
        if len(line) > PYBULLET_LINE:
            raise GurdyError('%s... is %d characters on one line: pybullet reads a URDF in lines '
                             'of at most %d (shorten its names or text)'
                             % (line[:60], len(line), PYBULLET_LINE))
    return xml


_WRITTEN_LOCK = threading.RLock()


@contextlib.contextmanager
def written(parsed: ParsedUrdf):
    """The prepared URDF as a temporary file (for pybullet.loadURDF), removed afterwards.

    Its name comes from its contents (one per process and text): pybullet keeps ~10 KiB per
    file name it has loaded, for good, so a fresh name per spawn grew the server by that much
    per spawn/delete cycle (bench/soak.py measures it). One load at a time holds the name."""
    digest = hashlib.sha1(parsed.xml.encode('utf-8')).hexdigest()[:16]
    path = os.path.join(tempfile.gettempdir(), 'gurdy_%d_%s_%s.urdf'
                        % (os.getpid(), parsed.name, digest))
    with _WRITTEN_LOCK:
        try:
            with open(path, 'w') as f:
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
