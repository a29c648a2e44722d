"""The camera core (sensors/camera.py): gazebo_ros_camera's intrinsics, names and frame, and images
rendered with pybullet's CPU renderer (pybullet DIRECT, no ROS)."""
import math
import os
import time
from types import SimpleNamespace

import numpy as np
import pybullet as p
import pytest

from my_gurdy_description.description.generate import run_xacro
from my_gurdy_description.description.urdf_model import parse_urdf
from my_gurdy_description.errors import GurdyError
from my_gurdy_description.bench.rig import DEFAULT_SPAWN_Z
from my_gurdy_description.sensors.camera import (CameraModel, cameras, link_frame_pose,
                                                 tf_resolve)

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))
XACRO = os.path.join(ROOT, 'urdf', 'gurdy.urdf.xacro')
HFOV = 1.3962634
IDENTITY_Q = (0.0, 0.0, 0.0, 1.0)
GROUND = (0.3, 0.6, 0.3, 1.0)
WHITE = (255, 255, 255)          # TinyRenderer's background (nothing drawn)
STANDING_Z = DEFAULT_SPAWN_Z     # Gurdy on its feet, all joints 0


def quat_pitch_yaw(pitch, yaw):
    """x y z w of rpy (0, pitch, yaw)."""
    cp, sp, cy, sy = math.cos(pitch / 2), math.sin(pitch / 2), math.cos(yaw / 2), math.sin(yaw / 2)
    return (-sp * sy, sp * cy, cp * sy, cp * cy)


@pytest.fixture(scope='module')
def gurdy_arm_model():
    return parse_urdf(run_xacro(XACRO, {'camera_arm': 'true'}), 'camera_arm')


@pytest.fixture(scope='module')
def gurdy_camera(gurdy_arm_model):
    (cam,) = cameras(gurdy_arm_model)
    return cam


@pytest.fixture
def client():
    cid = p.connect(p.DIRECT)
    yield cid
    p.disconnect(physicsClientId=cid)


def add_box(cid, half, pos, rgba):
    vis = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=rgba, physicsClientId=cid)
    return p.createMultiBody(0, -1, vis, basePosition=pos, physicsClientId=cid)


def add_ground(cid):
    return add_box(cid, [20, 20, 0.01], [0, 0, -0.01], GROUND)


def is_ground(pixels):
    """Green-dominant pixels (the ground box, lit)."""
    px = pixels.astype(int)
    return (px[..., 1] > px[..., 0] + 30) & (px[..., 1] > px[..., 2] + 30)


def is_red(img):
    px = img.astype(int)
    return (px[..., 0] > 100) & (px[..., 1] < 60) & (px[..., 2] < 60)


# --- configuration, names, intrinsics ---------------------------------------------------------
def test_intrinsics_as_gazebo_ros_camera():
    cam = CameraModel(width=160, height=120, horizontal_fov=HFOV)
    f = 160 / (2 * math.tan(HFOV / 2))
    info = cam.intrinsics()
    assert f == pytest.approx(95.3402, abs=1e-4)
    assert (info.width, info.height, info.fx, info.fy) == (160, 120, f, f)
    assert (info.cx, info.cy) == (80.5, 60.5)          # upstream: (width + 1) / 2, (height + 1) / 2
    assert info.distortion_model == 'plumb_bob' and info.D == (0.0,) * 5
    assert info.K == (f, 0, 80.5, 0, f, 60.5, 0, 0, 1)
    assert info.R == (1, 0, 0, 0, 1, 0, 0, 0, 1)
    assert info.P == (f, 0, 80.5, 0, 0, f, 60.5, 0, 0, 0, 1, 0)
    assert cam.vertical_fov == pytest.approx(2 * math.atan(math.tan(HFOV / 2) * 0.75))


def test_intrinsics_overrides_baseline_and_distortion():
    cam = CameraModel(width=640, height=480, horizontal_fov=math.pi / 2, hack_baseline=0.07,
                      cx=320.0, cy=0.0, focal_length=300.0, distortion=(0.1, 0.2, 0.3, 0.4, 0.5))
    info = cam.intrinsics()
    assert (info.fx, info.cx, info.cy) == (300.0, 320.0, 240.5)
    assert info.P[3] == pytest.approx(-300.0 * 0.07)
    assert info.D == (0.1, 0.2, 0.3, 0.4, 0.5)
    assert CameraModel(width=640, horizontal_fov=math.pi / 2).intrinsics().fx == pytest.approx(320)


