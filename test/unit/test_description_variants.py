"""The variants of urdf/gurdy.urdf.xacro: yaw_joints, camera_arm, prismatic_feet.

Real xacro output read back with our reader. Expected values are written out on purpose (the xacro
takes them from config/gurdy/*.yaml). Kinematic checks use a small forward-kinematics helper below,
so "the yaw joint turns the leg about the head's Z" is checked as geometry, not as text.
"""
import math
import os

import numpy as np
import pytest
import yaml

from my_gurdy_description.description.generate import run_xacro
from my_gurdy_description.description.urdf_model import parse_urdf
from my_gurdy_description.errors import GurdyError

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))
XACRO = os.path.join(ROOT, 'urdf', 'gurdy.urdf.xacro')
CONTROL = os.path.join(ROOT, 'config', 'control')
BASE_CONTROL = os.path.join(ROOT, 'config', 'gurdy_control.yaml')
LEGS = (1, 2, 3)
PI = math.pi
VARIANTS = ('yaw_joints', 'camera_arm', 'prismatic_feet')
EFFORT = 'hardware_interface/EffortJointInterface'

YAW_JOINTS = ['head_upperlegM%d_yaw_joint' % n for n in LEGS]
FOOT_JOINTS = ['lowerlegM%d_footM%d_joint' % (n, n) for n in LEGS]
CAMERA_JOINTS = ['head_camera_arm_joint', 'camera_arm_tilt_joint']
NEW_JOINTS = {'yaw_joints': YAW_JOINTS, 'camera_arm': CAMERA_JOINTS, 'prismatic_feet': FOOT_JOINTS}
HIP_XYZ = {1: (-0.02165, -0.0125, -0.008), 2: (0.02165, -0.0125, -0.008), 3: (0, 0.025, -0.008)}
HIP_YAW = {1: PI / 6, 2: 5 * PI / 6, 3: -PI / 2}


def build(**variants):
    args = {k: str(v).lower() for k, v in variants.items()}
    return parse_urdf(run_xacro(XACRO, args), 'gurdy.urdf.xacro %s' % args)


@pytest.fixture(scope='module')
def base():
    return build()


@pytest.fixture(scope='module')
def yaw():
    return build(yaw_joints=True)


@pytest.fixture(scope='module')
def arm():
    return build(camera_arm=True)


@pytest.fixture(scope='module')
def feet():
    return build(prismatic_feet=True)


@pytest.fixture(scope='module')
def everything():
    return build(yaw_joints=True, camera_arm=True, prismatic_feet=True)


# --- forward kinematics (URDF: rpy = Rz(yaw) Ry(pitch) Rx(roll); joint motion after the origin) ---
def rot(rpy):
    r, p, y = rpy
    rx = np.array([[1, 0, 0], [0, math.cos(r), -math.sin(r)], [0, math.sin(r), math.cos(r)]])
    ry = np.array([[math.cos(p), 0, math.sin(p)], [0, 1, 0], [-math.sin(p), 0, math.cos(p)]])
    rz = np.array([[math.cos(y), -math.sin(y), 0], [math.sin(y), math.cos(y), 0], [0, 0, 1]])
    return rz @ ry @ rx


def axis_angle(axis, angle):
    k = np.asarray(axis, float) / np.linalg.norm(axis)
    kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + math.sin(angle) * kx + (1 - math.cos(angle)) * kx @ kx


def link_pose(model, link, q=None):
    """(position, rotation) of `link` in the root frame with joint values q (default 0)."""
    q = q or {}
    joint = model.parent_joint(link)
    if joint is None:
        return np.zeros(3), np.eye(3)
    pos, r = link_pose(model, joint.parent, q)
    pos = pos + r @ np.array(joint.origin.xyz, float)
    r = r @ rot(joint.origin.rpy)
    value = q.get(joint.name, 0.0)
    if joint.type in ('revolute', 'continuous'):
        r = r @ axis_angle(joint.axis, value)
    elif joint.type == 'prismatic':
        pos = pos + r @ (np.asarray(joint.axis, float) * value)
    return pos, r


# --- all variants -----------------------------------------------------------------------------
def test_variant_args_default_to_false_and_say_so_explicitly(base):
    text = run_xacro(XACRO)
    assert run_xacro(XACRO, {v: 'false' for v in VARIANTS}) == text
    for v in VARIANTS:
        assert run_xacro(XACRO, {v: 'true'}) != text, v


@pytest.mark.parametrize('variant', VARIANTS)
def test_bad_variant_value_is_a_clear_error(variant):
    with pytest.raises(GurdyError) as err:
        run_xacro(XACRO, {variant: 'yes'})
    assert '\n' not in str(err.value)
    assert 'arg %s must be true or false, not "yes"' % variant in str(err.value)


