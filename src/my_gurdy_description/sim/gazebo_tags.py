"""The `<gazebo>` extensions of a URDF, parsed into plain records (ROS-free, pybullet-free).

What Gazebo classic reads, and what this stand-in does with it:

* `<gazebo reference="link">` surface and link tags -> `LinkTags` (mu1, mu2, kp, kd, minDepth,
  maxVel, fdir1, selfCollide, material, ...); `<gazebo reference="joint">` -> `joint_tags`.
* `<gazebo><plugin filename="libgazebo_ros_control.so">` -> `ControlPlugin` (robotNamespace
  default the model name, robotParam default robot_description, controlPeriod default the physics
  step).
* `libgazebo_ros_imu.so` (model plugin) -> `ImuPlugin`; `libgazebo_ros_imu_sensor.so` inside
  `<sensor type="imu">` -> `ImuPlugin(rep145=True)`.
* `libgazebo_ros_p3d.so` -> `P3dPlugin`; `libgazebo_ros_camera.so` inside `<sensor type="camera">`
  -> `sensors.camera.CameraModel` (rendered by the simulator's camera plugin).

Everything else is kept in `other_plugins` / `extra` and reported in `warnings` (one message per
kind of tag), never silently dropped.
"""
import math
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Tuple

from ..errors import GurdyError
from ..sensors.camera import DISTORTION_TAGS, CameraModel

CONTROL_PLUGIN = 'libgazebo_ros_control.so'
IMU_PLUGIN = 'libgazebo_ros_imu.so'
IMU_SENSOR_PLUGIN = 'libgazebo_ros_imu_sensor.so'
P3D_PLUGIN = 'libgazebo_ros_p3d.so'
CAMERA_PLUGIN = 'libgazebo_ros_camera.so'
DEFAULT_ROBOT_SIM_TYPE = 'gazebo_ros_control/DefaultRobotHWSim'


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
class ControlPlugin:
    """libgazebo_ros_control.so: where the controller manager lives and how often it runs."""
    name: str
    robot_namespace: str
    robot_param: str = 'robot_description'
    control_period: Optional[float] = None   # None = the physics step
    robot_sim_type: str = DEFAULT_ROBOT_SIM_TYPE
    extra: Dict[str, str] = field(default_factory=dict)


@dataclass
class ImuPlugin:
    """libgazebo_ros_imu.so (GazeboRosIMU) or, with rep145, libgazebo_ros_imu_sensor.so."""
    name: str
    body_name: str
    robot_namespace: str = ''
    topic_name: str = '/default_imu'
    service_name: str = '/default_imu'
    frame_name: str = ''                       # default: body_name
    gaussian_noise: float = 0.0
    xyz_offset: Tuple[float, float, float] = (0.0, 0.0, 0.0)
    rpy_offset: Tuple[float, float, float] = (0.0, 0.0, 0.0)
    update_rate: float = 0.0                   # Hz; 0 = every physics step
    rep145: bool = False

    def __post_init__(self):
        if not self.frame_name:
            self.frame_name = self.body_name


@dataclass
class P3dPlugin:
    """libgazebo_ros_p3d.so: ground-truth odometry of a body (nav_msgs/Odometry)."""
    name: str
    body_name: str
    robot_namespace: str = ''
    topic_name: str = ''
    frame_name: str = 'world'
    update_rate: float = 0.0
    gaussian_noise: float = 0.0
    xyz_offset: Tuple[float, float, float] = (0.0, 0.0, 0.0)
    rpy_offset: Tuple[float, float, float] = (0.0, 0.0, 0.0)


