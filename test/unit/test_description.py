"""The Gurdy description as the course specifies it: real xacro output, read back and checked.

Expected values below are the course's (Unit 3 text, blueprint and solution), written out on
purpose: the xacro takes them from config/gurdy/*.yaml, this test checks that it got them right.
"""
import difflib
import math
import os

import numpy as np
import pytest
import yaml

from my_gurdy_description.description.generate import run_xacro
from my_gurdy_description.description.urdf_model import parse_urdf

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))
XACRO = os.path.join(ROOT, 'urdf', 'gurdy.urdf.xacro')
URDF = os.path.join(ROOT, 'urdf', 'gurdy.urdf')
LEGS = (1, 2, 3)
PI = math.pi

# (type, parent, child) of every joint, the course's link tree
TREE = {'base_head_joint': ('fixed', 'base_link', 'head_link')}
for _n in LEGS:
    TREE.update({
        'head_upperlegM%d_joint' % _n: ('revolute', 'head_link', 'upperlegM%d_link' % _n),
        'upperlegM%d_lowerlegM%d_joint' % (_n, _n): ('revolute', 'upperlegM%d_link' % _n,
                                                     'lowerlegM%d_link' % _n),
        'lowerlegM%d_footM%d_joint' % (_n, _n): ('fixed', 'lowerlegM%d_link' % _n, 'footM%d_link' % _n),
    })
LINKS = {'base_link', 'head_link'} | {'%s%d_link' % (p, n) for p in ('upperlegM', 'lowerlegM', 'footM')
                                      for n in LEGS}
HIPS = {1: ((-0.02165, -0.0125, -0.008), (PI, 0, PI / 6)),
        2: ((0.02165, -0.0125, -0.008), (PI, 0, 5 * PI / 6)),
        3: ((0, 0.025, -0.008), (PI, 0, -PI / 2))}
# collision shape and origin per kind of link
SHAPES = {'base': ('box', dict(size=(0.01, 0.01, 0.01)), (0, 0, 0)),
          'head': ('cylinder', dict(radius=0.05, length=0.04), (0, 0, 0.02)),
          'upperleg': ('cylinder', dict(radius=0.0025, length=0.06), (0, 0, 0.03)),
          'lowerleg': ('cylinder', dict(radius=0.0015, length=0.06), (0, 0, 0.03)),
          'foot': ('sphere', dict(radius=0.008), (0, 0, 0))}
# (ixx, iyy, izz) of the course solution, legs x10 and feet x5 ("way less twitching")
INERTIA = {'head': (7.58333e-06, 7.58333e-06, 1.25e-05),
           'upperleg': (3.015625e-05, 3.015625e-05, 3.125e-07),
           'lowerleg': (3.005625e-05, 3.005625e-05, 1.125e-07),
           'foot': (1.28e-06, 1.28e-06, 1.28e-06)}
MESHES = {'head': 'gurdy_head_v2.dae', 'upperleg': 'gurdy_higherleg_v2.dae',
          'lowerleg': 'gurdy_lowerleg_v2.dae'}
MESH_DIR = 'package://my_gurdy_description/models/gurdy/meshes/'


def kind(link):
    return link.split('_')[0].rstrip('M0123456789')


@pytest.fixture(scope='module')
def urdf_text():
    return run_xacro(XACRO)


@pytest.fixture(scope='module')
def model(urdf_text):
    return parse_urdf(urdf_text, 'gurdy.urdf.xacro')


def test_committed_urdf_is_what_xacro_makes_now(urdf_text):
    with open(URDF, encoding='utf-8') as f:
        committed = f.read()
    if committed != urdf_text:
        diff = list(difflib.unified_diff(committed.splitlines(), urdf_text.splitlines(), 'committed',
                                         'xacro now', n=0, lineterm=''))
        pytest.fail('urdf/gurdy.urdf is out of date with urdf/gurdy.urdf.xacro and config/gurdy: '
                    'run `make urdf`\n' + '\n'.join(diff[:12]), pytrace=False)


def test_names_and_tree(model):
    assert model.name == 'gurdy'
    assert set(model.links) == LINKS
    assert {name: (j.type, j.parent, j.child) for name, j in model.joints.items()} == TREE
    assert model.root_link == 'base_link'


def test_revolute_axes_and_limits(model):
    for name, joint in model.joints.items():
        if joint.type == 'fixed':
            assert joint.limit is None, name
            continue
        assert joint.axis == (0, 1, 0), name
        hip = name.startswith('head_')
        lower, upper = (-1.55, 0.0) if hip else (-2.9, 1.5708)
        assert (joint.limit.lower, joint.limit.upper) == (lower, upper), name
        assert (joint.limit.effort, joint.limit.velocity) == (1.0, 0.005), name


def test_joint_origins(model):
    assert model.joints['base_head_joint'].origin.xyz == (0, 0, 0)
    assert model.joints['base_head_joint'].origin.rpy == (0, 0, 0)
    for n, (xyz, rpy) in HIPS.items():
        origin = model.joints['head_upperlegM%d_joint' % n].origin
        assert origin.xyz == pytest.approx(xyz, abs=1e-12)
        assert origin.rpy == pytest.approx(rpy, abs=1e-12)
        knee = model.joints['upperlegM%d_lowerlegM%d_joint' % (n, n)].origin
        assert knee.xyz == pytest.approx((0, 0.0095, 0.06)) and knee.rpy == pytest.approx((0, 0, PI))
        foot = model.joints['lowerlegM%d_footM%d_joint' % (n, n)].origin
        assert foot.xyz == pytest.approx((0, 0, 0.06)) and foot.rpy == (0, 0, 0)


