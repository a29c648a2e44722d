"""apply_body_wrench / apply_joint_effort jobs on the real physics: impulse = F t, timing,
SetForce-style replacement, additive and truncated efforts; time-step changes."""
import pybullet as p
import pytest

from my_gurdy_description.gazebo.forces import (EffortJob, ForceJobs, WrenchJob,
                                                rigid_cluster, wrench_in_frame)
from my_gurdy_description.sim import sdf
from my_gurdy_description.sim.simulation import Simulation
from my_gurdy_description.sim.world import World
from my_gurdy_description import sim_math

from repo_paths import COURSE_FIXTURE

MS = 1000000       # ns
BOX = '''<sdf version="1.6"><model name="box"><link name="link">
  <inertial><mass>2.0</mass><inertia><ixx>0.01</ixx><iyy>0.02</iyy><izz>0.03</izz></inertia>
  </inertial><collision name="c"><geometry><box><size>0.1 0.1 0.1</size></box></geometry>
  </collision></link></model></sdf>'''
with open(COURSE_FIXTURE) as f:
    GURDY = f.read()


@pytest.fixture
def weightless():
    """A world without gravity or ground, its Simulation, and its jobs applied every step."""
    world = World(gravity=(0.0, 0.0, 0.0), ground=False)
    sim, jobs = Simulation(world), ForceJobs()

    def attach(model):
        sim.add_control(model, lambda t, dt: jobs.step(model, world.time_ns + MS),
                        world.time_step)
    yield world, sim, jobs, attach
    world.close()


def box(world, name='box', z=1.0):
    m = sdf.model_from_text(BOX, name, outer=((0.0, 0.0, z), (0.0, 0.0, 0.0, 1.0)))
    return world.spawn(name, m.to_urdf(), pose=m.pose)


def test_one_newton_for_a_tenth_of_a_second_gives_f_t_over_m(weightless):
    world, sim, jobs, attach = weightless
    b = box(world)
    attach(b)
    jobs.add(WrenchJob(b, 'link', (1.0, 0.0, 0.0), (0.0, 0.0, 0.3), world.time_ns, 100 * MS))
    sim.run(0.5)
    lin, ang = b.base_twist()
    assert lin[0] == pytest.approx(1.0 * 0.1 / 2.0, rel=1e-3)       # F t / m
    assert ang[2] == pytest.approx(0.3 * 0.1 / 0.03, rel=1e-3)      # tau t / izz
    assert jobs.wrenches == []                                       # expired, dropped


def system_com(model):
    cid, body, total, weighted = model.client, model.body_id, 0.0, 0.0
    for index in model.link_index.values():
        mass = p.getDynamicsInfo(body, index, physicsClientId=cid)[0]
        com = p.getBasePositionAndOrientation(body, physicsClientId=cid)[0] if index == -1 \
            else p.getLinkState(body, index, computeForwardKinematics=1, physicsClientId=cid)[0]
        total += mass
        weighted += mass * com[2]
    return weighted / total, total


def test_gurdy_base_link_push_changes_the_centre_of_mass_velocity_by_f_t_over_m(weightless):
    world, sim, jobs, attach = weightless
    g = world.spawn('gurdy', GURDY, pose=((0.0, 0.0, 1.0), (0.0, 0.0, 0.0)))
    attach(g)
    cluster = rigid_cluster(g, 'base_link')          # base_link + head_link: one body in Gazebo
    assert sorted(cluster) == sorted([g.link_index['base_link'], g.link_index['head_link']])
    # upwards: through the centre of mass of the three-legged robot, so it does not spin
    jobs.add(WrenchJob(g, 'base_link', (0.0, 0.0, 1.0), (0.0, 0.0, 0.0), 0, 100 * MS, cluster))
    sim.run(0.2)
    z0, mass = system_com(g)
    sim.run(0.1)                 # no force now: the centre of mass moves at a constant speed
    z1, _ = system_com(g)
    assert mass == pytest.approx(0.1, rel=1e-3)
    assert (z1 - z0) / 0.1 == pytest.approx(1.0 * 0.1 / mass, rel=1e-3)     # F t / m
    assert g.base_twist()[0][2] == pytest.approx(1.0, rel=1e-3)
    assert max(abs(w) for w in g.base_twist()[1]) < 1e-3


def test_start_time_and_duration_count_steps_as_gazebo(weightless):
    world, sim, jobs, attach = weightless
    b = box(world)
    attach(b)
    # starts at 0.2 s, 0.05 s long: the steps reaching t = 0.200 .. 0.250 s (51 of 1 ms)
    jobs.add(WrenchJob(b, 'link', (2.0, 0.0, 0.0), (0.0, 0.0, 0.0), 200 * MS, 50 * MS))
    sim.run(0.199)
    assert b.base_twist()[0][0] == 0.0
    sim.run(0.3)
    assert b.base_twist()[0][0] == pytest.approx(2.0 * 0.051 / 2.0, rel=1e-6)
    # starting now: the steps after now, duration / step of them; duration 0: nothing
    jobs.add(WrenchJob(b, 'link', (2.0, 0.0, 0.0), (0.0, 0.0, 0.0), world.time_ns, 10 * MS))
    jobs.add(WrenchJob(b, 'link', (2.0, 0.0, 0.0), (0.0, 0.0, 0.0), world.time_ns, 0))
    sim.run(0.05)
    assert b.base_twist()[0][0] == pytest.approx(2.0 * 0.061 / 2.0, rel=1e-6)


