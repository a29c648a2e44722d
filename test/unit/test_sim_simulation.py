"""Simulation: the lockstep loop's order, control and sensor cadences, rate checks, deletes and
resets."""
import pytest

from my_gurdy_description.errors import GurdyError
from my_gurdy_description.sensors.imu import Imu
from my_gurdy_description.sim.simulation import Simulation
from my_gurdy_description.sim.world import World

from repo_paths import COURSE_FIXTURE

with open(COURSE_FIXTURE) as f:
    GURDY = f.read()


@pytest.fixture
def sim():
    world = World()
    yield Simulation(world)
    world.close()


def test_control_cadence_order_and_time(sim):
    robot = sim.world.spawn('g', GURDY, pose=((0, 0, 0.2), (0, 0, 0)))
    calls = []
    fast = sim.add_control(robot, lambda t, period: calls.append(('fast', t, period)))
    sim.add_control(robot, lambda t, period: calls.append(('slow', t, period)), period=0.005)
    assert fast.period == 0.001
    sim.step(10)
    assert [c for c in calls if c[0] == 'slow'] == [('slow', 0.0, 0.005), ('slow', 0.005, 0.005)]
    fast_times = [c[1] for c in calls if c[0] == 'fast']
    assert fast_times == pytest.approx([k * 0.001 for k in range(10)])
    assert calls[0][0] == 'fast' and calls[1][0] == 'slow'      # added order within a step


def test_control_reads_before_and_writes_after(sim):
    robot = sim.world.spawn('g', GURDY, pose=((0, 0, 0.3), (0, 0, 0)))
    joint = robot.joints['head_upperlegM1_joint']
    seen = []

    def control(t, period):
        seen.append((t, joint.position))
        joint.command = -1.0
    sim.add_control(robot, control)
    sim.step(1)
    assert seen == [(0.0, 0.0)] and joint.effort == -1.0     # saturated, reported as applied
    sim.step(49)
    assert seen[-1][1] < -0.01                     # the command moved the joint
    assert joint.velocity < -0.005 and joint.effort == 0.0  # gated while faster than 0.005


def test_control_period_from_the_urdf(sim):
    xml = GURDY.replace('<robotNamespace>/gurdy</robotNamespace></plugin>',
                        '<robotNamespace>/gurdy</robotNamespace><controlPeriod>0.002'
                        '</controlPeriod></plugin>')
    robot = sim.world.spawn('g', xml)
    assert sim.add_control(robot, lambda t, p: None).period == 0.002
    # any period: gazebo_ros_control updates once `sim_period >= control_period_`, every 3 steps
    odd = xml.replace('0.002</controlPeriod>', '0.0025</controlPeriod>').replace('"gurdy"', '"h"')
    other = sim.world.spawn('h', odd)
    calls = []
    hook = sim.add_control(other, lambda t, p: calls.append((round(t, 6), p)))
    sim.step(7)
    assert hook.period == pytest.approx(0.003)
    assert [c[0] for c in calls] == [0.0, 0.003, 0.006]


def test_sensor_cadence_and_stamp(sim):
    robot = sim.world.spawn('g', GURDY)
    imu = Imu.from_plugin(robot.gazebo.imus[0], sim.world.time_step)
    stamps = []
    sim.add_sensor(robot, imu, lambda t, r: stamps.append((t, r.stamp)))
    sim.step(350)
    assert stamps == [(pytest.approx(0.1 * k), pytest.approx(0.1 * k)) for k in (1, 2, 3)]


def test_delete_drops_the_hooks(sim):
    robot = sim.world.spawn('g', GURDY)
    calls = []
    sim.add_control(robot, lambda t, p: calls.append(t))
    sim.add_sensor(robot, Imu('base_link', 0.001), lambda t, r: calls.append(t))
    sim.step(2)
    sim.world.delete('g')
    sim.step(5)
    assert len(calls) == 4
    with pytest.raises(GurdyError, match="model 'g' is not in this world"):
        sim.add_robot(robot)