def test_legs_are_120_degrees_apart_under_the_head(model):
    angles = []
    for n in LEGS:
        x, y, z = model.joints['head_upperlegM%d_joint' % n].origin.xyz
        assert math.hypot(x, y) == pytest.approx(0.025, abs=1e-4)
        assert z < 0  # below the head's underside (head spans z 0..0.04)
        angles.append(math.degrees(math.atan2(y, x)) % 360)
    gaps = np.diff(sorted(angles) + [sorted(angles)[0] + 360])
    assert gaps == pytest.approx([120, 120, 120], abs=0.1)


def test_collision_shapes(model):
    for name, link in model.links.items():
        shape, dims, origin = SHAPES[kind(name)]
        assert len(link.collisions) == 1, name
        collision = link.collisions[0]
        assert collision.geometry.kind == shape, name
        for key, value in dims.items():
            assert getattr(collision.geometry, key) == pytest.approx(value), (name, key)
        assert collision.origin.xyz == pytest.approx(origin) and collision.origin.rpy == (0, 0, 0)


def test_masses_and_inertial_origins(model):
    assert model.links['base_link'].inertial is None
    for name, link in model.links.items():
        if name == 'base_link':
            continue
        assert link.inertial.mass == 0.01, name
        assert link.inertial.origin == link.collisions[0].origin, name


def _solid_inertia(geometry, mass):
    if geometry.kind == 'cylinder':
        side = mass * (3 * geometry.radius ** 2 + geometry.length ** 2) / 12
        return np.diag([side, side, mass * geometry.radius ** 2 / 2])
    assert geometry.kind == 'sphere'
    return np.eye(3) * 2 * mass * geometry.radius ** 2 / 5


def test_inertia_positive_definite_and_shape_times_factor(model):
    with open(os.path.join(ROOT, 'config', 'gurdy', 'inertial.yaml')) as f:
        scale = yaml.safe_load(f)['inertia_scale']
    base_roles = ('head_link', 'upperleg', 'lowerleg', 'foot')  # the variants add their own
    assert {r: scale[r] for r in base_roles} == {'head_link': 1, 'upperleg': 10, 'lowerleg': 10,
                                                 'foot': 5}
    for name, link in model.links.items():
        if link.inertial is None:
            continue
        tensor = np.array(link.inertial.matrix())
        eig = np.linalg.eigvalsh(tensor)
        assert np.all(eig > 0), name
        assert eig[0] + eig[1] >= eig[2] * (1 - 1e-9), name  # triangle inequality of a real body
        role = 'head_link' if kind(name) == 'head' else kind(name)
        expected = _solid_inertia(link.collisions[0].geometry, link.inertial.mass) * scale[role]
        assert tensor == pytest.approx(expected, rel=1e-8), name
        assert np.diag(tensor) == pytest.approx(INERTIA[kind(name)], rel=1e-5), name


def test_visuals_meshes_and_colours(model):
    for name, link in model.links.items():
        assert len(link.visuals) == 1, name
        visual = link.visuals[0]
        assert visual.material in model.materials and model.materials[visual.material], name
        if kind(name) in MESHES:
            assert visual.geometry.kind == 'mesh', name
            assert visual.geometry.filename == MESH_DIR + MESHES[kind(name)]
            assert visual.geometry.scale is None
            assert visual.origin.xyz == (0, 0, 0) and visual.origin.rpy == (0, 0, 0), name
        else:
            assert visual.geometry == link.collisions[0].geometry, name
            assert visual.origin == link.collisions[0].origin, name


def test_six_effort_transmissions(model):
    assert len(model.transmissions) == 6
    assert sorted(model.actuated_joints()) == sorted(model.movable_joints())
    for t in model.transmissions:
        assert t.type == 'transmission_interface/SimpleTransmission'
        (joint,) = t.joints
        assert t.name == 'tran_' + joint.name
        assert joint.hardware_interfaces == ('hardware_interface/EffortJointInterface',)
        (actuator,) = t.actuators
        assert actuator.mechanical_reduction == 1


def test_contact_tags(model):
    for n in LEGS:
        foot = model.gazebo_properties('footM%d_link' % n)
        assert {k: float(foot[k]) for k in ('kp', 'kd', 'mu1', 'mu2')} == \
            {'kp': 1000.0, 'kd': 1000.0, 'mu1': 10.0, 'mu2': 10.0}
    head = model.gazebo_properties('head_link')
    assert (float(head['mu1']), float(head['mu2'])) == (10.0, 10.0)
    for name in LINKS:
        assert model.gazebo_properties(name)['material'].startswith('Gazebo/'), name


def test_ros_control_plugin(model):
    (plugin,) = model.plugins('libgazebo_ros_control.so')
    assert plugin.name == 'gazebo_ros_control'
    assert plugin.params == (('robotNamespace', '/gurdy'),)


def test_imu_block_exactly_as_the_course(model):
    (imu,) = model.plugins('libgazebo_ros_imu.so')
    assert imu.name == 'gazebo_ros_imu_controller'
    assert imu.params == (
        ('robotNamespace', '/gurdy'), ('topicName', 'imu/data'), ('serviceName', 'imu/service'),
        ('bodyName', 'base_link'), ('gaussianNoise', '0'), ('rpyOffsets', '0 0 0'),
        ('updateRate', '10.0'), ('alwaysOn', 'true'), ('gaussianNoise', '0'))
    assert len(model.plugins()) == 3


def test_p3d_ground_truth_block(model):
    (p3d,) = model.plugins('libgazebo_ros_p3d.so')
    assert p3d.name == 'gazebo_ros_p3d'
    assert p3d.params == (
        ('updateRate', '50.0'), ('robotNamespace', '/gurdy'), ('bodyName', 'base_link'),
        ('topicName', 'odom'), ('frameName', 'world'))
