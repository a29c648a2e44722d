"""The Gazebo plugins this stand-in runs, read from a URDF's `<gazebo>` records (ROS-free).

* `libgazebo_ros_control.so` -> `ControlConfig` (robotNamespace default the model name,
  robotParam default robot_description, controlPeriod default the physics step);
* `libgazebo_ros_imu.so` (model plugin) -> `ImuConfig`; `libgazebo_ros_imu_sensor.so` inside
  `<sensor type="imu">` -> `ImuConfig(rep145=True)`;
* `libgazebo_ros_p3d.so` -> `P3dConfig`; `libgazebo_ros_camera.so` inside `<sensor type="camera">`
  is read by `sensors.camera.CameraModel.from_sensor` (this module only warns about its tags);
* `libgazebo_ros_bumper.so` inside `<sensor type="contact">` -> `BumperConfig`;
* `libgazebo_ros_force.so` -> `ForceConfig`, `libgazebo_ros_ft_sensor.so` -> `FtSensorConfig`,
  `libgazebo_ros_joint_state_publisher.so` -> `JointStatePublisherConfig`.

Namespaces (each plugin's Load in gazebo_plugins/src, noetic): a plugin's <robotNamespace>, else
its own default: '' (the global namespace) for the IMU, p3d, camera, bumper, force and ft
plugins, the model name for gazebo_ros_control, libgazebo_ros_imu_sensor.so and the joint state
publisher (`robot_namespace` holds the resolved one; spawn_model's -robot_namespace is given
to the plugins without one before they are read, gazebo_tags.py _add_robot_namespace). Each parser
takes a `description.urdf_records.Plugin` and a
`Warnings` list.
"""
import math
from dataclasses import dataclass, field
from typing import Dict, Optional, Tuple

from ..errors import GurdyError
from ..sensors.camera import CAMERA_PLUGIN

CONTROL_PLUGIN = 'libgazebo_ros_control.so'
IMU_PLUGIN = 'libgazebo_ros_imu.so'
IMU_SENSOR_PLUGIN = 'libgazebo_ros_imu_sensor.so'
P3D_PLUGIN = 'libgazebo_ros_p3d.so'
BUMPER_PLUGIN = 'libgazebo_ros_bumper.so'
FORCE_PLUGIN = 'libgazebo_ros_force.so'
FT_PLUGIN = 'libgazebo_ros_ft_sensor.so'
JSP_PLUGIN = 'libgazebo_ros_joint_state_publisher.so'
DEFAULT_ROBOT_SIM_TYPE = 'gazebo_ros_control/DefaultRobotHWSim'
CAMERA_TAGS = ('robotNamespace', 'cameraName', 'imageTopicName', 'cameraInfoTopicName',
               'frameName', 'updateRate', 'hackBaseline', 'distortionK1', 'distortionK2',
               'distortionK3', 'distortionT1', 'distortionT2', 'alwaysOn', 'Cx', 'Cy',
               'focalLength')


@dataclass
class ControlConfig:
    """libgazebo_ros_control.so: where the controller manager lives and how often it runs."""
    name: str
    robot_namespace: str
    robot_param: str = 'robot_description'
    control_period: Optional[float] = None   # None = the physics step
    robot_sim_type: str = DEFAULT_ROBOT_SIM_TYPE
    extra: Dict[str, str] = field(default_factory=dict)


@dataclass
class ImuConfig:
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
class BumperConfig:
    """<sensor type="contact"> with libgazebo_ros_bumper.so: gazebo_msgs/ContactsState of the
    sensor's <contact><collision> on <ns>/<bumperTopicName> at the sensor's <update_rate>."""
    name: str
    link: str                                  # the <gazebo reference> link
    collision: str                             # <contact><collision> as written
    robot_namespace: str = ''
    topic_name: str = 'bumper_states'
    frame_name: str = 'world'
    update_rate: float = 0.0                   # the <sensor>'s <update_rate>; 0 = every step


