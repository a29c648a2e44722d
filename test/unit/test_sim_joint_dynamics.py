"""Joint damping, springs and friction as Gazebo's ODE applies them (sim/joint_dynamics.py),
against closed forms: a pendulum's damped decay, a joint spring's period, Coulomb stiction."""
import math

import numpy as np
import pybullet as p
import pytest

from my_gurdy_description.bench.rig import GurdyRig, with_joint_dynamics
from my_gurdy_description.resources import gurdy_urdf_text
from my_gurdy_description.sim.world import World

G = 9.8
IMPLICIT = '<implicitSpringDamper>true</implicitSpringDamper>'


def pendulum(damping=0.0, friction=0.0, mass=1.0, length=1.0, tags=''):
    """A point mass on a massless arm, hinged about y at the fixed base (inertia m l^2)."""
    return ('<robot name="pendulum"><link name="base"/><link name="arm"><inertial>'
            '<origin xyz="0 0 -%r"/><mass value="%r"/><inertia ixx="1e-12" iyy="1e-12" '
            'izz="1e-12" ixy="0" ixz="0" iyz="0"/></inertial></link>'
            '<joint name="j" type="continuous"><parent link="base"/><child link="arm"/>'
            '<axis xyz="0 1 0"/><dynamics damping="%r" friction="%r"/></joint>'
            '<gazebo reference="j">%s</gazebo></robot>'
            % (length, mass, damping, friction, tags))


def swing(xml, q0, seconds, gravity=(0.0, 0.0, -G)):
    """Joint angle after every step of a pendulum released at rest from q0."""
    world = World(ground=False, gravity=gravity)
    try:
        robot = world.spawn('p', xml, pose=((0, 0, 2), (0, 0, 0)), static=True,
                            joint_positions={'j': q0})
        index = robot.joint_index['j']
        out = []
        for _ in range(int(round(seconds / world.time_step))):
            world.step()
            out.append(p.getJointState(robot.body_id, index, physicsClientId=world.client)[0])
        return np.array(out), world.time_step
    finally:
        world.close()


def damped_small_angle(q0, b, inertia, stiffness, t):
    """Closed form of I q'' + b q' + K q = 0 from rest at q0 (under-, critically, overdamped)."""
    w0 = math.sqrt(stiffness / inertia)
    z = b / (2.0 * inertia * w0)
    if z < 1.0:
        wd = w0 * math.sqrt(1.0 - z * z)
        return q0 * np.exp(-b * t / (2 * inertia)) * (np.cos(wd * t) + z * w0 / wd * np.sin(wd * t))
    r1, r2 = -w0 * (z - math.sqrt(z * z - 1.0)), -w0 * (z + math.sqrt(z * z - 1.0))
    a = q0 * r2 / (r2 - r1)
    return a * np.exp(r1 * t) + (q0 - a) * np.exp(r2 * t)


@pytest.mark.parametrize('mass, length, damping', [
    (1.0, 1.0, 0.001), (1.0, 1.0, 0.1), (1.0, 1.0, 1.0), (1.0, 1.0, 10.0), (1.0, 1.0, 100.0),
    (0.01, 0.1, 0.2),       # I = 1e-4 kg m^2: dt b / I = 2, where explicit damping diverges
])
def test_implicit_damping_follows_the_damped_pendulum(mass, length, damping):
    q0, inertia = 0.05, mass * length ** 2
    q, dt = swing(pendulum(damping, mass=mass, length=length, tags=IMPLICIT), q0, 2.5)
    t = dt * np.arange(1, len(q) + 1)
    expected = damped_small_angle(q0, damping, inertia, mass * G * length, t)
    assert np.max(np.abs(q - expected)) < 0.02 * q0
    if damping < 0.5 * math.sqrt(mass * G * length * inertia):
        # well underdamped: the envelope exp(-b t / (2 I)), at the last peak
        peaks = [k for k in range(1, len(q) - 1) if q[k - 1] < q[k] >= q[k + 1]]
        rate = -math.log(q[peaks[-1]] / q0) / t[peaks[-1]]
        assert rate == pytest.approx(damping / (2 * inertia), rel=0.02)


@pytest.mark.parametrize('stiffness, implicit', [(0.1, True), (10.0, True), (100.0, True),
                                                 (10.0, False)])
def test_a_joint_spring_has_the_period_of_its_stiffness(stiffness, implicit):
    inertia, reference = 0.01, 0.2
    tags = '<springStiffness>%r</springStiffness><springReference>%r</springReference>' % (
        stiffness, reference) + (IMPLICIT if implicit else '')
    period = 2 * math.pi * math.sqrt(inertia / stiffness)
    q, dt = swing(pendulum(mass=0.01, length=1.0, tags=tags), reference + 0.1, 2.5 * period,
                  gravity=(0, 0, 0))
    x = q - reference
    down = [k for k in range(1, len(x)) if x[k - 1] > 0 >= x[k]]
    assert len(down) >= 2
    assert (down[-1] - down[0]) * dt / (len(down) - 1) == pytest.approx(period, rel=0.02)