def test_the_gurdy_camera_from_the_description(gurdy_camera):
    cam = gurdy_camera
    assert (cam.name, cam.link, cam.update_rate, cam.publish_rate) == ('camera1', 'camera_link',
                                                                       10.0, 10.0)
    assert (cam.width, cam.height, cam.format, cam.encoding, cam.step) == (160, 120, 'R8G8B8',
                                                                           'rgb8', 480)
    assert (cam.horizontal_fov, cam.near, cam.far) == (HFOV, 0.01, 100.0)
    assert cam.image_topic == '/gurdy/camera/image_raw'
    assert cam.camera_info_topic == '/gurdy/camera/camera_info'
    assert cam.frame_id() == 'camera_link_optical'
    assert cam.frame_id(tf_prefix='robot1') == 'camera_link_optical'
    assert cam.sensor_period == pytest.approx(0.1)


def test_names_and_frames_follow_upstream_resolution():
    cam = CameraModel(robot_namespace='/gurdy', camera_name='camera', frame_name='camera_link')
    assert cam.frame_id() == 'gurdy/camera_link'           # upstream prefixes the namespace
    assert cam.frame_id(tf_prefix='/other') == 'other/camera_link'
    bare = CameraModel(camera_name='cam1', frame_name='cam_link')
    assert (bare.image_topic, bare.camera_info_topic, bare.frame_id()) == (
        '/cam1/image_raw', '/cam1/camera_info', 'cam_link')
    assert CameraModel(robot_namespace='/r', image_topic_name='/abs/img').image_topic == '/abs/img'
    assert tf_resolve('', 'a') == 'a' and tf_resolve('/p/', '/a') == 'a'
    assert tf_resolve('p', 'a') == 'p/a'


def test_publish_rate_and_schedule():
    assert CameraModel(update_rate=30.0, plugin_update_rate=10.0).publish_rate == 10.0
    assert CameraModel(update_rate=0.0, plugin_update_rate=0.0).sensor_period == 0.0
    assert CameraModel(update_rate=300.0).sensor_period == pytest.approx(1 / 300.0)  # any rate
    # the plugin's <updateRate> throttles published frames by elapsed sim time (OnNewFrame)
    cam = CameraModel(update_rate=30.0, plugin_update_rate=10.0)
    assert cam.plugin_due(0.1, None) and not cam.plugin_due(0.167, 0.1)
    assert cam.plugin_due(0.2, 0.1) and CameraModel(update_rate=30.0).plugin_due(0.034, 0.0)


@pytest.mark.parametrize('kwargs, message', [
    (dict(width=0), 'image width and height must be positive integers'),
    (dict(height=2.5), 'image width and height must be positive integers'),
    (dict(horizontal_fov=3.5), 'horizontal_fov must be in (0, pi) rad'),
    (dict(near=2.0, far=1.0), 'clip needs 0 < near < far'),
    (dict(format='R16G16B16'), "image format 'R16G16B16' is not supported"),
    (dict(update_rate=-1.0), 'update_rate must be >= 0')])
def test_bad_configuration_is_a_clear_error(kwargs, message):
    with pytest.raises(GurdyError) as err:
        CameraModel(**kwargs)
    assert message in str(err.value) and '\n' not in str(err.value)


def test_bad_sensor_text_is_a_clear_error(gurdy_arm_model):
    text = run_xacro(XACRO, {'camera_arm': 'true'}).replace('<width>160</width>',
                                                            '<width>wide</width>')
    with pytest.raises(GurdyError) as err:
        cameras(parse_urdf(text))
    assert str(err.value) == "camera: sensor camera1 <camera/image/width>: not a int: 'wide'"


# --- rendering --------------------------------------------------------------------------------
def test_looking_down_forward_shows_ground_below_and_sky_above(client, gurdy_camera):
    add_ground(client)
    # 0.2 m up, pitched 0.4 rad down: the view's top edge is 0.16 rad above the horizon
    img = gurdy_camera.render(client, (0, 0, 0.2), quat_pitch_yaw(0.4, 0.0))
    assert img.shape == (120, 160, 3) and img.dtype == np.uint8
    assert img.std() > 10                                     # not blank
    lower = img[60:]
    assert is_ground(lower).all()                             # the lower half is all ground
    assert (img[0] == WHITE).all()                            # the top row is the background
    # the ground's far edge (20 m ahead) is where the camera model puts it
    first_ground_row = [row for row in range(120) if is_ground(img[row]).all()][0]
    edge = gurdy_camera.project((20, 0, 0), (0, 0, 0.2), quat_pitch_yaw(0.4, 0.0))
    assert abs(first_ground_row - math.ceil(edge[1])) <= 1


