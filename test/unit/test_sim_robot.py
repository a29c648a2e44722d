"""The robot's hardware adapter: gazebo_ros_control's effort saturation and gating, position and
velocity interfaces, passive joints, unwrapped positions, surfaces and contact softness."""
import math

import pybullet as p
import pytest

from my_gurdy_description.sim.params import sim_params
from my_gurdy_description.sim.world import World

from repo_paths import COURSE_FIXTURE, fixture

with open(fixture('sim_joints.urdf')) as f:
    JOINTS = f.read()
with open(COURSE_FIXTURE) as f:
    GURDY = f.read()


def frictionless():
    """The faithful model: no joints.default_friction_share (these tests check gazebo_ros_control's
    effort gating and pybullet's own joint behaviour, undisturbed)."""
    params = sim_params()
    params['joints']['default_friction_share'] = 0.0
    return params


@pytest.fixture
def rig():
    world = World(gravity=(0, 0, 0), params=frictionless())
    robot = world.spawn('j', JOINTS, pose=((0, 0, 3), (0, 0, 0)))
    yield world, robot
    world.close()


def applied(robot, name, command, position=None, velocity=None):
    """The effort write() applies for `command` in the given joint state."""
    j = robot.joints[name]
    robot.hw.read()
    if position is not None:
        j.position = position
    if velocity is not None:
        j.velocity = velocity
    j.command = command
    robot.hw.write()
    return j.effort


@pytest.mark.parametrize('command, position, velocity, expected', [
    (5.0, 0.0, 0.0, 0.5),          # saturated at +effort_limit
    (-5.0, 0.0, 0.0, -0.5),
    (0.2, 0.0, 0.0, 0.2),
    (0.3, 1.2, 0.0, 0.0),          # beyond the upper limit: no effort pushing further out
    (-0.3, 1.2, 0.0, -0.3),        # ... but back in is allowed
    (-0.3, -1.2, 0.0, 0.0),
    (0.3, -1.2, 0.0, 0.3),
    (0.3, 0.0, 2.5, 0.0),          # faster than the velocity limit: no effort along the motion
    (-0.3, 0.0, 2.5, -0.3),        # braking is allowed
    (-0.3, 0.0, -2.5, 0.0),
    (0.4, 0.0, -2.5, 0.4),
    (0.3, 0.0, 1.9, 0.3),          # within the limit: untouched
    (math.nan, 0.0, 0.0, 0.0),     # NaN never reaches the physics
])
def test_effort_saturation_handle(rig, command, position, velocity, expected):
    assert applied(rig[1], 'j_effort', command, position, velocity) == expected


def test_effort_is_really_applied(rig):
    world, robot = rig
    j = robot.joints['j_effort']
    for _ in range(10):
        robot.hw.read()
        j.command = 0.5
        robot.hw.write()
        world.step()
    robot.hw.read()
    assert j.velocity > 0.1
    # gated: above the velocity limit the joint coasts (no effort along the motion)
    for _ in range(1000):
        robot.hw.read()
        j.command = 0.5
        robot.hw.write()
        world.step()
        if j.velocity > 2.0:
            break
    robot.hw.read()
    v = j.velocity
    assert v > 2.0
    robot.hw.write()
    assert j.effort == 0.0
    world.step()
    robot.hw.read()
    assert j.velocity == pytest.approx(v, rel=1e-3)


def test_continuous_position_is_unwrapped(rig):
    world, robot = rig
    robot.hw.joints  # noqa
    p.resetJointState(robot.body_id, robot.joint_index['j_continuous'], 0.0, 10.0,
                      physicsClientId=world.client)
    for _ in range(1000):
        world.step()
    robot.hw.read()
    assert robot.joints['j_continuous'].position == pytest.approx(10.0, rel=1e-2)


def test_position_interface_follows_the_saturation_handle(rig):
    world, robot = rig
    j = robot.joints['j_position']
    j.command = 0.8
    for _ in range(200):
        robot.hw.read()
        robot.hw.write()
        world.step()
    robot.hw.read()
    # velocity limit 0.5 rad/s: 200 steps of 1 ms move it 0.1 rad, set kinematically
    assert j.position == pytest.approx(0.1, abs=1e-6)
    j.command = 5.0
    for _ in range(3000):
        robot.hw.write()
        world.step()
    robot.hw.read()
    assert j.position == pytest.approx(1.0, abs=1e-6)      # clamped to the upper limit


def test_velocity_interface(rig):
    world, robot = rig
    j = robot.joints['j_velocity']
    j.command = 10.0
    for _ in range(100):
        robot.hw.write()
        world.step()
    robot.hw.read()
    assert j.velocity == pytest.approx(3.0, rel=1e-3)         # clamped at velocity_limit


def test_default_joint_friction_only_where_the_urdf_has_no_dynamics():
    world = World(gravity=(0, 0, 0))
    try:
        robot = world.spawn('j', JOINTS, pose=((0, 0, 3), (0, 0, 0)))
        share = sim_params()['joints']['default_friction_share']
        assert share > 0
        checked = 0
        for name, index in robot.joint_index.items():
            j = robot.joints.get(name)
            if j is None or j.interface != 'effort' or name in robot.parsed.joint_dynamics:
                continue
            # the zero-velocity motor's max force: a push below it does not move the joint
            want = share * j.effort_limit
            checked += 1
            p.resetJointState(robot.body_id, index, 0.0, 0.0, physicsClientId=world.client)
            for _ in range(50):
                robot.hw.read()
                j.command = 0.5 * want
                robot.hw.write()
                world.step()
            robot.hw.read()
            assert abs(j.velocity) < 1e-6, name
        assert checked >= 1
    finally:
        world.close()


def test_passive_joint_has_urdf_friction(rig):
    world, robot = rig
    index = robot.joint_index['j_passive']
    p.resetJointState(robot.body_id, index, 0.0, 1.0, physicsClientId=world.client)
    for _ in range(300):
        robot.hw.write()
        world.step()
    robot.hw.read()
    # friction 0.05 N m on ~0.002 kg m^2 stops 1 rad/s in ~0.04 s
    assert abs(robot.joints['j_passive'].velocity) < 1e-3
    assert robot.joints['j_passive'].interface is None


def test_surfaces_friction_and_contact_softness():
    world = World()
    try:
        robot = world.spawn('g', GURDY, pose=((0, 0, 0.2), (0, 0, 0)))
        cid, body = world.client, robot.body_id
        foot = p.getDynamicsInfo(body, robot.link_index['footM1_link'], physicsClientId=cid)
        head = p.getDynamicsInfo(body, robot.link_index['head_link'], physicsClientId=cid)
        leg = p.getDynamicsInfo(body, robot.link_index['upperlegM1_link'], physicsClientId=cid)
        ground = p.getDynamicsInfo(world.ground_id, -1, physicsClientId=cid)
        # ODE min(link mu, ground mu) == pybullet product with ground friction 1
        assert (foot[1], head[1], leg[1], ground[1]) == (10.0, 10.0, 1.0, 1.0)
        assert (foot[8], foot[9]) == (1000.0, 1000.0)       # contactDamping, contactStiffness
        assert leg[8] == -1.0                               # no kp/kd: bullet's own contact
        base = p.getDynamicsInfo(body, -1, physicsClientId=cid)
        assert base[0] == sim_params()['massless_link']['mass']
    finally:
        world.close()