@dataclass
class ForceConfig:
    """libgazebo_ros_force.so: the geometry_msgs/Wrench last received on <ns>/<topicName> is
    applied to <bodyName> at its centre of mass every step, in the world frame."""
    name: str
    body_name: str
    topic_name: str
    robot_namespace: str = ''


@dataclass
class FtSensorConfig:
    """libgazebo_ros_ft_sensor.so: geometry_msgs/WrenchStamped of the wrench joint <jointName>
    transmits to its child link, on <ns>/<topicName> at <updateRate>."""
    name: str
    joint_name: str
    topic_name: str
    robot_namespace: str = ''
    update_rate: float = 0.0
    gaussian_noise: float = 0.0


@dataclass
class JointStatePublisherConfig:
    """libgazebo_ros_joint_state_publisher.so: sensor_msgs/JointState (names, positions) of
    <jointName> (comma separated) on <ns>/joint_states at <updateRate> (default 100 Hz)."""
    name: str
    joint_names: Tuple[str, ...]
    robot_namespace: str
    update_rate: float = 100.0


@dataclass
class P3dConfig:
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


class Warnings:
    """Ordered, de-duplicated warning messages (one per kind of tag)."""

    def __init__(self):
        self._seen = {}

    def add(self, message):
        self._seen.setdefault(message, None)

    def list(self):
        return list(self._seen)


# ---------------------------------------------------------------------------------- value parsers
def number(text, what):
    try:
        value = float(text.strip())
    except (AttributeError, ValueError):
        raise GurdyError('%s: expected a number, got %r' % (what, text)) from None
    if math.isnan(value):
        raise GurdyError('%s: expected a number, got %r' % (what, text))
    return value


def vec3(text, what):
    parts = (text or '').split()
    if len(parts) != 3:
        raise GurdyError('%s: expected 3 numbers, got %r' % (what, text))
    return tuple(number(p, what) for p in parts)


def boolean(text, what):
    value = (text or '').strip().lower()
    if value in ('true', '1'):
        return True
    if value in ('false', '0'):
        return False
    raise GurdyError('%s: expected true/false, got %r' % (what, text))


NESTED = object()   # the value of a tag that has child elements


def children(leaves, warnings, where):
    """tag -> text of an element's children, from its (path, text) leaves; a tag with child
    elements maps to NESTED; a repeated tag keeps the first (as sdformat's Get<>()), with a
    warning only when the repeats differ (the same value twice changes nothing)."""
    values = {}
    for path, text in leaves:
        tag, _, rest = path.partition('/')
        if rest:
            values.setdefault(tag, NESTED)
            continue
        if tag in values:
            if values[tag] is NESTED or values[tag].strip() != (text or '').strip():
                warnings.add('%s: <%s> given more than once with different values (the first '
                             'is used, as sdformat)' % (where, tag))
            continue
        values[tag] = text
    return values


def plugin_values(plugin, warnings):
    return children(plugin.params, warnings, '<plugin filename="%s">' % plugin.filename)


# Tags taken without a warning though they change nothing: <alwaysOn> (a <sensor> tag robot
# files copy into model plugins, which are always on, here and in Gazebo).
SILENT_TAGS = ('alwaysOn',)


def warn_unknown(values, known, warnings, filename):
    """Warn about every tag of `values` not in `known` (one line each: upstream ignores them
    too)."""
    for tag in values:
        if tag not in known and tag not in SILENT_TAGS:
            warnings.add('%s: <%s> is not read by this plugin (Gazebo ignores it too)'
                         % (filename, tag))


def first_of(v, *tags):
    """The first given of `tags` (spellings of one value) in v, else None."""
    for tag in tags:
        if tag in v:
            return tag
    return None