@dataclass
class GazeboTags:
    """All `<gazebo>` content of one URDF, plus the warnings about what is not supported."""
    links: Dict[str, LinkTags] = field(default_factory=dict)
    joint_tags: Dict[str, Dict[str, str]] = field(default_factory=dict)
    control: Optional[ControlPlugin] = None
    imus: List[ImuPlugin] = field(default_factory=list)
    p3ds: List[P3dPlugin] = field(default_factory=list)
    cameras: List[CameraModel] = field(default_factory=list)
    other_plugins: List[Tuple[str, str, Dict[str, str]]] = field(default_factory=list)
    model_tags: Dict[str, str] = field(default_factory=dict)
    warnings: List[str] = field(default_factory=list)

    def link(self, name) -> LinkTags:
        """The tags of link `name` (an empty record when it has none)."""
        return self.links.get(name) or LinkTags()


class _Warnings:
    """Ordered, de-duplicated warning messages (one per kind of tag)."""

    def __init__(self):
        self._seen = {}

    def add(self, message):
        self._seen.setdefault(message, None)

    def list(self):
        return list(self._seen)


# ---------------------------------------------------------------------------------- value parsers
def _float(text, what):
    try:
        value = float(text.strip())
    except (AttributeError, ValueError):
        raise GurdyError('%s: expected a number, got %r' % (what, text)) from None
    if math.isnan(value):
        raise GurdyError('%s: expected a number, got %r' % (what, text))
    return value


def _vec3(text, what):
    parts = (text or '').split()
    if len(parts) != 3:
        raise GurdyError('%s: expected 3 numbers, got %r' % (what, text))
    return tuple(_float(p, what) for p in parts)


def _bool(text, what):
    value = (text or '').strip().lower()
    if value in ('true', '1'):
        return True
    if value in ('false', '0'):
        return False
    raise GurdyError('%s: expected true/false, got %r' % (what, text))


def _children(element, warnings, where):
    """Map tag -> text of an element's children; a repeated tag keeps the first (as sdformat's
    Get<>()), with a warning."""
    values = {}
    for child in element:
        if not isinstance(child.tag, str):      # comments, processing instructions
            continue
        if child.tag in values:
            warnings.add('%s: <%s> given more than once (the first is used, as sdformat)'
                         % (where, child.tag))
            continue
        values[child.tag] = (child.text or '').strip() if len(child) == 0 else child
    return values


# ------------------------------------------------------------------------------ link / joint tags
_LINK_FLOATS = {'mu1': 'mu1', 'mu2': 'mu2', 'kp': 'kp', 'kd': 'kd', 'minDepth': 'min_depth',
                'maxVel': 'max_vel'}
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
    'implicitSpringDamper': 'not applied',
    'stopCfm': 'not applied', 'stopErp': 'not applied', 'fudgeFactor': 'not applied',
    'cfmDamping': 'not applied', 'springStiffness': 'not applied',
    'springReference': 'not applied',
}


def _parse_link(tags, values, warnings, ref):
    for tag, value in values.items():
        where = '<gazebo reference="%s"><%s>' % (ref, tag)
        if tag in _LINK_FLOATS:
            setattr(tags, _LINK_FLOATS[tag], _float(value, where))
        elif tag == 'fdir1':
            tags.fdir1 = _vec3(value, where)
        elif tag == 'selfCollide':
            tags.self_collide = _bool(value, where)
        elif tag == 'gravity':
            tags.gravity = _bool(value, where)
        elif tag == 'turnGravityOff':
            tags.gravity = not _bool(value, where)
        elif tag == 'material':
            tags.material = value if isinstance(value, str) else None
            if tags.material is None:
                warnings.add('<gazebo reference><material> with child elements is ignored '
                             '(the URDF <visual> colour is used)')
        elif tag == 'maxContacts':
            tags.max_contacts = int(_float(value, where))
        elif tag == 'sensor':
            continue                            # handled by _parse_sensor
        else:
            tags.extra[tag] = value if isinstance(value, str) else '<%s>' % tag
        if tag in _LINK_IGNORED:
            warnings.add('<gazebo reference><%s> is recorded but not applied: %s'
                         % (tag, _LINK_IGNORED[tag]))
        elif tag in tags.extra:
            warnings.add('<gazebo reference><%s> is not supported (ignored)' % tag)


