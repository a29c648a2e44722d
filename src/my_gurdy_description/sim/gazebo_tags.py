"""What the simulator takes from a URDF's `<gazebo>` extensions, as Gazebo classic reads them
(ROS-free, pybullet-free). The input is the description's Model (description/urdf_model.py is the
one URDF reader); this module interprets its `<gazebo>` records:

* `<gazebo reference="link">` surface and link tags -> `LinkTags` (mu1, mu2, kp, kd, minDepth,
  maxVel, fdir1, selfCollide, material, ...); `<gazebo reference="joint">` -> `JointTags`
  (implicitSpringDamper / cfmDamping, springStiffness, springReference: applied by
  sim/joint_dynamics.py) and, every tag as written, `joint_tags`.
* model-level plugins -> sim/gazebo_plugins.py (ros_control, IMU, p3d, force, ft_sensor, joint
  state publisher); sensors in `<gazebo reference>`: `<sensor type="camera">` ->
  `sensors.camera.CameraModel`, `<sensor type="imu">` with libgazebo_ros_imu_sensor.so -> an IMU
  plugin, `<sensor type="contact">` with libgazebo_ros_bumper.so -> a bumper plugin.

Everything else is kept in `other_plugins` / `extra` and reported in `warnings` (one message per
kind of tag), never silently dropped.
"""
import dataclasses
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Tuple

from ..errors import GurdyError
from ..sensors.camera import CameraModel
from .gazebo_plugins import (BUMPER_PLUGIN, CAMERA_PLUGIN, CONTROL_PLUGIN, FORCE_PLUGIN,
                             FT_PLUGIN, IMU_PLUGIN, IMU_SENSOR_PLUGIN, JSP_PLUGIN, NESTED,
                             P3D_PLUGIN, BumperConfig, ControlConfig, ForceConfig,
                             FtSensorConfig, ImuConfig, JointStatePublisherConfig, P3dConfig,
                             Warnings, boolean, check_camera_plugin, children, not_run_warning,
                             number, parse_bumper, parse_control, parse_force, parse_ft_sensor,
                             parse_imu, parse_joint_state_publisher, parse_p3d, vec3)


@dataclass
class LinkTags:
    """Gazebo tags of one link. None = not given (Gazebo's default applies)."""
    mu1: Optional[float] = None
    mu2: Optional[float] = None
    kp: Optional[float] = None
    kd: Optional[float] = None
    min_depth: Optional[float] = None
    max_vel: Optional[float] = None
    fdir1: Optional[Tuple[float, float, float]] = None
    self_collide: Optional[bool] = None
    gravity: Optional[bool] = None        # <gravity> / <turnGravityOff> (inverted)
    material: Optional[str] = None
    max_contacts: Optional[int] = None
    extra: Dict[str, str] = field(default_factory=dict)   # recorded, not applied


@dataclass
class JointTags:
    """Gazebo tags of one joint that the physics applies (sim/joint_dynamics.py). sdformat's
    parser_urdf.cc turns them into the SDF joint's <physics><ode><implicit_spring_damper> (from
    <implicitSpringDamper>, or the deprecated <cfmDamping>) and <axis><dynamics>
    <spring_stiffness> / <spring_reference>. None = not given (false, 0, 0)."""
    implicit_spring_damper: Optional[bool] = None
    spring_stiffness: Optional[float] = None
    spring_reference: Optional[float] = None


@dataclass
class GazeboTags:
    """All `<gazebo>` content of one URDF, plus the warnings about what is not supported."""
    links: Dict[str, LinkTags] = field(default_factory=dict)
    joint_tags: Dict[str, Dict[str, str]] = field(default_factory=dict)
    joints: Dict[str, JointTags] = field(default_factory=dict)
    control: Optional[ControlConfig] = None
    imus: List[ImuConfig] = field(default_factory=list)
    p3ds: List[P3dConfig] = field(default_factory=list)
    cameras: List[CameraModel] = field(default_factory=list)
    bumpers: List[BumperConfig] = field(default_factory=list)
    forces: List[ForceConfig] = field(default_factory=list)
    ft_sensors: List[FtSensorConfig] = field(default_factory=list)
    joint_state_publishers: List[JointStatePublisherConfig] = field(default_factory=list)
    other_plugins: List[Tuple[str, str, Dict[str, str]]] = field(default_factory=list)
    model_tags: Dict[str, str] = field(default_factory=dict)
    warnings: List[str] = field(default_factory=list)

    def link(self, name) -> LinkTags:
        """The tags of link `name` (an empty record when it has none)."""
        return self.links.get(name) or LinkTags()

    def joint(self, name) -> JointTags:
        """The applied tags of joint `name` (an empty record when it has none)."""
        return self.joints.get(name) or JointTags()