def rate_value(v, tag, filename, default=0.0):
    """A rate tag (Hz, >= 0; any value is taken, timing.py)."""
    if tag not in v:
        return default
    rate = number(v[tag], '%s <%s>' % (filename, tag))
    if rate < 0:
        raise GurdyError('%s <%s> must be >= 0, got %r' % (filename, tag, v[tag]))
    return rate


def noise_value(v, tag, filename):
    if tag not in v:
        return 0.0
    sigma = number(v[tag], '%s <%s>' % (filename, tag))
    if sigma < 0:
        raise GurdyError('%s <%s> must be >= 0, got %r' % (filename, tag, v[tag]))
    return sigma


# -------------------------------------------------------------------------------------- plugins
def parse_control(plugin, model_name, warnings):
    f = CONTROL_PLUGIN
    v = plugin_values(plugin, warnings)
    warn_unknown(v, ('robotNamespace', 'robotParam', 'controlPeriod', 'robotSimType',
                     'eStopTopic'), warnings, f)
    period = None
    if 'controlPeriod' in v:
        # gazebo_ros_control_plugin.cpp: any period, `sim_period >= control_period_` each step
        period = number(v['controlPeriod'], f + ' <controlPeriod>')
        if period < 0:
            raise GurdyError('%s <controlPeriod> must be >= 0, got %r' % (f, v['controlPeriod']))
    sim_type = v.get('robotSimType') or DEFAULT_ROBOT_SIM_TYPE
    if sim_type != DEFAULT_ROBOT_SIM_TYPE:
        warnings.add('%s: <robotSimType> %s is not available (%s is used)'
                     % (f, sim_type, DEFAULT_ROBOT_SIM_TYPE))
    extra = {}
    if 'eStopTopic' in v:
        extra['eStopTopic'] = v['eStopTopic']
        warnings.add('%s: <eStopTopic> is recorded but not implemented' % f)
    return ControlConfig(name=plugin.name, robot_namespace=v.get('robotNamespace') or model_name,
                         robot_param=v.get('robotParam') or 'robot_description',
                         control_period=period, robot_sim_type=sim_type, extra=extra)


def parse_imu(plugin, warnings, body_name=None, model_name=''):
    """libgazebo_ros_imu.so, or (body_name = the sensor's link) libgazebo_ros_imu_sensor.so.
    <xyzOffsets> / <rpyOffsets> are read as <xyzOffset> / <rpyOffset> (the spelling the course
    and many robot files use; the first given counts)."""
    filename = plugin.filename
    v = plugin_values(plugin, warnings)
    rep145 = filename == IMU_SENSOR_PLUGIN
    known = ('robotNamespace', 'topicName', 'serviceName', 'bodyName', 'frameName',
             'gaussianNoise', 'xyzOffset', 'rpyOffset', 'xyzOffsets', 'rpyOffsets', 'updateRate')
    if rep145:
        known = ('robotNamespace', 'topicName', 'frameName', 'gaussianNoise', 'xyzOffset',
                 'rpyOffset', 'xyzOffsets', 'rpyOffsets', 'updateRateHZ',
                 'initialOrientationAsReference')
    warn_unknown(v, known, warnings, filename)
    body = body_name if rep145 else v.get('bodyName')
    if not body:
        raise GurdyError('%s plugin %r: <bodyName> is required' % (filename, plugin.name))
    # gazebo_ros_imu_sensor.cpp: <updateRateHZ> defaults to 1 Hz; gazebo_ros_imu.cpp: 0
    rate = rate_value(v, 'updateRateHZ', filename, 1.0) if rep145 else \
        rate_value(v, 'updateRate', filename)
    if rep145 and 'initialOrientationAsReference' in v:
        warnings.add('%s: <initialOrientationAsReference> is ignored (orientation is in the '
                     'world frame)' % filename)
    xyz, rpy = first_of(v, 'xyzOffset', 'xyzOffsets'), first_of(v, 'rpyOffset', 'rpyOffsets')
    # namespace: gazebo_ros_imu.cpp '' (global), gazebo_ros_imu_sensor.cpp the model name
    ns = v.get('robotNamespace', model_name if rep145 else '')
    return ImuConfig(
        name=plugin.name, body_name=body, rep145=rep145, robot_namespace=ns,
        topic_name=v.get('topicName', '/default_imu' if not rep145 else 'imu_data'),
        service_name=v.get('serviceName', '/default_imu'),
        frame_name=v.get('frameName', ''),
        gaussian_noise=noise_value(v, 'gaussianNoise', filename),
        xyz_offset=vec3(v[xyz], '%s <%s>' % (filename, xyz)) if xyz else (0.0, 0.0, 0.0),
        rpy_offset=vec3(v[rpy], '%s <%s>' % (filename, rpy)) if rpy else (0.0, 0.0, 0.0),
        update_rate=rate)