@pytest.mark.parametrize('size', [(160, 120), (161, 121), (48, 36)])
def test_pixels_are_where_project_puts_them(client, size):
    """A thin plate facing the camera, off axis: its pixel box is the projection of its corners
    (pixel centres at 0-based integers), to within one pixel; a centred one is centred."""
    cam = CameraModel(width=size[0], height=size[1], horizontal_fov=HFOV, near=0.01, far=10.0)
    plate = add_box(client, [0.0005, 0.05, 0.04], [0.6, 0.2, 0.25], (1, 0, 0, 1))
    eye, q = (0, 0, 0.1), IDENTITY_Q
    img = cam.render(client, eye, q)
    vs, us = np.nonzero(is_red(img))
    corners = [cam.project((0.5995, y, z), eye, q) for y in (0.15, 0.25) for z in (0.21, 0.29)]
    cu, cv = zip(*corners)
    assert abs(us.min() - math.ceil(min(cu))) <= 1 and abs(us.max() - math.floor(max(cu))) <= 1
    assert abs(vs.min() - math.ceil(min(cv))) <= 1 and abs(vs.max() - math.floor(max(cv))) <= 1
    # symmetric about the optical axis: the image centre is at (w - 1) / 2, (h - 1) / 2
    p.resetBasePositionAndOrientation(plate, [0.6, 0.0, 0.1], IDENTITY_Q, physicsClientId=client)
    vs, us = np.nonzero(is_red(cam.render(client, eye, q)))
    assert (us.min() + us.max()) / 2 == (size[0] - 1) / 2
    assert (vs.min() + vs.max()) / 2 == (size[1] - 1) / 2


def test_the_image_changes_with_the_pose(client, gurdy_camera):
    add_ground(client)
    add_box(client, [0.03, 0.03, 0.03], [0.6, 0.0, 0.03], (1, 0, 0, 1))
    eye = (0, 0, 0.15)
    front = gurdy_camera.render(client, eye, quat_pitch_yaw(0.2, 0.0))
    turned = gurdy_camera.render(client, eye, quat_pitch_yaw(0.2, 0.3))    # turned left
    raised = gurdy_camera.render(client, (0, 0, 0.3), quat_pitch_yaw(0.2, 0.0))
    for other in (turned, raised):
        assert np.mean(np.any(other != front, axis=2)) > 0.005
    # turning left moves the box to the right of the image, as project() says
    u_front = np.nonzero(is_red(front))[1].mean()
    u_turned = np.nonzero(is_red(turned))[1].mean()
    expected = gurdy_camera.project((0.6, 0, 0.03), eye, quat_pitch_yaw(0.2, 0.3))[0]
    assert u_turned > u_front + 20 and abs(u_turned - expected) < 3


def test_encodings(client):
    add_ground(client)
    add_box(client, [0.03, 0.03, 0.03], [0.5, 0.0, 0.1], (1, 0, 0, 1))
    kw = dict(width=40, height=30, horizontal_fov=HFOV, near=0.01)
    args = (client, (0, 0, 0.1), quat_pitch_yaw(0.3, 0.0))
    rgb = CameraModel(format='R8G8B8', **kw).render(*args)
    bgr = CameraModel(format='B8G8R8', **kw).render(*args)
    mono = CameraModel(format='L8', **kw).render(*args)
    assert (bgr == rgb[:, :, ::-1]).all()
    assert mono.shape == (30, 40) and mono.dtype == np.uint8
    assert CameraModel(format='L8', **kw).step == 40
    luma = rgb.astype(float) @ [0.299, 0.587, 0.114]
    assert np.abs(mono - luma).max() <= 0.5 + 1e-9


# --- the Gurdy camera_arm variant in pybullet -------------------------------------------------
@pytest.fixture
def gurdy(client, tmp_path):
    """Gurdy with camera_arm (basic shapes, no meshes) standing on a ground box, not stepped."""
    path = tmp_path / 'gurdy_arm.urdf'
    path.write_text(run_xacro(XACRO, {'camera_arm': 'true', 'meshes': 'false', 'gazebo': 'false'}))
    add_ground(client)
    body = p.loadURDF(str(path), [0, 0, STANDING_Z], useFixedBase=True, physicsClientId=client)
    links = {p.getJointInfo(body, i, physicsClientId=client)[12].decode(): i
             for i in range(p.getNumJoints(body, physicsClientId=client))}
    joints = {p.getJointInfo(body, i, physicsClientId=client)[1].decode(): i
              for i in range(p.getNumJoints(body, physicsClientId=client))}
    return SimpleNamespace(body=body, link=links['camera_link'], joints=joints)


