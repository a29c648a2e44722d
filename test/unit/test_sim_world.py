"""World: spawn / delete errors, time = steps * dt, resets, several robots, frames."""
import math

import pybullet as p
import pytest

from my_gurdy_description.errors import GurdyError
from my_gurdy_description.description.namespaces import with_robot_namespace
from my_gurdy_description.bench.rig import DEFAULT_SPAWN_Z
from my_gurdy_description.sim.world import World
from my_gurdy_description import sim_math

from repo_paths import COURSE_FIXTURE

with open(COURSE_FIXTURE) as f:
    GURDY = f.read()
SPAWN = ((0.1, -0.2, DEFAULT_SPAWN_Z), (0.0, 0.0, 0.5))


@pytest.fixture
def world():
    w = World()
    yield w
    w.close()


def test_defaults_from_sim_yaml(world):
    assert world.time_step == 0.001 and world.gravity == (0.0, 0.0, -9.8)
    assert not world.gui and world.steps == 0 and world.time == 0.0


def test_gui_without_display_runs_headless(monkeypatch):
    monkeypatch.delenv('DISPLAY', raising=False)
    w = World(gui=True)
    try:
        assert not w.gui
        assert p.getConnectionInfo(physicsClientId=w.client)['connectionMethod'] == p.DIRECT
    finally:
        w.close()


def test_bad_time_step():
    with pytest.raises(GurdyError, match='time_step must be > 0'):
        World(time_step=0)


def test_spawn_delete_and_errors(world):
    robot = world.spawn('gurdy', GURDY, pose=SPAWN)
    assert list(world.models) == ['ground_plane', 'gurdy'] and world.model('gurdy') is robot
    with pytest.raises(GurdyError, match="^model name 'gurdy' already exists$"):
        world.spawn('gurdy', GURDY)
    with pytest.raises(GurdyError, match="^model 'nope' does not exist$"):
        world.delete('nope')
    world.delete('gurdy')
    assert list(world.models) == ['ground_plane']
    with pytest.raises(GurdyError, match="^model 'gurdy' does not exist$"):
        world.delete('gurdy')
    world.spawn('gurdy', GURDY, pose=SPAWN)        # the name is free again


def test_bad_urdf_leaves_the_world_unchanged(world):
    with pytest.raises(GurdyError, match='^unparsable URDF'):
        world.spawn('x', '<robot')
    with pytest.raises(GurdyError, match="has no joint 'nojoint'"):
        world.spawn('y', GURDY, joint_positions={'nojoint': 1.0})
    assert list(world.models) == ['ground_plane']
    assert p.getNumBodies(physicsClientId=world.client) == 1        # the ground only


def test_no_phantom_mass(world):
    robot = world.spawn('gurdy', GURDY)
    assert robot.total_mass == pytest.approx(0.1, rel=1e-3)


def test_time_is_steps_times_dt():
    w = World(time_step=0.002)
    try:
        for _ in range(1234):
            w.step()
        assert w.steps == 1234 and w.time == 1234 * 0.002
    finally:
        w.close()


def test_spawn_pose_is_the_base_link_frame(world):
    robot = world.spawn('gurdy', GURDY, pose=SPAWN)
    pos, q = robot.base_pose()
    assert pos == pytest.approx(SPAWN[0], abs=1e-6)
    assert sim_math.rpy_from_quaternion(q) == pytest.approx(SPAWN[1], abs=1e-6)
    head = robot.link_state('head_link')      # fixed to base_link at the identity
    assert head[0] == pytest.approx(pos, abs=1e-6)


def test_spawn_with_quaternion_and_joint_positions(world):
    q = sim_math.quaternion_from_rpy(0.0, 0.0, 1.0)
    robot = world.spawn('gurdy', GURDY, pose=((0, 0, 0.3), q),
                        joint_positions={'head_upperlegM1_joint': -0.7})
    assert robot.base_pose()[1] == pytest.approx(q, abs=1e-6)
    assert robot.joints['head_upperlegM1_joint'].position == pytest.approx(-0.7)
    assert robot.joint_positions()['upperlegM1_lowerlegM1_joint'] == 0.0


