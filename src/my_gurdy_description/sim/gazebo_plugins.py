"""The Gazebo plugins this stand-in runs, read from a URDF's `<gazebo>` records (ROS-free).

* `libgazebo_ros_control.so` -> `ControlPlugin` (robotNamespace default the model name,
  robotParam default robot_description, controlPeriod default the physics step);
* `libgazebo_ros_imu.so` (model plugin) -> `ImuPlugin`; `libgazebo_ros_imu_sensor.so` inside
  `<sensor type="imu">` -> `ImuPlugin(rep145=True)`;
* `libgazebo_ros_p3d.so` -> `P3dPlugin`; `libgazebo_ros_camera.so` inside `<sensor type="camera">`
  is read by `sensors.camera.CameraModel.from_sensor` (this module only warns about its tags).

Each parser takes a `description.urdf_records.Plugin` and a `Warnings` list.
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
DEFAULT_ROBOT_SIM_TYPE = 'gazebo_ros_control/DefaultRobotHWSim'
CAMERA_TAGS = ('robotNamespace', 'cameraName', 'imageTopicName', 'cameraInfoTopicName',
               'frameName', 'updateRate', 'hackBaseline', 'distortionK1', 'distortionK2',
               'distortionK3', 'distortionT1', 'distortionT2', 'alwaysOn', 'Cx', 'Cy',
               'focalLength')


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
    warning."""
    values = {}
    for path, text in leaves:
        tag, _, rest = path.partition('/')
        if rest:
            values.setdefault(tag, NESTED)
            continue
        if tag in values:
            warnings.add('%s: <%s> given more than once (the first is used, as sdformat)'
                         % (where, tag))
            continue
        values[tag] = text
    return values


def plugin_values(plugin, warnings):
    return children(plugin.params, warnings, '<plugin filename="%s">' % plugin.filename)


def warn_unknown(values, known, warnings, filename):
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


# -------------------------------------------------------------------------------------- plugins
def parse_control(plugin, model_name, warnings):
    f = CONTROL_PLUGIN
    v = plugin_values(plugin, warnings)
    warn_unknown(v, ('robotNamespace', 'robotParam', 'controlPeriod', 'robotSimType',
                     'eStopTopic'), warnings, f)
    period = None
    if 'controlPeriod' in v:
        period = number(v['controlPeriod'], f + ' <controlPeriod>')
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
    return ControlPlugin(name=plugin.name, robot_namespace=v.get('robotNamespace') or model_name,
                         robot_param=v.get('robotParam') or 'robot_description',
                         control_period=period, robot_sim_type=sim_type, extra=extra)


def parse_imu(plugin, warnings, body_name=None):
    """libgazebo_ros_imu.so, or (body_name = the sensor's link) libgazebo_ros_imu_sensor.so."""
    filename = plugin.filename
    v = plugin_values(plugin, warnings)
    rep145 = filename == IMU_SENSOR_PLUGIN
    known = ('robotNamespace', 'topicName', 'serviceName', 'bodyName', 'frameName',
             'gaussianNoise', 'xyzOffset', 'rpyOffset', 'updateRate')
    if rep145:
        known = ('robotNamespace', 'topicName', 'frameName', 'gaussianNoise', 'xyzOffset',
                 'rpyOffset', 'updateRateHZ', 'initialOrientationAsReference')
    warn_unknown(v, known, warnings, filename)
    body = body_name if rep145 else v.get('bodyName')
    if not body:
        raise GurdyError('%s plugin %r: <bodyName> is required' % (filename, plugin.name))
    rate_tag = 'updateRateHZ' if rep145 else 'updateRate'
    rate = number(v[rate_tag], filename + ' <%s>' % rate_tag) if rate_tag in v else 0.0
    if rate < 0:
        raise GurdyError('%s <%s> must be >= 0, got %r' % (filename, rate_tag, v[rate_tag]))
    if rep145 and 'initialOrientationAsReference' in v:
        warnings.add('%s: <initialOrientationAsReference> is ignored (orientation is in the '
                     'world frame)' % filename)
    return ImuPlugin(
        name=plugin.name, body_name=body, rep145=rep145,
        robot_namespace=v.get('robotNamespace', ''),
        topic_name=v.get('topicName', '/default_imu' if not rep145 else 'imu'),
        service_name=v.get('serviceName', '/default_imu'),
        frame_name=v.get('frameName', ''),
        gaussian_noise=number(v['gaussianNoise'], filename + ' <gaussianNoise>')
        if 'gaussianNoise' in v else 0.0,
        xyz_offset=vec3(v['xyzOffset'], filename + ' <xyzOffset>') if 'xyzOffset' in v
        else (0.0, 0.0, 0.0),
        rpy_offset=vec3(v['rpyOffset'], filename + ' <rpyOffset>') if 'rpyOffset' in v
        else (0.0, 0.0, 0.0),
        update_rate=rate)


def parse_p3d(plugin, warnings):
    f = P3D_PLUGIN
    v = plugin_values(plugin, warnings)
    warn_unknown(v, ('robotNamespace', 'bodyName', 'topicName', 'frameName', 'updateRate',
                     'gaussianNoise', 'xyzOffsets', 'rpyOffsets', 'alwaysOn'), warnings, f)
    if 'alwaysOn' in v:
        warnings.add('%s: <alwaysOn> is ignored (upstream too)' % f)
    if not v.get('bodyName'):
        raise GurdyError('%s plugin %r: <bodyName> is required' % (f, plugin.name))
    return P3dPlugin(
        name=plugin.name, body_name=v['bodyName'],
        robot_namespace=v.get('robotNamespace', ''), topic_name=v.get('topicName', ''),
        frame_name=v.get('frameName', 'world'),
        update_rate=number(v['updateRate'], f + ' <updateRate>') if 'updateRate' in v else 0.0,
        gaussian_noise=number(v['gaussianNoise'], f + ' <gaussianNoise>')
        if 'gaussianNoise' in v else 0.0,
        xyz_offset=vec3(v['xyzOffsets'], f + ' <xyzOffsets>') if 'xyzOffsets' in v
        else (0.0, 0.0, 0.0),
        rpy_offset=vec3(v['rpyOffsets'], f + ' <rpyOffsets>') if 'rpyOffsets' in v
        else (0.0, 0.0, 0.0))


def check_camera_plugin(plugin, warnings):
    """Warn about the camera plugin's tags this stand-in does not read."""
    warn_unknown(plugin_values(plugin, warnings), CAMERA_TAGS, warnings, CAMERA_PLUGIN)