def _set(client, gurdy, **angles):
    for name, value in angles.items():
        p.resetJointState(gurdy.body, gurdy.joints[name], value, physicsClientId=client)


def test_the_camera_link_pose_is_the_urdf_frame(client, gurdy):
    pos, q = link_frame_pose(client, gurdy.body, gurdy.link)
    assert pos == pytest.approx((0, 0, STANDING_Z + 0.04 + 0.045), abs=1e-6)
    assert q == pytest.approx(IDENTITY_Q, abs=1e-6)
    base_pos, _ = link_frame_pose(client, gurdy.body, -1)
    assert base_pos == pytest.approx((0, 0, STANDING_Z), abs=1e-6)
    _set(client, gurdy, head_camera_arm_joint=0.7)
    _, q = link_frame_pose(client, gurdy.body, gurdy.link)
    assert q == pytest.approx(quat_pitch_yaw(0.0, 0.7), abs=1e-6)


def test_gurdy_sees_the_ground_ahead_and_itself_when_looking_down(client, gurdy, gurdy_camera):
    level = gurdy_camera.render_link(client, gurdy.body, gurdy.link)
    assert is_ground(level[70:]).all() and (level[0] == WHITE).all()
    _set(client, gurdy, camera_arm_tilt_joint=1.3)                   # 74 deg down
    down = gurdy_camera.render_link(client, gurdy.body, gurdy.link)
    centre = down[50:70, 70:90].reshape(-1, 3).astype(int)
    orange = (1.0, 0.55, 0.1)                                        # visual.yaml head_link
    hue = centre / np.maximum(centre.max(axis=1, keepdims=True), 1)
    assert np.abs(hue - orange).max() < 0.2                          # the head's top fills it
    assert not is_ground(down[50:70, 70:90]).any()


def test_the_gurdy_image_changes_when_the_arm_moves(client, gurdy, gurdy_camera):
    add_box(client, [0.05, 0.05, 0.05], [0.8, 0.0, 0.05], (1, 0, 0, 1))
    images = {}
    for label, angles in (('home', {}), ('pan', {'head_camera_arm_joint': 1.0}),
                          ('tilt', {'camera_arm_tilt_joint': 0.5})):
        _set(client, gurdy, head_camera_arm_joint=0.0, camera_arm_tilt_joint=0.0)
        _set(client, gurdy, **angles)
        images[label] = gurdy_camera.render_link(client, gurdy.body, gurdy.link)
    assert is_red(images['home']).sum() > 20 and is_red(images['pan']).sum() == 0
    for label in ('pan', 'tilt'):
        assert np.mean(np.any(images[label] != images['home'], axis=2)) > 0.005, label
    # tilting down moves the horizon up the picture: more ground, and the box higher up
    assert is_ground(images['tilt']).sum() > is_ground(images['home']).sum() * 1.2
    assert np.nonzero(is_red(images['tilt']))[0].mean() < np.nonzero(is_red(images['home']))[0].mean()


def test_render_time_allows_the_update_rate_in_real_time(client, gurdy, gurdy_camera):
    frames = 20
    gurdy_camera.render_link(client, gurdy.body, gurdy.link)           # warm up
    # CPU time of this process (TinyRenderer renders in it): what rendering costs the simulation,
    # whatever else the machine runs meanwhile
    start = time.process_time()
    for k in range(frames):
        _set(client, gurdy, head_camera_arm_joint=0.05 * k)
        gurdy_camera.render_link(client, gurdy.body, gurdy.link)
    per_frame = (time.process_time() - start) / frames
    print('camera %dx%d: %.1f ms per frame (budget %.0f ms at %g Hz)'
          % (gurdy_camera.width, gurdy_camera.height, 1e3 * per_frame,
             1e3 / gurdy_camera.update_rate, gurdy_camera.update_rate))
    # a quarter of the frame period at most, leaving the rest of the second to the physics
    assert per_frame < 0.25 / gurdy_camera.update_rate