def test_reset_simulation_restarts_the_schedules(sim):
    robot = sim.world.spawn('g', GURDY)
    calls, readings = [], []
    sim.add_control(robot, lambda t, p: calls.append(t), period=0.01)
    sim.add_sensor(robot, Imu('base_link', 0.001, update_rate=100), lambda t, r: readings.append(t))
    sim.step(25)
    sim.world.reset_simulation()
    calls.clear()
    readings.clear()
    sim.step(25)
    assert calls == pytest.approx([0.0, 0.01, 0.02])
    assert readings == pytest.approx([0.01, 0.02])


def _walk_run(sim, robot, steps, each_step=None):
    """A controller driving every joint to a sine target; the joint trajectory, bit for bit."""
    joints = [j for j in robot.joints.values() if j.interface == 'effort']
    trace = []

    def control(t, period):
        for n, j in enumerate(joints):
            j.command = 2.0 * ((t * (n + 1)) % 0.4 - 0.2) - 4.0 * j.position - 0.1 * j.velocity
        trace.append(tuple(v for j in joints for v in (j.position, j.velocity)))
    sim.add_control(robot, control)
    if each_step is None:
        sim.step(steps)
    else:
        for _ in range(steps):
            each_step()
            sim.step(1)
    return trace


def test_the_read_after_a_step_gives_the_same_trajectory_as_a_read_before_control():
    runs = []
    for fresh_reads in (True, False):
        world = World()
        try:
            sim = Simulation(world)
            robot = world.spawn('g', GURDY, pose=((0, 0, 0.2), (0, 0, 0)))
            # a world event before every step drops the read made after the last one: every
            # control update then reads the joints itself, just before it runs
            forget = None if fresh_reads else (lambda: world.state_set(robot))
            runs.append(_walk_run(sim, robot, 400, forget))
        finally:
            world.close()
    assert len(runs[0]) == 400 and runs[0] == runs[1]
    assert len(set(runs[0])) > 300                 # the joints moved all along


def test_a_state_set_between_steps_is_what_the_next_control_update_reads(sim):
    robot = sim.world.spawn('g', GURDY, pose=((0, 0, 0.3), (0, 0, 0)))
    joint = robot.joints['head_upperlegM1_joint']
    seen = []
    sim.add_control(robot, lambda t, period: seen.append(joint.position))
    sim.step(5)
    robot.set_joint_positions({'head_upperlegM1_joint': -0.7})
    sim.step(1)
    assert seen[-1] == pytest.approx(-0.7, abs=1e-12)


def test_joints_read_after_the_step_are_read_once_a_step(sim, monkeypatch):
    robot = sim.world.spawn('g', GURDY, pose=((0, 0, 0.3), (0, 0, 0)))
    sim.add_control(robot, lambda t, period: None)
    sim.step(3)
    import pybullet
    calls = {'getJointStates': 0, 'getBaseVelocity': 0}
    for name in calls:
        real = getattr(pybullet, name)

        def counted(*args, _real=real, _name=name, **kw):
            calls[_name] += 1
            return _real(*args, **kw)
        monkeypatch.setattr(pybullet, name, counted)
    sim.step(7)          # no guard snapshot due in these steps (every 50)
    assert calls == {'getJointStates': 7, 'getBaseVelocity': 0}


def test_any_rate_at_gazebos_steps(sim, caplog):
    robot = sim.world.spawn('g', GURDY)
    start = sim.world.steps
    sensor_steps, fast_steps = [], []
    sim.add_control(robot, lambda t, p: sensor_steps.append(sim.world.steps - start),
                    period=1 / 30.0, schedule=True)
    with caplog.at_level('WARNING'):
        sim.add_control(robot, lambda t, p: fast_steps.append(sim.world.steps), period=0.0002)
    sim.step(1000)
    # a Gazebo sensor at 30 Hz: the first step at or after each due time k / 30 s
    assert sensor_steps == [34, 67, 100, 134, 167, 200, 234, 267, 300] + sensor_steps[9:]
    assert len(sensor_steps) == 29 and sensor_steps[-1] == 967
    assert len(fast_steps) == 1000                      # 5 kHz: every step, one warning line
    (warning,) = [r.getMessage() for r in caplog.records if 'faster than' in r.getMessage()]
    assert warning.startswith("model 'g' control: update period 0.0002 s (5000 Hz) is faster")
