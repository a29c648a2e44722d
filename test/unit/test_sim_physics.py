"""Gurdy's physical behaviour in the simulator, with the course's controllers (effort
JointPositionController, pid p 3 i 1 d 0) on urdf/gurdy.urdf: standing drift, step responses,
the joint mover's init and hop sequence, determinism."""
import pybullet as p
import pytest

from my_gurdy_description.bench.rig import (GurdyRig, hop_session, standing_drift, step_cases,
                                            step_response, with_joint_friction)
from my_gurdy_description.resources import gurdy_urdf_text

URDF = gurdy_urdf_text()
ROLES = {'upper': ['head_upperlegM%d_joint' % n for n in (1, 2, 3)],
         'lower': ['upperlegM%d_lowerlegM%d_joint' % (n, n) for n in (1, 2, 3)]}
UPPER, LOWER = ROLES['upper'], ROLES['lower']


def test_stands_on_its_three_feet_without_creeping_or_turning():
    """Bullet's friction is velocity-level only: without its friction anchor the feet creep and
    Gurdy standing still turned ~0.5 deg per minute (5 deg per 10 min). Over one minute: under
    0.05 deg of yaw (the reliability run's 0.5 deg per 10 min) and 0.5 mm of creep; measured
    0.06 mm and 0.00000 deg (GurdyRig, 2 s settle, then base_pose every 30 s)."""
    horizontal, vertical, tilt, yaw = standing_drift(60.0)
    assert horizontal < 0.5 and abs(vertical) < 5.0 and tilt < 1.0, (horizontal, vertical, tilt)
    assert abs(yaw) < 0.05, yaw


def test_default_spawn_height_lands_on_the_feet():
    rig = GurdyRig()
    try:
        rig.run(1.0)
        contacts = p.getContactPoints(rig.robot.body_id, rig.world.ground_id,
                                      physicsClientId=rig.world.client)
        names = {v: k for k, v in rig.robot.link_index.items()}
        assert sorted({names[c[3]] for c in contacts}) == ['footM1_link', 'footM2_link',
                                                           'footM3_link']
        assert sum(c[9] for c in contacts) == pytest.approx(0.1 * 9.8, rel=0.02)
        # soft feet (kp 1000, kd 1000, ERP/CFM as ODE): a spring-damper, each foot sinks
        # weight/3/kp = 0.33 mm at rest, approached with a time constant of about kd/kp = 1 s
        assert all(0.00005 < -c[8] < 0.0006 for c in contacts)
        rig.run(7.0)
        contacts = p.getContactPoints(rig.robot.body_id, rig.world.ground_id,
                                      physicsClientId=rig.world.client)
        mean_depth = -sum(c[8] for c in contacts) / len(contacts)
        assert mean_depth == pytest.approx(0.1 * 9.8 / 3 / 1000.0, rel=0.25)
    finally:
        rig.close()


def test_the_rig_moves_the_movers_roles():
    rig = GurdyRig()
    try:
        assert {k: list(v) for k, v in rig.planner().roles.items()} == ROLES
    finally:
        rig.close()


@pytest.mark.parametrize('label', list(step_cases(ROLES)))
def test_step_responses_arrive_within_half_a_second(label):
    move, held = step_response(step_cases(ROLES)[label], hold=0.5)
    assert move.arrived and move.duration <= 0.5, move.describe()
    assert held < 0.1        # and holds it


def check_session(session, max_move):
    init, hops, upright, upside_down, _ = session
    moves = init + hops
    assert all(m.arrived for m in moves)
    assert max(m.duration for m in moves) <= max_move, [round(m.duration, 3) for m in moves]
    assert not upside_down
    return upright


def test_course_hop_with_servo_friction():
    """15 hops for c = 0.2, 0.45, 0.7 with <dynamics friction="0.05"/> on the joints (the
    servo friction recommended for the URDF; the simulator honours URDF <dynamics>)."""
    xml = URDF if '<dynamics' in URDF else with_joint_friction(URDF)
    for c in (0.2, 0.45, 0.7):
        upright = check_session(hop_session(15, change=c, urdf_xml=xml), 0.5)
        assert upright >= 0.95, (c, upright)


def test_course_hop_without_joint_friction_keeps_going():
    """The URDF as it is (no <dynamics>): faithful Gazebo semantics. Every move still arrives
    and Gurdy never ends upside down; the slowest move (lower legs lifting the body from lying
    flat) takes ~0.58 s and the upright share drops for large c (see the report)."""
    for c in (0.2, 0.7):
        check_session(hop_session(15, change=c, urdf_xml=URDF), 1.0)


def trajectory(rig, steps=1500):
    rig.command({**{j: -1.2 for j in UPPER}, **{j: -1.0 for j in LOWER}})
    out = []
    for _ in range(steps // 10):
        rig.sim.step(10)
        pos, q = rig.robot.base_pose()
        out.append((rig.world.steps, pos, q) + tuple(j.position for j in rig.robot.joints.values()))
    return out


def test_bit_identical_in_two_fresh_worlds_and_after_reset_simulation():
    a, b = GurdyRig(), GurdyRig()
    try:
        first = trajectory(a)
        assert first == trajectory(b)
        a.world.reset_simulation()
        a.restart_controllers()
        assert trajectory(a) == first
    finally:
        a.close()
        b.close()
