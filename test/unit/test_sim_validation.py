"""State-setting validation (poses, twists, joint positions) and the stepping loop's guard
against non-finite physics state, on the real pybullet world (no ROS)."""
import logging
import math

import pybullet as p
import pytest

from my_gurdy_description.errors import GurdyError
from my_gurdy_description.sim.guard import SNAPSHOT_EVERY
from my_gurdy_description.bench.rig import DEFAULT_SPAWN_Z
from my_gurdy_description.sim.simulation import Simulation
from my_gurdy_description.sim.world import World

from repo_paths import COURSE_FIXTURE

with open(COURSE_FIXTURE) as f:
    GURDY = f.read()
HIP = 'head_upperlegM1_joint'          # limits [-1.55, 0]


def spawn(world, name='gurdy', x=0.0, **kw):
    return world.spawn(name, GURDY, pose=((x, 0.0, DEFAULT_SPAWN_Z), (0.0, 0.0, 0.0)), **kw)


def state(robot):
    return robot.base_pose(), robot.base_twist(), robot.joint_positions()


@pytest.fixture
def world():
    w = World()
    yield w
    w.close()


@pytest.mark.parametrize('linear, angular, message', [
    ((1e300, 0, 0), (0, 0, 0), r"linear velocity x = 1e\+300 m/s is beyond the simulator's "
                               r"bound \+-1000 m/s"),
    ((0, 0, -1001), (0, 0, 0), 'linear velocity z = -1001 m/s is beyond'),
    ((0, 0, 0), (0, 2e3, 0), 'angular velocity y = 2000 rad/s is beyond'),
    ((math.inf, 0, 0), (0, 0, 0), 'twist must be finite'),
])
def test_a_refused_twist_changes_nothing(world, linear, angular, message):
    robot = spawn(world)
    before = state(robot)
    with pytest.raises(GurdyError, match=message):
        robot.set_base_state((1.0, 2.0, 0.5), (0, 0, 0, 1), linear, angular)
    assert state(robot) == before          # the pose was not applied either
    with pytest.raises(GurdyError, match=message):
        robot.set_base_twist(linear, angular)
    assert state(robot) == before


def test_a_twist_at_the_bound_is_applied_as_set(world):
    robot = spawn(world)
    robot.set_base_state((0.0, 0.0, 500.0), (0, 0, 0, 1), (1000.0, 0, 0), (0, 0, -1000.0))
    lin, ang = robot.base_twist()
    assert lin[0] == pytest.approx(1000.0) and ang[2] == pytest.approx(-1000.0)


def test_a_pose_beyond_the_bound_is_refused(world):
    robot = spawn(world)
    before = state(robot)
    with pytest.raises(GurdyError, match=r"position x = 1e\+12 m is beyond the simulator's "
                                         r"bound \+-100000 m"):
        robot.set_base_pose((1e12, 0, 0.2), (0, 0, 0))
    assert state(robot) == before
    with pytest.raises(GurdyError, match='position z = -200000 m is beyond'):
        spawn(world, 'g2', joint_positions=None).set_base_pose((0, 0, -2e5), (0, 0, 0))
    with pytest.raises(GurdyError, match='position y = 1e\\+06 m is beyond'):
        world.spawn('g3', GURDY, pose=((0, 1e6, 0.2), (0, 0, 0)))
    assert 'g3' not in world.models


def test_joint_positions_outside_the_limits_are_refused(world):
    robot = spawn(world)
    before = robot.joint_positions()
    with pytest.raises(GurdyError, match=r"joint 'head_upperlegM1_joint' position 100 is "
                                         r"outside its limits \[-1.55, 0\]"):
        robot.set_joint_positions({'upperlegM1_lowerlegM1_joint': -1.0, HIP: 100.0})
    assert robot.joint_positions() == before      # not even the valid one moved
    with pytest.raises(GurdyError, match='must be finite'):
        robot.set_joint_positions({HIP: math.nan})
    robot.set_joint_positions({HIP: -1.55})         # the limit itself is fine
    assert robot.joint_positions()[HIP] == pytest.approx(-1.55)
    with pytest.raises(GurdyError, match="position 0.5 is outside its limits"):
        spawn(world, 'g2', x=1.0, joint_positions={HIP: 0.5})
    assert 'g2' not in world.models


def test_setters_emit_set_state(world):
    robot = spawn(world)
    events = []
    world.subscribe(lambda event, r: events.append((event, r and r.name)))
    robot.set_base_pose((0, 0, 0.2), (0, 0, 0))
    robot.set_base_state((0, 0, 0.2), (0, 0, 0, 1), (0, 0, 0), (0, 0, 0))
    robot.set_joint_positions({HIP: -0.5})
    assert events == [('set_state', 'gurdy')] * 3