def parse_p3d(plugin, warnings):
    f = P3D_PLUGIN
    v = plugin_values(plugin, warnings)
    warn_unknown(v, ('robotNamespace', 'bodyName', 'topicName', 'frameName', 'updateRate',
                     'gaussianNoise', 'xyzOffsets', 'rpyOffsets'), warnings, f)
    if not v.get('bodyName'):
        raise GurdyError('%s plugin %r: <bodyName> is required' % (f, plugin.name))
    return P3dConfig(
        name=plugin.name, body_name=v['bodyName'],
        robot_namespace=v.get('robotNamespace', ''), topic_name=v.get('topicName', ''),
        frame_name=v.get('frameName', 'world'),
        update_rate=rate_value(v, 'updateRate', f),
        gaussian_noise=noise_value(v, 'gaussianNoise', f),
        xyz_offset=vec3(v['xyzOffsets'], f + ' <xyzOffsets>') if 'xyzOffsets' in v
        else (0.0, 0.0, 0.0),
        rpy_offset=vec3(v['rpyOffsets'], f + ' <rpyOffsets>') if 'rpyOffsets' in v
        else (0.0, 0.0, 0.0))


def check_camera_plugin(plugin, warnings):
    """Warn about the camera plugin's tags this stand-in does not read."""
    warn_unknown(plugin_values(plugin, warnings), CAMERA_TAGS, warnings, CAMERA_PLUGIN)


def parse_bumper(sensor, link, warnings):
    """<sensor type="contact"> (its <update_rate>, <contact><collision>) with
    libgazebo_ros_bumper.so (gazebo_ros_bumper.cpp: robotNamespace '', bumperTopicName
    bumper_states, frameName world)."""
    f = BUMPER_PLUGIN
    plugin = sensor.plugins[0]
    v = plugin_values(plugin, warnings)
    warn_unknown(v, ('robotNamespace', 'bumperTopicName', 'frameName', 'updateRate'), warnings, f)
    if 'updateRate' in v:
        warnings.add('%s: <updateRate> is not read by this plugin (the <sensor>\'s '
                     '<update_rate> sets the rate, as in Gazebo)' % f)
    collision = sensor.get('contact/collision')
    if not collision:
        raise GurdyError('contact sensor %s: <contact><collision> is required' % sensor.name)
    if (v.get('frameName') or 'world') not in ('world', '/world'):
        warnings.add('%s: <frameName> %s: positions and normals are given in the world frame '
                     '(gazebo_ros_bumper.cpp too; only the header frame_id is set)'
                     % (f, v['frameName']))
    rate = sensor.get('update_rate')
    return BumperConfig(name=sensor.name, link=link, collision=collision.strip(),
                        robot_namespace=v.get('robotNamespace', ''),
                        topic_name=v.get('bumperTopicName') or 'bumper_states',
                        frame_name=v.get('frameName') or 'world',
                        update_rate=rate_value({'update_rate': rate}, 'update_rate',
                                               'contact sensor ' + sensor.name)
                        if rate is not None else 0.0)


