"""A camera with libgazebo_ros_camera.so's semantics (gazebo_plugins gazebo_ros_camera_utils.cpp),
ROS-free: its configuration from the `<sensor type="camera">` block, the CameraInfo it publishes,
its topic and frame names, and an RGB image rendered with pybullet's CPU renderer.

Upstream, read from gazebo_ros_camera_utils.cpp (noetic) and sdformat's camera.sdf:
  defaults      update_rate 0 (every step), horizontal_fov 1.047, image 320x240 R8G8B8,
                clip near 0.1 far 100; plugin imageTopicName image_raw, cameraInfoTopicName
                camera_info, cameraName '', frameName '', updateRate 0, hackBaseline 0,
                distortionK1..K3, T1, T2 0, Cx, Cy, focalLength 0 (= computed).
  topics        NodeHandle(robotNamespace + "/" + cameraName): /<ns>/<cameraName>/<imageTopicName>
                and .../<cameraInfoTopicName> (/gurdy/camera/image_raw, /gurdy/camera/camera_info).
  frame_id      tf::resolve(tf_prefix, frameName), tf_prefix = the `tf_prefix` parameter or else
                robotNamespace without trailing '/': `camera_link` under /gurdy becomes
                `gurdy/camera_link`; a leading '/' keeps the name as is (without the slash).
  intrinsics    f = width / (2 tan(hfov / 2)) (fx = fy: square pixels, Gazebo derives the vertical
                fov from the aspect ratio), cx = (width + 1) / 2, cy = (height + 1) / 2 (Cx, Cy,
                focalLength override them when non-zero). D = [k1, k2, t1, t2, k3] ('plumb_bob'),
                K = [f 0 cx; 0 f cy; 0 0 1], R = identity, P = [f 0 cx -f*hackBaseline; 0 f cy 0;
                0 0 1 0].
                Note: the rendered image's optical axis passes through the image centre, which is
                (width - 1) / 2, (height - 1) / 2 in 0-based pixel-centre coordinates; upstream's
                cx, cy are 1 px further (a 1-based convention). We publish upstream's values and
                render as Gazebo renders; `project()` gives the true 0-based pixel of a point.
  encodings     R8G8B8/RGB_INT8 -> rgb8, B8G8R8/BGR_INT8 -> bgr8, L8/L_INT8 -> mono8 (the formats
                supported here), step = width * channels.
  view          Gazebo's camera looks along +X of its link (or of <sensor><pose> in the link), +Z up,
                +Y to the left of the image. That is not the ROS optical frame (z forward, x right,
                y down); the robot offers camera_link_optical for the frame_id.

Rendering: `render(client_id, pos, quat)` draws the pybullet world (every body's visual shapes)
with ER_TINY_RENDERER (CPU, works headless) from the link pose, with OpenGL view and projection
matrices built here from hfov, aspect, near and far. The sensor updates at Gazebo's sensor due times
of its <update_rate> (`sensor_period`, timing.SensorSchedule); the plugin publishes an update
when `plugin_due(time, last)` (its own <updateRate> throttle, gazebo_ros_camera.cpp OnNewFrame)
and only while subscribed. The simulation server renders in processes beside its loop
(sensors/camera_worker.py).
"""
import logging
import math
from dataclasses import dataclass, field
from typing import NamedTuple, Tuple

import numpy as np
import pybullet as p

from ..errors import GurdyError
from ..timing import period_of_rate

LOG = logging.getLogger(__name__)
CAMERA_PLUGIN = 'libgazebo_ros_camera.so'
# Gazebo image format -> (sensor_msgs encoding, channels)
FORMATS = {'R8G8B8': ('rgb8', 3), 'RGB_INT8': ('rgb8', 3), 'B8G8R8': ('bgr8', 3),
           'BGR_INT8': ('bgr8', 3), 'L8': ('mono8', 1), 'L_INT8': ('mono8', 1)}