# ------------------------------------------------------------------------------------ the guard
def blow_up(robot, joint=HIP):
    """What an absurd effort does in one step: a joint velocity beyond any double's range."""
    p.resetJointState(robot.body_id, robot.joint_index[joint], 0.0, 1e300,
                      physicsClientId=robot.client)


def finite(robot):
    (pos, q), (lin, ang) = robot.base_pose(), robot.base_twist()
    return all(math.isfinite(v) for v in pos + q + lin + ang + tuple(
        robot.joint_positions().values()))


def test_the_guard_restores_only_the_broken_model(world, caplog):
    sim = Simulation(world)
    a, b = spawn(world, 'a'), spawn(world, 'b', x=1.0)
    sim.add_robot(a)
    sim.add_robot(b)
    events = []
    world.subscribe(lambda event, r: events.append((event, r and r.name)))
    sim.step(120)                     # kept states at steps 50 and 100
    sim.step(10)
    b_before = state(b)
    blow_up(a)
    with caplog.at_level(logging.ERROR):
        sim.step(1)
    assert finite(a) and sim.guard.restores == 1
    assert events == [('restore', 'a')]
    text = caplog.text
    assert "model 'a': non-finite physics state at t = 0.131 s (base_link, " in text
    assert 'head_upperlegM1_joint' in text and 'restored to its state at t = 0.100 s' in text
    # b ran on untouched: one step, as in a world where nothing happened to a
    ref_world = World()
    try:
        ref_sim = Simulation(ref_world)
        ra, rb = spawn(ref_world, 'a'), spawn(ref_world, 'b', x=1.0)
        ref_sim.add_robot(ra)
        ref_sim.add_robot(rb)
        ref_sim.step(131)
        assert abs(b.base_pose()[0][2] - rb.base_pose()[0][2]) < 1e-6
    finally:
        ref_world.close()
    assert b_before != state(b)       # and it moved on (the world stepped)
    sim.step(500)
    assert finite(a) and finite(b) and sim.guard.restores == 1


def test_the_guard_restores_the_state_kept_last(world):
    sim = Simulation(world)
    robot = spawn(world)
    sim.add_robot(robot)
    sim.step(SNAPSHOT_EVERY * 2)      # a state kept at this step
    kept = p.getBasePositionAndOrientation(robot.body_id, physicsClientId=world.client)
    blow_up(robot)
    # restore happens after the step that produced the NaN: the robot is exactly where it was
    world.step()
    sim.guard.check()
    pos, q = p.getBasePositionAndOrientation(robot.body_id, physicsClientId=world.client)
    assert pos == pytest.approx(kept[0], abs=1e-12) and q == pytest.approx(kept[1], abs=1e-12)


def test_the_guard_keeps_the_state_a_service_set(world):
    sim = Simulation(world)
    robot = spawn(world)
    sim.add_robot(robot)
    sim.step(SNAPSHOT_EVERY + 5)
    robot.set_base_pose((2.0, 0.0, 0.3), (0, 0, 0))
    sim.step(1)
    blow_up(robot)
    sim.step(1)
    assert finite(robot)
    assert robot.base_pose()[0][0] == pytest.approx(2.0, abs=1e-3)   # not the older state


def test_repeated_blow_ups_are_reported_once_per_second(world, caplog):
    sim = Simulation(world)
    robot = spawn(world)
    sim.add_robot(robot)
    with caplog.at_level(logging.ERROR):
        for _ in range(5):
            blow_up(robot)
            sim.step(100)
        blow_up(robot)
        sim.step(600)
        blow_up(robot)
        sim.step(1)
    lines = [r.getMessage() for r in caplog.records if 'non-finite' in r.getMessage()]
    assert sim.guard.restores == 7 and len(lines) == 2
    assert lines[1].endswith('(5 more restores since the last report)')
    assert finite(robot)


def test_the_guard_restores_a_controlled_model_from_its_joint_read(world):
    sim = Simulation(world)
    robot = spawn(world)
    seen = []
    sim.add_control(robot, lambda t, period: seen.append(
        tuple(j.velocity for j in robot.joints.values() if j.interface == 'effort')))
    sim.step(SNAPSHOT_EVERY * 2 + 3)
    blow_up(robot)       # between two steps, behind the World's back: the step after it blows up
    sim.step(1)
    assert sim.guard.restores == 1 and finite(robot)
    sim.step(5)
    assert all(math.isfinite(v) for velocities in seen for v in velocities)