def test_negative_duration_runs_until_cleared_and_last_job_wins(weightless):
    world, sim, jobs, attach = weightless
    b = box(world)
    attach(b)
    jobs.add(WrenchJob(b, 'link', (5.0, 0.0, 0.0), (0.0, 0.0, 0.0), 0, -1))
    jobs.add(WrenchJob(b, 'link', (1.0, 0.0, 0.0), (0.0, 0.0, 0.0), 0, -1))   # SetForce: wins
    sim.run(1.0)
    assert b.base_twist()[0][0] == pytest.approx(1.0 * 1.0 / 2.0, rel=1e-3)
    jobs.clear_body('box::link')
    assert jobs.wrenches == []
    sim.run(0.5)
    assert b.base_twist()[0][0] == pytest.approx(0.5, rel=1e-3)


def test_wrench_in_an_entity_frame_is_upstreams_body_axes_as_world_vectors():
    body = ((0.0, 0.0, 0.0), sim_math.quaternion_from_rpy(0.0, 0.0, 1.5707963267948966))
    f, t = wrench_in_frame((1.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), body, body)
    assert f == pytest.approx((1.0, 0.0, 0.0)) and t == pytest.approx((0.0, 0.0, 0.0))
    f, t = wrench_in_frame((0.0, 0.0, 1.0), (0.0, 0.0, 0.0), (1.0, 0.0, 0.0), None, body)
    assert t == pytest.approx((0.0, -1.0, 0.0))           # torque += reference_point x force


PENDULUM = """<robot name="pendulum">
  <link name="base"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0"
    iyz="0"/></inertial></link>
  <link name="arm"><inertial><mass value="0.5"/><inertia ixx="0.02" iyy="0.02" izz="0.02" ixy="0"
    ixz="0" iyz="0"/></inertial></link>
  <joint name="hinge" type="continuous"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit effort="1.0" velocity="100"/><dynamics damping="0" friction="0"/></joint>
</robot>"""


def test_joint_effort_adds_up_and_is_truncated_per_job(weightless):
    world, sim, jobs, attach = weightless
    runs = {}
    for name, efforts in (('one', [0.4]), ('two', [0.4, 0.4]), ('big', [50.0])):
        model = world.spawn(name, PENDULUM, pose=((2.0 * len(runs), 0.0, 0.0), (0.0, 0.0, 0.0)),
                            static=True)
        attach(model)
        for effort in efforts:
            jobs.add(EffortJob(model, 'hinge', effort, 0, 100 * MS))
        runs[name] = model
    sim.run(0.2)
    speed = {}
    for name, model in runs.items():
        model.hw.read()
        speed[name] = model.joints['hinge'].velocity
    assert speed['one'] == pytest.approx(0.4 * 0.1 / 0.02, rel=1e-3)     # tau t / I
    assert speed['two'] == pytest.approx(2 * speed['one'], rel=1e-3)      # jobs add up
    assert speed['big'] == pytest.approx(1.0 * 0.1 / 0.02, rel=1e-3)      # each at the limit
    jobs.clear_joint('hinge')
    assert jobs.efforts == []


def test_deleting_a_model_drops_its_jobs(weightless):
    world, sim, jobs, attach = weightless
    a, b = box(world, 'a'), box(world, 'b', z=3.0)
    jobs.add(WrenchJob(a, 'link', (1.0, 0.0, 0.0), (0.0, 0.0, 0.0), 0, -1))
    jobs.add(WrenchJob(b, 'link', (1.0, 0.0, 0.0), (0.0, 0.0, 0.0), 0, -1))
    jobs.drop_model(a)
    assert [j.model for j in jobs.wrenches] == [b]


def test_time_step_change_keeps_time_continuous_and_rates_in_sim_time():
    world = World()
    try:
        sim = Simulation(world)
        calls = {'every_step': [], 'ten_ms': []}
        sim.add_control(world.models['ground_plane'], lambda t, dt: calls['every_step'].append(t),
                        0.001)
        sim.add_control(world.models['ground_plane'], lambda t, dt: calls['ten_ms'].append(t),
                        0.01)
        sim.run(0.1)
        assert world.time_ns == 100 * MS
        sim.set_time_step(0.002)
        sim.run(0.1)
        assert world.time_ns == 200 * MS and world.time == pytest.approx(0.2)
        assert p.getPhysicsEngineParameters(physicsClientId=world.client)['fixedTimeStep'] == \
            pytest.approx(0.002)
        assert len(calls['every_step']) == 100 + 50              # still every step
        assert len(calls['ten_ms']) == 10 + 10                   # still every 10 ms of sim time
        world.reset_simulation()
        assert world.time == 0.0 and world.time_step == 0.002    # reset keeps the physics
    finally:
        world.close()