# ------------------------------------------------------------------------------ link / joint tags
_LINK_FLOATS = {'mu1': 'mu1', 'mu2': 'mu2', 'kp': 'kp', 'kd': 'kd', 'minDepth': 'min_depth',
                'maxVel': 'max_vel'}
_JOINT_ONLY = 'a joint tag (sdformat applies it in <gazebo reference="joint"> only)'
# Recorded but with no pybullet equivalent: the reason goes into the warning.
_LINK_IGNORED = {
    'minDepth': 'no pybullet equivalent (contact correction starts at zero depth)',
    'maxVel': 'no pybullet equivalent (contact correction velocity is not capped per surface)',
    'fdir1': 'pybullet friction is isotropic',
    'maxContacts': 'pybullet keeps its own contact manifold (up to 4 points per pair)',
    'laserRetro': 'no ray sensors here',
    'dampingFactor': 'not applied',
    'kinematic': 'not applied',
    'provideFeedback': 'not applied',
    'implicitSpringDamper': _JOINT_ONLY, 'cfmDamping': _JOINT_ONLY,
    'springStiffness': _JOINT_ONLY, 'springReference': _JOINT_ONLY,
    'stopCfm': 'not applied', 'stopErp': 'not applied', 'fudgeFactor': 'not applied',
}


def _parse_link(tags, values, warnings, ref):
    for tag, value in values.items():
        where = '<gazebo reference="%s"><%s>' % (ref, tag)
        if tag in _LINK_FLOATS:
            setattr(tags, _LINK_FLOATS[tag], number(value, where))
        elif tag == 'fdir1':
            tags.fdir1 = vec3(value, where)
        elif tag == 'selfCollide':
            tags.self_collide = boolean(value, where)
        elif tag == 'gravity':
            tags.gravity = boolean(value, where)
        elif tag == 'turnGravityOff':
            tags.gravity = not boolean(value, where)
        elif tag == 'material':
            tags.material = None if value is NESTED else value
            if tags.material is None:
                warnings.add('<gazebo reference><material> with child elements is ignored '
                             '(the URDF <visual> colour is used)')
        elif tag == 'maxContacts':
            tags.max_contacts = int(number(value, where))
        else:
            tags.extra[tag] = '<%s>' % tag if value is NESTED else value
        if tag in _LINK_IGNORED:
            warnings.add('<gazebo reference><%s> is recorded but not applied: %s'
                         % (tag, _LINK_IGNORED[tag]))
        elif tag in tags.extra:
            warnings.add('<gazebo reference><%s> is not supported (ignored)' % tag)


def _parse_joint(tags, values, warnings, ref):
    for tag, value in values.items():
        where = '<gazebo reference="%s"><%s>' % (ref, tag)
        if tag in ('implicitSpringDamper', 'cfmDamping') and value is not NESTED:
            # sdformat (parser_urdf.cc): cfmDamping is the deprecated name of
            # implicitSpringDamper; "true", "yes" or "1" is true, any other text false
            tags.implicit_spring_damper = value.strip().lower() in ('true', 'yes', '1')
            if tag == 'cfmDamping':
                warnings.add('<gazebo reference="joint"><cfmDamping> is deprecated: use '
                             '<implicitSpringDamper> (applied the same)')
        elif tag == 'springStiffness' and value is not NESTED:
            tags.spring_stiffness = number(value, where)
            if tags.spring_stiffness < 0:
                raise GurdyError('%s: must be >= 0, got %g' % (where, tags.spring_stiffness))
        elif tag == 'springReference' and value is not NESTED:
            tags.spring_reference = number(value, where)
        else:
            warnings.add('<gazebo reference="joint"><%s> is recorded but not applied' % tag)


def _parse_sensor(sensor, link, tags, warnings, model_name):
    filename = sensor.plugins[0].filename if sensor.plugins else ''
    if sensor.type == 'camera' and filename in ('', CAMERA_PLUGIN):
        if sensor.plugins:
            check_camera_plugin(sensor.plugins[0], warnings)
        tags.cameras.append(CameraModel.from_sensor(sensor, link))
    elif sensor.type == 'imu' and filename == IMU_SENSOR_PLUGIN:
        tags.imus.append(parse_imu(sensor.plugins[0], warnings, body_name=link,
                                   model_name=model_name))
    elif sensor.type == 'contact' and filename == BUMPER_PLUGIN:
        tags.bumpers.append(parse_bumper(sensor, link, warnings))
    elif filename:
        tags.other_plugins.append((sensor.name, filename, {}))
        warnings.add('<sensor type="%s">: %s' % (sensor.type, not_run_warning(filename)))
    else:
        tags.other_plugins.append((sensor.name, filename or 'sensor:' + sensor.type, {}))
        warnings.add('<sensor type="%s"> (%s) is not supported (ignored)'
                     % (sensor.type, filename or 'no plugin'))