# ------------------------------------------------------------ unphysical while finite, restores
BOX = ('<robot name="box"><link name="box"><inertial><mass value="1"/><inertia ixx="0.01" '
       'iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial><collision><geometry>'
       '<box size="0.2 0.2 0.2"/></geometry></collision></link></robot>')


def test_explicit_damping_beyond_its_bound_is_caught_at_the_step_with_its_cause(caplog):
    from test_sim_joint_dynamics import user_gurdy
    from my_gurdy_description.bench.rig import GurdyRig
    rig = GurdyRig(urdf_xml=user_gurdy(False))       # damping 0.2, no <implicitSpringDamper>
    try:
        robot, cid = rig.robot, rig.world.client
        idx = list(robot.joint_index.values())
        rig.command({j: -1.55 if j.startswith('head_') else -2.45 for j in rig.controllers})
        run = longest = 0                # consecutive steps with a joint beyond 100 rad/s
        with caplog.at_level(logging.ERROR):
            for _ in range(400):
                rig.sim.step(1)
                fast = any(abs(s[1]) > 100.0 for s in p.getJointStates(
                    robot.body_id, idx, physicsClientId=cid))
                run = run + 1 if fast else 0
                longest = max(longest, run)
        # restored at pybullet's clamp, or after JOINT_SPEED_PERSIST (10 steps) at the latest
        assert rig.sim.guard.restores >= 1 and longest <= 10
        line = next(r.getMessage() for r in caplog.records if 'unphysical' in r.getMessage())
        assert line.startswith("model 'gurdy': unphysical joint speed at t = ")
        assert "explicit damping 0.2 is beyond its stable bound at this step" in line
        assert '<implicitSpringDamper>true</implicitSpringDamper>' in line
    finally:
        rig.close()


def test_a_base_too_fast_or_too_far_is_restored(world, caplog):
    sim = Simulation(world)
    box = world.spawn('box', BOX, pose=((0, 0, 0.1), (0, 0, 0)))
    other = world.spawn('other', BOX, pose=((0, 1.0, 0.1), (0, 0, 0)))
    sim.add_robot(box)
    sim.step(SNAPSHOT_EVERY + 1)
    kept = box.base_pose()[0]
    with caplog.at_level(logging.ERROR):
        p.applyExternalForce(box.body_id, -1, (3e4, 0, 0), (0, 0, 0.1), p.WORLD_FRAME,
                             physicsClientId=world.client)           # 30 m/s in one step
        sim.step(1)
        assert sim.guard.restores == 1 and box.base_pose()[0] == pytest.approx(kept, abs=1e-6)
        # moved 11 m behind the World's back (no service): travel, found at the next snapshot
        p.resetBasePositionAndOrientation(other.body_id, (11.0, 1.0, 0.1), (0, 0, 0, 1),
                                          physicsClientId=world.client)
        sim.step(SNAPSHOT_EVERY)
    assert sim.guard.restores == 2 and other.base_pose()[0][0] < 1.0
    text = caplog.text
    assert "model 'box': unphysical base speed at t = 0.052 s (box (29.99 m/s > 20 m/s)); " \
        "restored to its state at t = 0.050 s" in text
    assert "model 'other': unphysical travel at t = 0.100 s (box (11 m in 0.1 s > 10 m in " \
        "0.1 s))" in text


def test_a_state_a_service_sets_is_kept_even_beyond_the_bounds(world):
    sim = Simulation(world)
    box = world.spawn('box', BOX, pose=((0, 0, 0.1), (0, 0, 0)))
    sim.add_robot(box)
    sim.step(10)
    box.set_base_state((0.0, 0.0, 30.0), (0, 0, 0), (40.0, 0.0, 0.0), (0, 0, 0))
    sim.step(3 * SNAPSHOT_EVERY)
    box.set_base_pose((50.0, 0.0, 0.1), (0, 0, 0))       # a teleport is no travel
    sim.step(3 * SNAPSHOT_EVERY)
    assert sim.guard.restores == 0 and box.base_pose()[0][0] > 49.0


def test_a_restore_leaves_the_other_models_as_they_would_have_been():
    """A box driven to NaN (as /gazebo/apply_body_wrench with an overflowing reference point
    does): restored; two robots beside it run exactly as in a world without the fault."""
    def run(fault):
        world = World()
        try:
            sim = Simulation(world)
            robots = [spawn(world, 'a'), spawn(world, 'b', x=1.0)]
            box = world.spawn('box', BOX, pose=((0, 1.0, 0.1), (0, 0, 0)))
            for model in robots + [box]:
                sim.add_robot(model)
            sim.step(120)
            if fault:
                p.applyExternalForce(box.body_id, -1, (1e308, 1e308, 1e308), (1e300, 0, 0),
                                     p.WORLD_FRAME, physicsClientId=world.client)
            track = []
            for _ in range(400):
                sim.step(1)
                track.append([r.base_pose()[0] for r in robots] + [box.base_pose()[0]])
            return track, sim.guard.restores
        finally:
            world.close()
    clean, none = run(False)
    faulty, restores = run(True)
    assert none == 0 and restores == 1
    assert [t[:2] for t in faulty] == [t[:2] for t in clean]      # bit for bit
    assert faulty[-1][2] == pytest.approx(clean[-1][2], abs=1e-3)  # the box back, at rest
    assert min(t[0][2] for t in faulty) > 0.05                     # and nobody fell through