@pytest.mark.parametrize('variant', VARIANTS)
def test_at_zero_every_base_link_stays_where_it_was(variant, base):
    model = build(**{variant: True})
    for link in base.links:
        p0, r0 = link_pose(base, link)
        p1, r1 = link_pose(model, link)
        assert p1 == pytest.approx(p0, abs=1e-12), link
        assert r1 == pytest.approx(r0, abs=1e-12), link


@pytest.mark.parametrize('variant', VARIANTS)
def test_new_joints_are_actuated_with_effort_transmissions(variant, base):
    model = build(**{variant: True})
    new = set(model.movable_joints()) - set(base.movable_joints())
    assert new == set(NEW_JOINTS[variant])   # the feet: fixed joints become prismatic
    assert sorted(model.actuated_joints()) == sorted(model.movable_joints())
    for joint in NEW_JOINTS[variant]:
        t = model.transmission_for(joint)
        assert t.name == 'tran_' + joint
        assert t.type == 'transmission_interface/SimpleTransmission'
        assert t.joints[0].hardware_interfaces == (EFFORT,)
        assert t.actuators[0].name == 'motor_' + joint and t.actuators[0].mechanical_reduction == 1


@pytest.mark.parametrize('variant', VARIANTS)
def test_gazebo_false_drops_the_variants_sim_tags(variant):
    model = build(gazebo=False, **{variant: True})
    assert set(NEW_JOINTS[variant]) <= set(model.movable_joints())
    assert model.transmissions == () and model.gazebo == () and model.sensors() == []


def _yaml(path):
    with open(path) as f:
        return yaml.safe_load(f)


@pytest.mark.parametrize('variant', VARIANTS)
def test_controller_config_matches_the_new_joints(variant):
    config = _yaml(os.path.join(CONTROL, variant + '.yaml'))
    assert list(config) == ['gurdy']
    entries = config['gurdy']
    assert set(entries) == {j + '_position_controller' for j in NEW_JOINTS[variant]}
    for name, entry in entries.items():
        assert entry['type'] == 'effort_controllers/JointPositionController'
        assert name == entry['joint'] + '_position_controller'
        assert entry['pid']['p'] > 0 and entry['pid']['d'] >= 0, name
    base = _yaml(BASE_CONTROL)['gurdy']
    assert not set(entries) & set(base)


def test_base_and_variant_configs_control_every_actuated_joint(everything):
    controlled = set()
    for path in [BASE_CONTROL] + [os.path.join(CONTROL, v + '.yaml') for v in VARIANTS]:
        controlled |= {e['joint'] for e in _yaml(path)['gurdy'].values() if 'joint' in e}
    assert controlled == set(everything.actuated_joints())


def test_variants_combine(everything, yaw, arm, feet, base):
    assert set(everything.links) == set(yaw.links) | set(arm.links) | set(feet.links)
    assert set(everything.joints) == set(yaw.joints) | set(arm.joints) | set(feet.joints)
    for model in (yaw, arm, feet):   # what each variant changes, it changes in the combination too
        for name, joint in model.joints.items():
            if base.joints.get(name) != joint:
                assert everything.joints[name] == joint, name
    assert len(everything.movable_joints()) == 6 + 3 + 2 + 3


@pytest.mark.parametrize('variant, links, added_mass', [
    ('yaw_joints', ['upperlegM%d_yaw_link' % n for n in LEGS], 0.006),
    ('camera_arm', ['camera_arm_link', 'camera_link', 'camera_link_optical'], 0.008),
    ('prismatic_feet', [], 0.0)])
def test_new_links_are_light_with_real_inertias(variant, links, added_mass, base):
    model = build(**{variant: True})
    assert set(model.links) - set(base.links) == set(links)
    assert model.total_mass == pytest.approx(base.total_mass + added_mass)
    for name in links:
        link = model.links[name]
        if name == 'camera_link_optical':   # a frame, nothing physical
            assert link.inertial is None and link.visuals == () and link.collisions == ()
            continue
        eig = np.linalg.eigvalsh(np.array(link.inertial.matrix()))
        assert np.all(eig > 0) and eig[0] + eig[1] >= eig[2] * (1 - 1e-9), name
        assert link.inertial.origin == link.collisions[0].origin, name
        assert link.visuals[0].geometry == link.collisions[0].geometry, name   # no meshes for them
        assert model.materials.get(link.visuals[0].material), name