def _parse_reference(g, model, tags, warnings, model_name):
    ref = g.reference
    values = children(g.properties, warnings, '<gazebo reference="%s">' % ref)
    if g.plugins:
        values.setdefault('plugin', NESTED)
    if ref in model.links:
        _parse_link(tags.links.setdefault(ref, LinkTags()), values, warnings, ref)
        for sensor in g.sensors:
            _parse_sensor(sensor, ref, tags, warnings, model_name)
    elif ref in model.joints:
        tags.joint_tags.setdefault(ref, {}).update(
            {k: v for k, v in values.items() if v is not NESTED})
        _parse_joint(tags.joints.setdefault(ref, JointTags()), values, warnings, ref)
    else:
        warnings.add('<gazebo reference="%s">: no link or joint of that name (ignored)' % ref)


def _parse_model_level(g, model_name, tags, warnings):
    for path, text in g.properties:
        tag, _, rest = path.partition('/')
        tags.model_tags.setdefault(tag, '' if rest else text)
        warnings.add('<gazebo><%s> is not supported (ignored)' % tag)
    for _ in g.sensors:
        tags.model_tags.setdefault('sensor', '')
        warnings.add('<gazebo><sensor> is not supported (ignored)')
    for plugin in g.plugins:
        if plugin.filename == CONTROL_PLUGIN:
            if tags.control is not None:
                warnings.add('%s given more than once (the first is used)' % plugin.filename)
            else:
                tags.control = parse_control(plugin, model_name, warnings)
        elif plugin.filename == IMU_PLUGIN:
            tags.imus.append(parse_imu(plugin, warnings))
        elif plugin.filename == P3D_PLUGIN:
            tags.p3ds.append(parse_p3d(plugin, warnings))
        elif plugin.filename == FORCE_PLUGIN:
            tags.forces.append(parse_force(plugin, warnings))
        elif plugin.filename == FT_PLUGIN:
            tags.ft_sensors.append(parse_ft_sensor(plugin, warnings))
        elif plugin.filename == JSP_PLUGIN:
            tags.joint_state_publishers.append(
                parse_joint_state_publisher(plugin, model_name, warnings))
        else:
            values = {}
            for path, text in plugin.params:
                tag, _, rest = path.partition('/')
                values[tag] = '' if rest else text
            tags.other_plugins.append((plugin.name, plugin.filename, values))
            warnings.add(not_run_warning(plugin.filename))


def _add_robot_namespace(elements, namespace):
    """spawn_model -robot_namespace as gazebo_ros_api_plugin.cpp's walkChildAddRobotNamespace
    does it: every <plugin> (model level and inside sensors) that has no <robotNamespace> of its
    own gets one with the spawn's namespace; a plugin's own is kept."""
    def add(plugin):
        if any(path == 'robotNamespace' for path, _ in plugin.params):
            return plugin
        return dataclasses.replace(plugin, params=plugin.params + (('robotNamespace', namespace),))
    return [dataclasses.replace(
        g, plugins=tuple(add(p) for p in g.plugins),
        sensors=tuple(dataclasses.replace(s, plugins=tuple(add(p) for p in s.plugins))
                      for s in g.sensors)) for g in elements]


def parse_gazebo_tags(model, model_name, robot_namespace=None) -> GazeboTags:
    """Interpret every `<gazebo>` record of a description Model.

    `robot_namespace` (spawn_model's -robot_namespace; None or '' = none) is given to every
    plugin without a `<robotNamespace>` of its own, as Gazebo does (_add_robot_namespace).
    """
    tags = GazeboTags()
    warnings = Warnings()
    elements = _add_robot_namespace(model.gazebo, robot_namespace) if robot_namespace \
        else model.gazebo
    for g in elements:
        if g.reference is not None:
            _parse_reference(g, model, tags, warnings, model_name)
        else:
            _parse_model_level(g, model_name, tags, warnings)
    tags.warnings = warnings.list()
    return tags