def test_a_reset_starts_the_report_throttle_afresh(world, caplog):
    sim = Simulation(world)
    robot = spawn(world)
    sim.add_robot(robot)
    with caplog.at_level(logging.ERROR):
        sim.step(1500)
        blow_up(robot)
        sim.step(1)                       # reported at t = 1.501 s
        world.reset_simulation()          # time back to 0
        sim.step(200)
        blow_up(robot)
        sim.step(1)                       # t = 0.201 s: reported too
    lines = [r.getMessage() for r in caplog.records if 'non-finite' in r.getMessage()]
    assert len(lines) == 2 and 't = 0.201 s' in lines[1]


def test_a_controlled_models_base_is_tested_at_the_next_kept_state(world, caplog):
    """A model whose joints the loop reads every step has its base tested every SNAPSHOT_EVERY
    steps: restored to the same kept state as a test at every step would have."""
    sim = Simulation(world)
    robot = spawn(world)
    sim.add_control(robot, lambda t, period: None)
    sim.step(SNAPSHOT_EVERY * 3)                 # a kept state, at t = 0.150 s
    kept = p.getBasePositionAndOrientation(robot.body_id, physicsClientId=world.client)
    p.resetBaseVelocity(robot.body_id, (0, 0, 25.0), (0, 0, 0), physicsClientId=world.client)
    with caplog.at_level(logging.ERROR):
        sim.step(SNAPSHOT_EVERY - 1)
        assert sim.guard.restores == 0
        sim.step(1)
    assert sim.guard.restores == 1 and "unphysical base speed at t = 0.200 s" in caplog.text
    pos = p.getBasePositionAndOrientation(robot.body_id, physicsClientId=world.client)[0]
    assert pos == pytest.approx(kept[0], abs=1e-9)


def test_a_light_joints_brief_burst_of_speed_is_no_blow_up():
    """The yaw_joints variant's hips (2.2e-6 kg m^2 behind a 1 N m servo) pass 100 rad/s for a
    few steps moving 0.5 rad: neither restored nor reported."""
    from my_gurdy_description.description.generate import run_xacro
    from my_gurdy_description.resources import resource
    from my_gurdy_description.bench.rig import GurdyRig
    rig = GurdyRig(urdf_xml=run_xacro(resource('urdf', 'gurdy.urdf.xacro'),
                                      {'yaw_joints': 'true'}))
    try:
        yaw = {j: 0.5 for j in rig.controllers if j.endswith('_yaw_joint')}
        rig.run(0.5)
        rig.command(yaw)
        top = 0.0
        for _ in range(100):
            rig.sim.step(1)
            top = max([top] + [abs(rig.robot.joints[j].velocity) for j in yaw])
        assert top > 100.0 and rig.sim.guard.restores == 0
        assert max(abs(e) for e in rig.errors(yaw).values()) < 0.1
    finally:
        rig.close()


def test_broken_again_from_the_same_kept_state_it_is_restored_at_rest(world, caplog):
    sim = Simulation(world)
    box = world.spawn('box', BOX, pose=((0, 0, 3.0), (0, 0, 0)))
    sim.add_robot(box)
    sim.step(SNAPSHOT_EVERY - 1)
    p.resetBaseVelocity(box.body_id, (5.0, 0.0, 0.0), (0, 0, 0), physicsClientId=world.client)
    sim.step(1)                                     # kept, flying at 5 m/s
    kick = lambda: p.applyExternalForce(box.body_id, -1, (3e4, 0, 0), (0, 0, 0),
                                        p.WORLD_FRAME, physicsClientId=world.client)
    with caplog.at_level(logging.ERROR):
        kick()
        sim.step(1)
        first = box.base_twist()[0][0]
        kick()
        sim.step(1)
        second = box.base_twist()[0][0]
    assert sim.guard.restores == 2
    assert first == pytest.approx(5.0, abs=0.01)    # the kept motion, as it was
    assert second == 0.0                            # the same state again: at rest
    assert box.base_pose()[0][2] == pytest.approx(3.0, abs=0.05)