# --- yaw_joints -------------------------------------------------------------------------------
def test_yaw_joints_structure(yaw):
    for n in LEGS:
        joint = yaw.joints['head_upperlegM%d_yaw_joint' % n]
        assert (joint.type, joint.parent, joint.child) == ('revolute', 'head_link',
                                                           'upperlegM%d_yaw_link' % n)
        assert joint.origin.xyz == pytest.approx(HIP_XYZ[n], abs=1e-12)
        assert joint.origin.rpy == pytest.approx((0, 0, HIP_YAW[n]), abs=1e-12)
        assert joint.axis == (0, 0, 1)
        assert (joint.limit.lower, joint.limit.upper, joint.limit.effort, joint.limit.velocity) == \
            (-0.8, 0.8, 1.0, 0.005)
        hip = yaw.joints['head_upperlegM%d_joint' % n]
        assert (hip.type, hip.parent, hip.child) == ('revolute', 'upperlegM%d_yaw_link' % n,
                                                     'upperlegM%d_link' % n)
        assert hip.origin.xyz == (0, 0, 0) and hip.origin.rpy == pytest.approx((PI, 0, 0))


@pytest.mark.parametrize('n', LEGS)
def test_yaw_turns_the_whole_leg_about_the_heads_z_at_the_hip(yaw, n):
    angle = 0.6
    hip = np.array(HIP_XYZ[n])
    bent = {'head_upperlegM%d_joint' % n: -1.0, 'upperlegM%d_lowerlegM%d_joint' % (n, n): 0.7}
    for link in ('upperlegM%d_link' % n, 'lowerlegM%d_link' % n, 'footM%d_link' % n):
        p0, r0 = link_pose(yaw, link, bent)
        p1, r1 = link_pose(yaw, link, dict(bent, **{'head_upperlegM%d_yaw_joint' % n: angle}))
        turn = axis_angle((0, 0, 1), angle)          # about the head's (root's) Z
        assert p1 - hip == pytest.approx(turn @ (p0 - hip), abs=1e-12), link
        assert r1 == pytest.approx(turn @ r0, abs=1e-12), link
    # and the hip joint still pitches the leg in its vertical plane
    p_low, _ = link_pose(yaw, 'footM%d_link' % n, {'head_upperlegM%d_joint' % n: -1.55})
    assert p_low[2] > -0.03   # the leg swung up towards the horizontal (hanging: z = -0.128)


def test_yaw_limits_keep_neighbouring_legs_apart(yaw):
    # the worst case: two neighbours turned towards each other by the full limit
    limit = yaw.joints['head_upperlegM1_yaw_joint'].limit.upper
    angles = sorted(math.degrees(math.atan2(y, x)) for x, y, _ in HIP_XYZ.values())
    for a, b in zip(angles, angles[1:] + [angles[0] + 360]):
        assert (b - a) - 2 * math.degrees(limit) > 25


# --- prismatic_feet ---------------------------------------------------------------------------
def test_prismatic_feet_structure(feet, base):
    for n, name in zip(LEGS, FOOT_JOINTS):
        joint = feet.joints[name]
        assert (joint.type, joint.parent, joint.child) == ('prismatic', 'lowerlegM%d_link' % n,
                                                           'footM%d_link' % n)
        assert joint.origin == base.joints[name].origin
        assert joint.axis == (0, 0, 1)
        assert (joint.limit.lower, joint.limit.upper, joint.limit.effort, joint.limit.velocity) == \
            (-0.02, 0.02, 5.0, 0.1)


@pytest.mark.parametrize('n', LEGS)
def test_prismatic_foot_slides_along_the_lower_leg(feet, n):
    joint = FOOT_JOINTS[n - 1]
    bent = {'head_upperlegM%d_joint' % n: -0.7, 'upperlegM%d_lowerlegM%d_joint' % (n, n): -0.9}
    knee, _ = link_pose(feet, 'lowerlegM%d_link' % n, bent)
    foot0, _ = link_pose(feet, 'footM%d_link' % n, bent)
    direction = (foot0 - knee) / np.linalg.norm(foot0 - knee)
    for d in (-0.02, 0.013, 0.02):
        foot, _ = link_pose(feet, 'footM%d_link' % n, dict(bent, **{joint: d}))
        assert foot - foot0 == pytest.approx(d * direction, abs=1e-12)