# -------------------------------------------------------------------------------------- plugins
def _plugin_values(plugin, warnings, filename):
    return _children(plugin, warnings, '<plugin filename="%s">' % filename)


def _take(values, known, warnings, filename):
    """Warn about every tag of `values` not in `known`."""
    for tag in values:
        if tag not in known:
            if tag == 'alwaysOn':
                warnings.add('%s: <alwaysOn> is ignored (upstream too)' % filename)
            elif tag == 'rpyOffsets' and filename == IMU_PLUGIN:
                warnings.add('%s: <rpyOffsets> is ignored (upstream reads <rpyOffset>)'
                             % filename)
            elif tag == 'xyzOffsets' and filename == IMU_PLUGIN:
                warnings.add('%s: <xyzOffsets> is ignored (upstream reads <xyzOffset>)'
                             % filename)
            else:
                warnings.add('%s: <%s> is not supported (ignored)' % (filename, tag))


def _parse_control(plugin, model_name, warnings):
    f = CONTROL_PLUGIN
    v = _plugin_values(plugin, warnings, f)
    _take(v, ('robotNamespace', 'robotParam', 'controlPeriod', 'robotSimType', 'eStopTopic'),
          warnings, f)
    period = None
    if 'controlPeriod' in v:
        period = _float(v['controlPeriod'], f + ' <controlPeriod>')
        if period <= 0:
            raise GurdyError('%s <controlPeriod> must be > 0, got %r' % (f, v['controlPeriod']))
    sim_type = v.get('robotSimType') or DEFAULT_ROBOT_SIM_TYPE
    if sim_type != DEFAULT_ROBOT_SIM_TYPE:
        warnings.add('%s: <robotSimType> %s is not available (%s is used)'
                     % (f, sim_type, DEFAULT_ROBOT_SIM_TYPE))
    extra = {}
    if 'eStopTopic' in v:
        extra['eStopTopic'] = v['eStopTopic']
        warnings.add('%s: <eStopTopic> is recorded but not implemented' % f)
    return ControlPlugin(name=plugin.get('name', ''),
                         robot_namespace=v.get('robotNamespace') or model_name,
                         robot_param=v.get('robotParam') or 'robot_description',
                         control_period=period, robot_sim_type=sim_type, extra=extra)


def _parse_imu(plugin, warnings, filename=IMU_PLUGIN, body_name=None):
    v = _plugin_values(plugin, warnings, filename)
    rep145 = filename == IMU_SENSOR_PLUGIN
    known = ('robotNamespace', 'topicName', 'serviceName', 'bodyName', 'frameName',
             'gaussianNoise', 'xyzOffset', 'rpyOffset', 'updateRate')
    if rep145:
        known = ('robotNamespace', 'topicName', 'frameName', 'gaussianNoise', 'xyzOffset',
                 'rpyOffset', 'updateRateHZ', 'initialOrientationAsReference')
    _take(v, known, warnings, filename)
    body = body_name if rep145 else v.get('bodyName')
    if not body:
        raise GurdyError('%s plugin %r: <bodyName> is required' % (filename, plugin.get('name')))
    rate_tag = 'updateRateHZ' if rep145 else 'updateRate'
    rate = _float(v[rate_tag], filename + ' <%s>' % rate_tag) if rate_tag in v else 0.0
    if rate < 0:
        raise GurdyError('%s <%s> must be >= 0, got %r' % (filename, rate_tag, v[rate_tag]))
    if rep145 and 'initialOrientationAsReference' in v:
        warnings.add('%s: <initialOrientationAsReference> is ignored (orientation is in the '
                     'world frame)' % filename)
    return ImuPlugin(
        name=plugin.get('name', ''), body_name=body, rep145=rep145,
        robot_namespace=v.get('robotNamespace', ''),
        topic_name=v.get('topicName', '/default_imu' if not rep145 else 'imu'),
        service_name=v.get('serviceName', '/default_imu'),
        frame_name=v.get('frameName', ''),
        gaussian_noise=_float(v['gaussianNoise'], filename + ' <gaussianNoise>')
        if 'gaussianNoise' in v else 0.0,
        xyz_offset=_vec3(v['xyzOffset'], filename + ' <xyzOffset>') if 'xyzOffset' in v
        else (0.0, 0.0, 0.0),
        rpy_offset=_vec3(v['rpyOffset'], filename + ' <rpyOffset>') if 'rpyOffset' in v
        else (0.0, 0.0, 0.0),
        update_rate=rate)