def test_reset_simulation_restores_time_pose_and_joints(world):
    robot = world.spawn('gurdy', GURDY, pose=SPAWN, joint_positions={'head_upperlegM2_joint': -0.4})
    robot.set_base_twist((0.3, 0.0, 1.0), (0.0, 2.0, 0.0))
    robot.set_joint_positions({'upperlegM3_lowerlegM3_joint': 1.0})
    for _ in range(300):
        world.step()
    events = []
    world.subscribe(lambda event, r: events.append(event))
    world.reset_simulation()
    assert events == ['reset_simulation']
    assert world.steps == 0 and world.time == 0.0
    pos, q = robot.base_pose()
    assert pos == pytest.approx(SPAWN[0], abs=1e-6)
    assert robot.base_twist() == ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0))
    assert robot.joint_positions() == pytest.approx({
        j: (-0.4 if j == 'head_upperlegM2_joint' else 0.0) for j in robot.joints})
    assert robot.joints['head_upperlegM2_joint'].position == pytest.approx(-0.4)


def test_reset_world_keeps_time(world):
    robot = world.spawn('gurdy', GURDY, pose=SPAWN)
    robot.set_base_twist((1.0, 0.0, 0.0), (0.0, 0.0, 0.0))
    for _ in range(200):
        world.step()
    assert robot.base_pose()[0][0] > SPAWN[0][0] + 0.05
    world.reset_world()
    assert world.steps == 200
    assert robot.base_pose()[0] == pytest.approx(SPAWN[0], abs=1e-6)
    assert robot.base_twist() == ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0))


def test_several_robots_with_their_namespaces(world):
    a = world.spawn('a', GURDY, pose=((0, 0, 0.2), (0, 0, 0)))
    b = world.spawn('b', with_robot_namespace(GURDY, '/second'), pose=((1, 0, 0.2), (0, 0, 0)))
    # as Gazebo: the spawn's namespace goes only to plugins without one (Gurdy's all have one)
    c = world.spawn('c', GURDY, namespace='/third', pose=((2, 0, 0.2), (0, 0, 0)))
    assert list(world.models) == ['ground_plane', 'a', 'b', 'c']
    assert (a.namespace, b.namespace, c.namespace) == ('/gurdy', '/second', '/gurdy')
    assert b.gazebo.imus[0].robot_namespace == '/second'
    for _ in range(100):
        world.step()
    assert a.base_pose()[0][0] == pytest.approx(0.0, abs=1e-3)
    assert b.base_pose()[0][0] == pytest.approx(1.0, abs=1e-3)


def test_set_base_pose_and_twist_round_trip(world):
    robot = world.spawn('gurdy', GURDY)
    q = sim_math.quaternion_from_rpy(0.3, -0.2, 2.0)
    robot.set_base_pose((1.0, 2.0, 0.5), q)
    robot.set_base_twist((0.1, 0.2, 0.3), (0.4, 0.5, 0.6))
    assert robot.base_pose()[0] == pytest.approx((1.0, 2.0, 0.5))
    assert robot.base_pose()[1] == pytest.approx(q)
    lin, ang = robot.base_twist()
    assert lin == pytest.approx((0.1, 0.2, 0.3)) and ang == pytest.approx((0.4, 0.5, 0.6))
    with pytest.raises(GurdyError, match='twist must be finite'):
        robot.set_base_twist((math.nan, 0, 0), (0, 0, 0))


def test_root_inertial_offset_is_converted():
    """A root link whose inertial origin is not the identity: poses and twists stay those of the
    link frame (pybullet's base frame is the inertial one)."""
    xml = ('<robot name="o"><link name="base"><inertial><origin xyz="0.1 0.05 0" rpy="0 0 0.5"/>'
           '<mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/>'
           '</inertial></link></robot>')
    w = World(gravity=(0, 0, 0))
    try:
        robot = w.spawn('o', xml, pose=((0, 0, 1), (0, 0, 0)))
        assert robot.base_pose()[0] == pytest.approx((0, 0, 1), abs=1e-6)
        robot.set_base_twist((0.2, 0, 0), (0, 0, 3.0))
        assert robot.base_twist()[0] == pytest.approx((0.2, 0, 0), abs=1e-6)
        for _ in range(100):
            w.step()
        p0 = robot.base_pose()[0]
        w.step()
        lin, ang = robot.base_twist()
        w.step()
        p2 = robot.base_pose()[0]
        # the link origin's velocity (not the centre of mass's): central difference of its pose
        fd = [(b - a) / (2 * w.time_step) for a, b in zip(p0, p2)]
        assert lin == pytest.approx(fd, abs=2e-3) and ang[2] == pytest.approx(3.0)
        v_com = p.getBaseVelocity(robot.body_id, physicsClientId=w.client)[0]
        # |v_com - v_origin| = |w x r| = 3 rad/s * 0.1118 m: the two really differ here
        assert math.dist(v_com, lin) == pytest.approx(3.0 * math.hypot(0.1, 0.05), rel=1e-3)
    finally:
        w.close()