def test_an_implicit_spring_is_stable_at_any_stiffness():
    tags = '<springStiffness>1e9</springStiffness>' + IMPLICIT     # dt^2 k / I = 1e5
    q, _ = swing(pendulum(mass=0.01, length=1.0, tags=tags), 0.1, 0.05, gravity=(0, 0, 0))
    assert np.all(np.abs(q) <= 0.1) and abs(q[-1]) < 1e-3


def test_explicit_damping_is_the_explicit_rule_without_the_flag():
    """ODE's explicit damping: v' = v (1 - dt b / I) per step, diverging beyond dt b / I = 2."""
    world = World(ground=False, gravity=(0, 0, 0))
    try:
        robot = world.spawn('p', pendulum(0.3, mass=0.01, length=0.1), static=True)
        index = robot.joint_index['j']
        p.resetJointState(robot.body_id, index, 0.0, 1.0, physicsClientId=world.client)
        speeds = []
        for _ in range(3):
            world.step()
            speeds.append(p.getJointState(robot.body_id, index,
                                          physicsClientId=world.client)[1])
        factor = 1.0 - world.time_step * 0.3 / 1e-4          # -2
        assert speeds == pytest.approx([factor, factor ** 2, factor ** 3], rel=1e-6)
        assert robot.dynamics.unstable_joints()[0][0] == 'j'
    finally:
        world.close()


@pytest.mark.parametrize('tags', ['', IMPLICIT])
def test_coulomb_friction_holds_below_and_slips_above_its_torque(tags):
    # gravity torque at 0.3 rad: 0.01 kg * 9.8 * 0.1 m * sin 0.3 = 2.9e-3 N m
    held, _ = swing(pendulum(0.001, friction=0.004, mass=0.01, length=0.1, tags=tags), 0.3, 0.3)
    assert abs(held[-1] - 0.3) < 1e-6
    slips, _ = swing(pendulum(0.001, friction=0.002, mass=0.01, length=0.1, tags=tags), 0.3, 0.3)
    assert slips[-1] < 0.25


def test_set_joint_damping_takes_the_joints_way():
    """gazebo set_joint_properties: a new damping, implicit on a flagged joint (stable at any
    value), pybullet's explicit jointDamping on the others."""
    world = World(ground=False, gravity=(0, 0, 0))
    try:
        flagged = world.spawn('f', pendulum(0.0, mass=0.01, length=0.1, tags=IMPLICIT),
                              static=True)
        plain = world.spawn('e', pendulum(0.0, mass=0.01, length=0.1), static=True)
        flagged.set_joint_damping('j', 50.0)
        plain.set_joint_damping('j', 1e-3)
        cid = world.client
        for robot in (flagged, plain):
            p.resetJointState(robot.body_id, 0, 0.0, 1.0, physicsClientId=cid)
        world.step()
        v_flagged = p.getJointState(flagged.body_id, 0, physicsClientId=cid)[1]
        v_plain = p.getJointState(plain.body_id, 0, physicsClientId=cid)[1]
        assert v_flagged == pytest.approx(1.0 / (1.0 + 1e-3 * 50.0 / 1e-4), rel=1e-3)
        assert v_plain == pytest.approx(1.0 - 1e-3 * 1e-3 / 1e-4, rel=1e-6)
    finally:
        world.close()


def user_gurdy(implicit):
    """Gurdy as a user's package has it: damping 0.2, friction 0.01 on every moving joint."""
    return with_joint_dynamics(gurdy_urdf_text(), 0.2, 0.01, implicit)


def test_gurdy_with_implicit_leg_damping_holds_a_crouch_after_a_reset():
    """A gym-style reset (world back to the spawn state, controllers restarted) and the crouch
    commanded: explicit damping 0.2 on these light legs (dt b / I ~ 5) would diverge."""
    rig = GurdyRig(urdf_xml=user_gurdy(True))
    try:
        crouch = {j: -1.55 if j.startswith('head_') else -2.45 for j in rig.controllers}
        rig.command(crouch)
        rig.run(0.5)
        rig.world.reset_world()
        rig.restart_controllers()
        rig.command(crouch)
        rig.run(0.5)
        fastest = 0.0
        for _ in range(50):
            rig.run(0.01)
            fastest = max([fastest] + [abs(j.velocity) for j in rig.robot.joints.values()])
        print(fastest, rig.errors(crouch))
        assert fastest < 5.0 and rig.sim.guard.restores == 0
        assert max(abs(e) for e in rig.errors(crouch).values()) < 0.2
    finally:
        rig.close()


def test_a_model_without_springs_or_implicit_dampers_adds_nothing_to_the_step():
    world = World()
    try:
        world.spawn('plain', with_joint_dynamics(gurdy_urdf_text(), 0.2, 0.01, implicit=False))
        assert world._dynamics == []
        world.spawn('flagged', user_gurdy(True), pose=((1, 0, 0.2), (0, 0, 0)))
        assert [d.robot.name for d in world._dynamics] == ['flagged']
        world.delete('flagged')
        assert world._dynamics == []
    finally:
        world.close()