def parse_force(plugin, warnings):
    """libgazebo_ros_force.cpp (noetic): <bodyName>, <topicName> required, robotNamespace ''."""
    f = FORCE_PLUGIN
    v = plugin_values(plugin, warnings)
    warn_unknown(v, ('robotNamespace', 'bodyName', 'topicName'), warnings, f)
    for tag in ('bodyName', 'topicName'):
        if not v.get(tag):
            raise GurdyError('%s plugin %r: <%s> is required' % (f, plugin.name, tag))
    return ForceConfig(plugin.name, v['bodyName'], v['topicName'], v.get('robotNamespace', ''))


def parse_ft_sensor(plugin, warnings):
    """gazebo_ros_ft_sensor.cpp (noetic): <jointName>, <topicName> required, <updateRate> 0 =
    every step, <gaussianNoise>, robotNamespace ''."""
    f = FT_PLUGIN
    v = plugin_values(plugin, warnings)
    warn_unknown(v, ('robotNamespace', 'jointName', 'topicName', 'updateRate', 'gaussianNoise'),
                 warnings, f)
    for tag in ('jointName', 'topicName'):
        if not v.get(tag):
            raise GurdyError('%s plugin %r: <%s> is required' % (f, plugin.name, tag))
    return FtSensorConfig(plugin.name, v['jointName'], v['topicName'],
                          v.get('robotNamespace', ''), rate_value(v, 'updateRate', f),
                          noise_value(v, 'gaussianNoise', f))


def parse_joint_state_publisher(plugin, model_name, warnings):
    """gazebo_ros_joint_state_publisher.cpp: <jointName> comma separated, <updateRate> default
    100 Hz, robotNamespace default (and when empty) the model name."""
    f = JSP_PLUGIN
    v = plugin_values(plugin, warnings)
    warn_unknown(v, ('robotNamespace', 'jointName', 'updateRate'), warnings, f)
    names = tuple(n for n in (v.get('jointName') or '').replace(' ', '').split(',') if n)
    if not names:
        raise GurdyError('%s plugin %r: <jointName> is required' % (f, plugin.name))
    return JointStatePublisherConfig(plugin.name, names,
                                     v.get('robotNamespace') or model_name,
                                     rate_value(v, 'updateRate', f, 100.0))


# What Gazebo would have done with the plugins robot files often carry that are not run here:
# the warning names the plugin and this.
NOT_RUN = {
    'libgazebo_ros_diff_drive.so': 'drive two wheel joints from geometry_msgs/Twist on cmd_vel',
    'libgazebo_ros_skid_steer_drive.so': 'drive four wheel joints from cmd_vel',
    'libgazebo_ros_planar_move.so': 'move the model in its plane from cmd_vel',
    'libgazebo_ros_laser.so': 'publish sensor_msgs/LaserScan from a ray sensor',
    'libgazebo_ros_gpu_laser.so': 'publish sensor_msgs/LaserScan from a gpu_ray sensor',
    'libgazebo_ros_openni_kinect.so': 'publish depth images and point clouds',
    'libgazebo_ros_depth_camera.so': 'publish depth images and point clouds',
    'libgazebo_ros_multicamera.so': 'publish the images of several cameras',
    'libgazebo_ros_gps.so': 'publish sensor_msgs/NavSatFix',
    'libgazebo_ros_range.so': 'publish sensor_msgs/Range from a ray sensor',
    'libgazebo_ros_f3d.so': 'publish the external wrench on a body',
    'libgazebo_ros_mimic_joint.so': 'make a joint follow another',
    'libgazebo_ros_template.so': 'nothing (a template)',
}


def not_run_warning(filename):
    """One line naming an unsupported plugin and what Gazebo would have done with it."""
    what = NOT_RUN.get(filename, 'load it and run its own code')
    return 'plugin %s is not run here (ignored); Gazebo would %s' % (filename, what)