def _parse_p3d(plugin, warnings):
    f = P3D_PLUGIN
    v = _plugin_values(plugin, warnings, f)
    _take(v, ('robotNamespace', 'bodyName', 'topicName', 'frameName', 'updateRate',
              'gaussianNoise', 'xyzOffsets', 'rpyOffsets', 'alwaysOn'), warnings, f)
    if 'alwaysOn' in v:
        warnings.add('%s: <alwaysOn> is ignored (upstream too)' % f)
    if not v.get('bodyName'):
        raise GurdyError('%s plugin %r: <bodyName> is required' % (f, plugin.get('name')))
    return P3dPlugin(
        name=plugin.get('name', ''), body_name=v['bodyName'],
        robot_namespace=v.get('robotNamespace', ''), topic_name=v.get('topicName', ''),
        frame_name=v.get('frameName', 'world'),
        update_rate=_float(v['updateRate'], f + ' <updateRate>') if 'updateRate' in v else 0.0,
        gaussian_noise=_float(v['gaussianNoise'], f + ' <gaussianNoise>')
        if 'gaussianNoise' in v else 0.0,
        xyz_offset=_vec3(v['xyzOffsets'], f + ' <xyzOffsets>') if 'xyzOffsets' in v
        else (0.0, 0.0, 0.0),
        rpy_offset=_vec3(v['rpyOffsets'], f + ' <rpyOffsets>') if 'rpyOffsets' in v
        else (0.0, 0.0, 0.0))


def _text(element, path, default=None):
    node = element.find(path)
    return node.text.strip() if node is not None and node.text else default


def _parse_camera(sensor, link, warnings):
    where = '<sensor type="camera">'
    values = {'name': sensor.get('name', ''), 'link': link}
    rate = _text(sensor, 'update_rate')
    if rate is not None:
        values['update_rate'] = _float(rate, where + ' <update_rate>')
    for path, attr, conv in (('camera/horizontal_fov', 'horizontal_fov', float),
                             ('camera/image/width', 'width', int),
                             ('camera/image/height', 'height', int),
                             ('camera/image/format', 'format', str),
                             ('camera/clip/near', 'near', float),
                             ('camera/clip/far', 'far', float)):
        value = _text(sensor, path)
        if value is not None:
            try:
                values[attr] = conv(value)
            except ValueError:
                raise GurdyError('%s <%s>: bad value %r' % (where, path, value)) from None
    plugin = sensor.find('plugin')
    if plugin is not None:
        v = _plugin_values(plugin, warnings, CAMERA_PLUGIN)
        _take(v, ('robotNamespace', 'cameraName', 'imageTopicName', 'cameraInfoTopicName',
                  'frameName', 'updateRate', 'hackBaseline', 'distortionK1', 'distortionK2',
                  'distortionK3', 'distortionT1', 'distortionT2', 'alwaysOn'),
              warnings, CAMERA_PLUGIN)
        for tag, attr in (('robotNamespace', 'robot_namespace'), ('cameraName', 'camera_name'),
                          ('imageTopicName', 'image_topic_name'),
                          ('cameraInfoTopicName', 'camera_info_topic_name'),
                          ('frameName', 'frame_name')):
            if tag in v:
                values[attr] = v[tag]
        if 'updateRate' in v:
            values['plugin_update_rate'] = _float(v['updateRate'], CAMERA_PLUGIN + ' <updateRate>')
        if 'hackBaseline' in v:
            values['hack_baseline'] = _float(v['hackBaseline'], CAMERA_PLUGIN + ' <hackBaseline>')
        values['distortion'] = tuple(
            _float(v.get(tag, '0'), '%s <%s>' % (CAMERA_PLUGIN, tag))
            for tag in DISTORTION_TAGS)
    return CameraModel(**values)