def test_prismatic_feet_keep_the_foot_and_add_a_rod_inside_the_lower_leg(feet, base):
    for n in LEGS:
        foot, base_foot = feet.links['footM%d_link' % n], base.links['footM%d_link' % n]
        assert foot.collisions == base_foot.collisions and foot.inertial == base_foot.inertial
        assert foot.visuals[0] == base_foot.visuals[0]
        (rod,) = foot.visuals[1:]
        assert rod.geometry.kind == 'cylinder' and rod.material == foot.visuals[0].material
        lower = feet.links['lowerlegM%d_link' % n].collisions[0].geometry
        assert rod.geometry.radius < lower.radius
        # the rod runs up the leg from the foot (-Z) and still overlaps it at the upper limit
        top = rod.origin.xyz[2] - rod.geometry.length / 2
        assert rod.origin.xyz[2] < 0 and -top > feet.joints[FOOT_JOINTS[n - 1]].limit.upper


# --- camera_arm -------------------------------------------------------------------------------
def test_camera_arm_structure(arm):
    expect = {
        'head_camera_arm_joint': ('revolute', 'head_link', 'camera_arm_link', (0, 0, 1),
                                  (-3.0, 3.0, 0.1, 1.0)),
        'camera_arm_tilt_joint': ('revolute', 'camera_arm_link', 'camera_link', (0, 1, 0),
                                  (-0.5, 1.3, 0.1, 1.0)),
    }
    for name, (jtype, parent, child, axis, limits) in expect.items():
        joint = arm.joints[name]
        assert (joint.type, joint.parent, joint.child, joint.axis) == (jtype, parent, child, axis)
        l = joint.limit
        assert (l.lower, l.upper, l.effort, l.velocity) == limits
    optical = arm.joints['camera_optical_joint']
    assert (optical.type, optical.parent, optical.child) == ('fixed', 'camera_link',
                                                             'camera_link_optical')
    assert optical.origin.xyz == (0, 0, 0)
    assert optical.origin.rpy == pytest.approx((-PI / 2, 0, -PI / 2))


def test_camera_sits_on_top_of_the_head_and_looks_forward(arm):
    pos, r = link_pose(arm, 'camera_link')
    assert pos[:2] == pytest.approx((0, 0)) and pos[2] > 0.04 + 0.03   # above the head's top
    assert r[:, 0] == pytest.approx((1, 0, 0))                          # looks along the head's +X
    # tilt + looks down, pan turns the view about the head's Z
    _, r = link_pose(arm, 'camera_link', {'camera_arm_tilt_joint': 0.5})
    assert r[2, 0] == pytest.approx(-math.sin(0.5))
    _, r = link_pose(arm, 'camera_link', {'head_camera_arm_joint': PI / 2})
    assert r[:, 0] == pytest.approx((0, 1, 0), abs=1e-12)


def test_optical_frame_is_the_ros_optical_convention(arm):
    _, cam = link_pose(arm, 'camera_link')
    _, opt = link_pose(arm, 'camera_link_optical')
    assert opt[:, 2] == pytest.approx(cam[:, 0], abs=1e-12)    # z forward = camera +X
    assert opt[:, 0] == pytest.approx(-cam[:, 1], abs=1e-12)   # x right
    assert opt[:, 1] == pytest.approx(-cam[:, 2], abs=1e-12)   # y down


def test_camera_sensor_block(arm):
    (link, sensor), = arm.sensors('camera')
    assert link == 'camera_link'
    assert (sensor.name, sensor.type) == ('camera1', 'camera')
    assert dict(sensor.values) == {
        'update_rate': '10.0',
        'camera/horizontal_fov': '1.3962634',
        'camera/image/width': '160', 'camera/image/height': '120',
        'camera/image/format': 'R8G8B8',
        'camera/clip/near': '0.01', 'camera/clip/far': '100.0'}
    (plugin,) = sensor.plugins
    assert (plugin.name, plugin.filename) == ('camera_controller', 'libgazebo_ros_camera.so')
    assert dict(plugin.params) == {
        'robotNamespace': '/gurdy', 'alwaysOn': 'true', 'updateRate': '0.0',
        'cameraName': 'camera', 'imageTopicName': 'image_raw',
        'cameraInfoTopicName': 'camera_info', 'frameName': '/camera_link_optical',
        'hackBaseline': '0.0', 'distortionK1': '0.0', 'distortionK2': '0.0',
        'distortionK3': '0.0', 'distortionT1': '0.0', 'distortionT2': '0.0'}
    # the camera does not see its own box: near clip beyond the box's half depth
    box = arm.links['camera_link'].collisions[0].geometry.size
    assert float(sensor.get('camera/clip/near')) > box[0] / 2
    # and the frame it names exists in the robot (the leading slash only stops the tf prefix)
    assert plugin.get('frameName').lstrip('/') in arm.links
    assert len(arm.plugins()) == 4   # ros_control, IMU, p3d, camera