IDENTITY3 = (1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0)
# TinyRenderer samples pixel (u, v) at window coordinates (u, h - 1 - v) rather than at the pixel
# centres (u + 0.5, ...): measured, its image sits half a pixel right of and above the ideal pinhole
# image. render() shifts it back (-0.5 px right, +0.5 px down), so pixel centres are where
# project() puts them, as in Gazebo's (OGRE) rendering.
TINY_RENDERER_SHIFT = (-0.5, 0.5)
# sensor values (path in the <sensor> block) -> field, converter
_SENSOR_VALUES = (('update_rate', 'update_rate', float),
                  ('camera/horizontal_fov', 'horizontal_fov', float),
                  ('camera/image/width', 'width', int),
                  ('camera/image/height', 'height', int),
                  ('camera/image/format', 'format', str),
                  ('camera/clip/near', 'near', float),
                  ('camera/clip/far', 'far', float))
# plugin tags -> field, converter
_PLUGIN_VALUES = (('robotNamespace', 'robot_namespace', str), ('cameraName', 'camera_name', str),
                  ('imageTopicName', 'image_topic_name', str),
                  ('cameraInfoTopicName', 'camera_info_topic_name', str),
                  ('frameName', 'frame_name', str), ('updateRate', 'plugin_update_rate', float),
                  ('hackBaseline', 'hack_baseline', float), ('Cx', 'cx', float),
                  ('Cy', 'cy', float), ('focalLength', 'focal_length', float))
DISTORTION_TAGS = ('distortionK1', 'distortionK2', 'distortionT1', 'distortionT2',
                    'distortionK3')   # in D's order


class Intrinsics(NamedTuple):
    """What sensor_msgs/CameraInfo carries (besides header and roi/binning, which are 0)."""
    width: int
    height: int
    fx: float
    fy: float
    cx: float
    cy: float
    distortion_model: str
    D: Tuple[float, ...]
    K: Tuple[float, ...]
    R: Tuple[float, ...]
    P: Tuple[float, ...]


def tf_resolve(prefix, frame_name):
    """tf::resolve (noetic): a name starting with '/' loses the slash, else `prefix/name`."""
    if frame_name.startswith('/'):
        return frame_name.lstrip('/')
    if prefix:
        return prefix.lstrip('/') + '/' + frame_name
    return frame_name


def _join(*parts):
    """A global ROS name from namespace parts ('' parts skipped); an absolute last part wins."""
    if parts and parts[-1].startswith('/'):
        return '/' + parts[-1].strip('/')
    return '/' + '/'.join(s.strip('/') for s in parts if s.strip('/'))


def _number(text, conv, what):
    try:
        value = conv(text)
    except (TypeError, ValueError):
        raise GurdyError('camera: %s: not a %s: %r' % (what, conv.__name__, text)) from None
    if conv is float and not math.isfinite(value):
        raise GurdyError('camera: %s: not finite: %r' % (what, text))
    return value


def _quat_matrix(q):
    x, y, z, w = q
    n = math.sqrt(x * x + y * y + z * z + w * w)
    if not n > 1e-12:
        raise GurdyError('camera: pose quaternion has zero length: %r' % (tuple(q),))
    x, y, z, w = x / n, y / n, z / n, w / n
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def _rpy_matrix(r, pitch, y):
    cr, sr, cp, sp, cy, sy = (math.cos(r), math.sin(r), math.cos(pitch), math.sin(pitch),
                              math.cos(y), math.sin(y))
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