def _parse_sensor(sensor, link, tags, warnings):
    kind = sensor.get('type', '')
    plugin = sensor.find('plugin')
    filename = plugin.get('filename', '') if plugin is not None else ''
    if kind == 'camera' and filename in ('', CAMERA_PLUGIN):
        tags.cameras.append(_parse_camera(sensor, link, warnings))
    elif kind == 'imu' and filename == IMU_SENSOR_PLUGIN:
        tags.imus.append(_parse_imu(plugin, warnings, IMU_SENSOR_PLUGIN, body_name=link))
    else:
        tags.other_plugins.append((sensor.get('name', ''), filename or 'sensor:' + kind, {}))
        warnings.add('<sensor type="%s"> (%s) is not supported (ignored)'
                     % (kind, filename or 'no plugin'))


def _apply_namespace(tags, namespace):
    """spawn_model -robot_namespace: gazebo_ros_api_plugin replaces every plugin's
    <robotNamespace> with it (walkChildAddRobotNamespace)."""
    if tags.control is not None:
        tags.control.robot_namespace = namespace
    for record in tags.imus + tags.p3ds:
        record.robot_namespace = namespace
    tags.cameras = [c.with_namespace(namespace) for c in tags.cameras]


def parse_gazebo_tags(robot, model_name, robot_namespace=None) -> GazeboTags:
    """Parse every `<gazebo>` child of the URDF's `<robot>` element (an lxml element).

    `robot_namespace` (spawn_model's -robot_namespace; None or '' = keep the URDF's) overrides
    every plugin's `<robotNamespace>`, as Gazebo does.
    """
    tags = GazeboTags()
    warnings = _Warnings()
    link_names = {e.get('name') for e in robot.findall('link')}
    joint_names = {e.get('name') for e in robot.findall('joint')}
    for gz in robot.findall('gazebo'):
        ref = gz.get('reference')
        if ref is not None:
            values = _children(gz, warnings, '<gazebo reference="%s">' % ref)
            if ref in link_names:
                _parse_link(tags.links.setdefault(ref, LinkTags()), values, warnings, ref)
                for sensor in gz.findall('sensor'):
                    _parse_sensor(sensor, ref, tags, warnings)
            elif ref in joint_names:
                tags.joint_tags.setdefault(ref, {}).update(
                    {k: v for k, v in values.items() if isinstance(v, str)})
                for tag in values:
                    warnings.add('<gazebo reference="joint"><%s> is recorded but not applied'
                                 % tag)
            else:
                warnings.add('<gazebo reference="%s">: no link or joint of that name (ignored)'
                             % ref)
            continue
        for child in gz:
            if not isinstance(child.tag, str):
                continue
            if child.tag != 'plugin':
                tags.model_tags[child.tag] = (child.text or '').strip()
                warnings.add('<gazebo><%s> is not supported (ignored)' % child.tag)
                continue
            filename = child.get('filename', '')
            if filename == CONTROL_PLUGIN:
                if tags.control is not None:
                    warnings.add('%s given more than once (the first is used)' % filename)
                else:
                    tags.control = _parse_control(child, model_name, warnings)
            elif filename == IMU_PLUGIN:
                tags.imus.append(_parse_imu(child, warnings))
            elif filename == P3D_PLUGIN:
                tags.p3ds.append(_parse_p3d(child, warnings))
            else:
                values = {c.tag: (c.text or '').strip() for c in child
                          if isinstance(c.tag, str)}
                tags.other_plugins.append((child.get('name', ''), filename, values))
                warnings.add('plugin %s is not supported (ignored)' % filename)
    if robot_namespace:
        _apply_namespace(tags, robot_namespace)
    tags.warnings = warnings.list()
    return tags