@dataclass(frozen=True)
class CameraModel:
    """One Gazebo camera sensor with its libgazebo_ros_camera.so plugin (see the module docstring).

    Fields are the sensor's and plugin's values (upstream defaults when absent); `link` is the
    <gazebo reference> link, `pose` the optional <sensor><pose> (xyz, rpy) in that link.
    Invalid values raise GurdyError with a one-line message.
    """
    name: str = ''
    link: str = ''
    update_rate: float = 0.0
    horizontal_fov: float = 1.047
    width: int = 320
    height: int = 240
    format: str = 'R8G8B8'
    near: float = 0.1
    far: float = 100.0
    robot_namespace: str = ''
    camera_name: str = ''
    image_topic_name: str = 'image_raw'
    camera_info_topic_name: str = 'camera_info'
    frame_name: str = ''
    plugin_update_rate: float = 0.0
    hack_baseline: float = 0.0
    distortion: Tuple[float, float, float, float, float] = (0.0, 0.0, 0.0, 0.0, 0.0)
    cx: float = 0.0
    cy: float = 0.0
    focal_length: float = 0.0
    pose: Tuple[Tuple[float, float, float], Tuple[float, float, float]] = \
        field(default=((0.0, 0.0, 0.0), (0.0, 0.0, 0.0)))

    def __post_init__(self):
        where = 'camera %s' % (self.name or self.link or '?')
        if not (isinstance(self.width, int) and isinstance(self.height, int)
                and self.width > 0 and self.height > 0):
            raise GurdyError('%s: image width and height must be positive integers, got %r x %r'
                             % (where, self.width, self.height))
        if not 0 < self.horizontal_fov < math.pi:
            raise GurdyError('%s: horizontal_fov must be in (0, pi) rad, got %r'
                             % (where, self.horizontal_fov))
        if not 0 < self.near < self.far:
            raise GurdyError('%s: clip needs 0 < near < far, got near %r far %r'
                             % (where, self.near, self.far))
        if self.format not in FORMATS:
            raise GurdyError('%s: image format %r is not supported (use one of %s)'
                             % (where, self.format, ', '.join(sorted(FORMATS))))
        for what, rate in (('update_rate', self.update_rate),
                           ('plugin updateRate', self.plugin_update_rate)):
            if not (rate >= 0 and math.isfinite(rate)):
                raise GurdyError('%s: %s must be >= 0, got %r' % (where, what, rate))

    # ------------------------------------------------------------------------- construction
    @classmethod
    def from_sensor(cls, sensor, link=''):
        """From a description.urdf_model.Sensor (`Model.sensors('camera')` gives (link, sensor))."""
        if sensor.type != 'camera':
            raise GurdyError('sensor %s is of type %r, not camera' % (sensor.name, sensor.type))
        where = 'sensor %s' % sensor.name
        values = {'name': sensor.name, 'link': link or ''}
        for path, attr, conv in _SENSOR_VALUES:
            text = sensor.get(path)
            if text is not None:
                values[attr] = _number(text, conv, '%s <%s>' % (where, path))
        pose = sensor.get('pose')
        if pose:
            parts = [_number(t, float, where + ' <pose>') for t in pose.split()]
            if len(parts) != 6:
                raise GurdyError('camera: %s <pose>: expected 6 numbers, got %r' % (where, pose))
            values['pose'] = (tuple(parts[:3]), tuple(parts[3:]))
        plugins = [pl for pl in sensor.plugins if pl.filename == CAMERA_PLUGIN]
        if len(plugins) > 1:
            raise GurdyError('camera: %s has %d %s plugins' % (where, len(plugins), CAMERA_PLUGIN))
        if plugins:
            plugin = plugins[0]
            for tag, attr, conv in _PLUGIN_VALUES:
                text = plugin.get(tag)
                if text is not None:
                    values[attr] = _number(text, conv, '%s <%s>' % (where, tag)) if conv is float \
                        else text
            values['distortion'] = tuple(
                _number(plugin.get(tag, '0'), float, '%s <%s>' % (where, tag))
                for tag in DISTORTION_TAGS)
        return cls(**values)

    # --------------------------------------------------------------------------- ROS names
    @property
    def encoding(self):
        return FORMATS[self.format][0]

    @property
    def channels(self):
        return FORMATS[self.format][1]

    @property
    def step(self):
        """sensor_msgs/Image step: bytes per row."""
        return self.width * self.channels

    @property
    def image_topic(self):
        return _join(self.robot_namespace, self.camera_name, self.image_topic_name)

    @property
    def camera_info_topic(self):
        return _join(self.robot_namespace, self.camera_name, self.camera_info_topic_name)

    def frame_id(self, tf_prefix=''):
        """The header frame_id upstream publishes (tf_prefix: the `tf_prefix` parameter, if set)."""
        prefix = tf_prefix or self.robot_namespace.rstrip('/')
        return tf_resolve(prefix, self.frame_name)

    @property
    def publish_rate(self):
        """Images per second: the sensor's update_rate, throttled by the plugin's updateRate when
        that is lower (0 = no limit from it; 0 overall = every physics step)."""
        rates = [r for r in (self.update_rate, self.plugin_update_rate) if r > 0]
        return min(rates) if rates else 0.0

    @property
    def sensor_period(self):
        """The sensor's period (s; 0 = every physics step), any rate (timing.SensorSchedule)."""
        return period_of_rate(self.update_rate, 'camera %s' % self.name)

    def plugin_due(self, time, last):
        """gazebo_ros_camera.cpp OnNewFrame: a new frame at sim time `time` is published when
        `time - last >= update_period_` (1 / <updateRate>, 0 = every frame), `last` the time of
        the last one published (None: none yet)."""
        if last is None or not self.plugin_update_rate > 0:
            return True
        return time - last >= 1.0 / self.plugin_update_rate - 1e-9   # Gazebo time: whole ns

    # -------------------------------------------------------------------------- intrinsics
    def intrinsics(self):
        """CameraInfo contents exactly as gazebo_ros_camera_utils.cpp fills them."""
        f_computed = self.width / (2.0 * math.tan(self.horizontal_fov / 2.0))
        f = self.focal_length or f_computed
        if self.focal_length and not math.isclose(f, f_computed, rel_tol=1e-6):
            LOG.warning('camera %s: focalLength %g is inconsistent with width %d and hfov %g '
                        '(expected %g)', self.name, f, self.width, self.horizontal_fov, f_computed)
        cx = self.cx or (self.width + 1.0) / 2.0
        cy = self.cy or (self.height + 1.0) / 2.0
        k = (f, 0.0, cx, 0.0, f, cy, 0.0, 0.0, 1.0)
        proj = (f, 0.0, cx, -f * self.hack_baseline, 0.0, f, cy, 0.0, 0.0, 0.0, 1.0, 0.0)
        return Intrinsics(self.width, self.height, f, f, cx, cy, 'plumb_bob',
                          tuple(float(d) for d in self.distortion), k, IDENTITY3, proj)

    @property
    def vertical_fov(self):
        """Gazebo's vertical field of view: from hfov and the aspect ratio (square pixels)."""
        return 2.0 * math.atan(math.tan(self.horizontal_fov / 2.0) * self.height / self.width)

    # ---------------------------------------------------------------------------- geometry
    def sensor_pose(self, link_pos, link_quat):
        """(position, 3x3 rotation) of the sensor in the world, from its link's world pose
        (position, quaternion x y z w)."""
        r_link = _quat_matrix(link_quat)
        xyz, rpy = self.pose
        pos = np.asarray(link_pos, float) + r_link @ np.asarray(xyz, float)
        return pos, r_link @ _rpy_matrix(*rpy)

    def view_matrix(self, link_pos, link_quat):
        """The OpenGL view matrix (4x4): eye at the sensor, looking along its +X, +Z up."""
        pos, r = self.sensor_pose(link_pos, link_quat)
        rows = np.stack([-r[:, 1], r[:, 2], -r[:, 0]])   # eye x right, y up, z backwards
        view = np.eye(4)
        view[:3, :3] = rows
        view[:3, 3] = -rows @ pos
        return view

    def projection_matrix(self, pixel_shift=(0.0, 0.0)):
        """The OpenGL perspective projection (4x4) of hfov, aspect width/height, near, far;
        `pixel_shift` (du, dv) moves the picture by that many pixels (right, down)."""
        sx = 1.0 / math.tan(self.horizontal_fov / 2.0)
        n, f = self.near, self.far
        proj = np.zeros((4, 4))
        proj[0, 0] = sx
        proj[1, 1] = sx * self.width / self.height
        # x_ndc = (P00 x + P02 z) / -z: P02 = -2 du / width moves the image du pixels right
        proj[0, 2] = -2.0 * pixel_shift[0] / self.width
        proj[1, 2] = 2.0 * pixel_shift[1] / self.height
        proj[2, 2] = (f + n) / (n - f)
        proj[2, 3] = 2.0 * f * n / (n - f)
        proj[3, 2] = -1.0
        return proj

    def project(self, point, link_pos, link_quat):
        """0-based (u, v) pixel coordinates (u right, v down, pixel centres at integers) of a world
        point, or None when it is behind the camera."""
        pos, r = self.sensor_pose(link_pos, link_quat)
        x, y, z = r.T @ (np.asarray(point, float) - pos)   # sensor frame: x forward, y left, z up
        if x <= 0:
            return None
        f = self.width / (2.0 * math.tan(self.horizontal_fov / 2.0))
        return (f * -y / x + (self.width - 1) / 2.0, f * -z / x + (self.height - 1) / 2.0)

    # ---------------------------------------------------------------------------- rendering
    def render(self, client_id, link_pos, link_quat):
        """The image seen from the link's world pose: (height, width, 3) uint8 (rgb8 / bgr8) or
        (height, width) uint8 (mono8), row 0 at the top, with pybullet's CPU renderer."""
        view = self.view_matrix(link_pos, link_quat)
        proj = self.projection_matrix(TINY_RENDERER_SHIFT)
        _, _, rgba, _, _ = p.getCameraImage(
            self.width, self.height,
            viewMatrix=view.T.reshape(-1).tolist(), projectionMatrix=proj.T.reshape(-1).tolist(),
            shadow=0, renderer=p.ER_TINY_RENDERER, flags=p.ER_NO_SEGMENTATION_MASK,
            physicsClientId=client_id)
        rgb = np.asarray(rgba, dtype=np.uint8).reshape(self.height, self.width, 4)[:, :, :3]
        if self.encoding == 'bgr8':
            return np.ascontiguousarray(rgb[:, :, ::-1])
        if self.encoding == 'mono8':
            luma = rgb.astype(np.float32) @ np.array([0.299, 0.587, 0.114], np.float32)
            return np.clip(np.rint(luma), 0, 255).astype(np.uint8)
        return np.ascontiguousarray(rgb)

    def render_link(self, client_id, body_id, link_index):
        """render() from the URDF frame of pybullet link `link_index` of `body_id` (-1 = base)."""
        return self.render(client_id, *link_frame_pose(client_id, body_id, link_index))


def link_frame_pose(client_id, body_id, link_index):
    """World (position, quaternion) of a pybullet link's URDF frame (pybullet reports the base's
    inertial frame, so the base is converted back with its local inertial pose)."""
    if link_index >= 0:
        state = p.getLinkState(body_id, link_index, computeForwardKinematics=True,
                               physicsClientId=client_id)
        return state[4], state[5]
    pos, orn = p.getBasePositionAndOrientation(body_id, physicsClientId=client_id)
    info = p.getDynamicsInfo(body_id, -1, physicsClientId=client_id)
    inv_pos, inv_orn = p.invertTransform(info[3], info[4], physicsClientId=client_id)
    return p.multiplyTransforms(pos, orn, inv_pos, inv_orn, physicsClientId=client_id)


def cameras(model):
    """Every camera sensor of a description.urdf_model.Model, as CameraModel."""
    return [CameraModel.from_sensor(sensor, link) for link, sensor in model.sensors('camera')]
