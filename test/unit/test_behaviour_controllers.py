"""The behaviour controllers (control/walk_controller.py, jump_controller.py, legged.py) loaded by
the controller manager by type and stepped with the real simulation in the ROS-free harness, as
the simulation server runs them: walking tracks a commanded velocity closed-loop, stops on a zero
or timed-out command, ignores or clamps bad commands; fall recovery from upside down pre-empts
walking and hands back; a jump lands upright; resource conflicts follow ros_control's rules and
texts; a model without the needed joints fails to load with one clear line; stepped runs repeat
bit for bit."""
import math
import os

import pytest

from my_gurdy_description import sim_math
from my_gurdy_description.control.cmd_vel import CLAMPED, IGNORED, OK
from my_gurdy_description.description.generate import run_xacro
from my_gurdy_description.errors import GurdyError
from my_gurdy_description.sim.harness import Harness
from my_gurdy_description.bench import jump as bench_jump, walk as bench_walk
from my_gurdy_description.resources import resource

XACRO = resource('urdf', 'gurdy.urdf.xacro')
CONFIG = resource('config')
POSITION = ['head_upperlegM%d_joint_position_controller' % n for n in (1, 2, 3)] + \
    ['upperlegM%d_lowerlegM%d_joint_position_controller' % (n, n) for n in (1, 2, 3)]
YAW_POSITION = ['head_upperlegM%d_yaw_joint_position_controller' % n for n in (1, 2, 3)]


@pytest.fixture(scope='module')
def walker():
    w = bench_walk.HarnessWalker(yaw_joints=True)
    yield w
    w.close()


def pose(h):
    (x, y, _), q = h.robot.base_pose()
    return x, y, sim_math.rpy_from_quaternion(q)[2], math.degrees(sim_math.tilt_from_quaternion(q))


@pytest.mark.parametrize('speed,direction', [(0.03, 0.0), (0.02, 120.0)])
def test_walking_tracks_the_commanded_velocity(walker, speed, direction):
    r = bench_walk.walk(walker, speed, direction, 12.0)
    assert r.speed == pytest.approx(speed, rel=0.2), r
    assert abs(r.heading_error) <= 15.0, r
    assert r.max_tilt < 30.0, r
    assert abs(walker.controller.velocity.factor) > 1.0      # the loop asked the gait for more


def test_turning_both_ways(walker):
    for rate in (0.4, -0.4):
        r = bench_walk.turn(walker, rate, 6.0)
        assert r.achieved * rate > 0 and abs(r.achieved) >= 0.2, r


def still(h, seconds=1.5):
    x0, y0, _, _ = pose(h)
    h.run(seconds)
    x1, y1, _, _ = pose(h)
    return math.hypot(x1 - x0, y1 - y0)


def test_zero_and_timed_out_commands_stand(walker):
    walker.reset()
    h, c = walker.harness, walker.controller
    walker.send(0.03, 0.0, 0.0, 2.0)
    assert not c.standing
    walker.send(0.0, 0.0, 0.0, 1.0)                # zero: stands (after decelerating)
    assert c.standing and still(h) < 0.005
    walker.send(0.03, 0.0, 0.0, 2.0)
    h.run(c.timeout + 0.5)                         # nothing for longer than cmd_vel_timeout
    assert c.standing and still(h) < 0.005


def test_acceleration_and_velocity_limits(walker):
    walker.reset()
    h, c = walker.harness, walker.controller
    assert c.set_command(0.03, 0.0, 0.0) == OK
    h.run(0.05)                                    # 0.02 s ticks: two or three of them
    vx = c.limited[0]
    assert 0.0 < vx <= 0.1 * 0.06 + 1e-9           # max_acceleration 0.1 m/s^2
    assert c.set_command(5.0, -1e300, 40.0) == CLAMPED
    assert c.command_received == (0.04, -0.04, 0.5)


@pytest.mark.parametrize('bad', [(math.nan, 0.0, 0.0), (0.0, math.inf, 0.0),
                                 (0.0, 0.0, -math.inf), ('fast', 0.0, 0.0)])
def test_non_finite_commands_are_ignored_and_it_keeps_standing(walker, bad):
    walker.reset()
    h, c = walker.harness, walker.controller
    before = c.rejected_commands
    for _ in range(10):
        assert c.set_command(*bad) == IGNORED
        h.run(0.1)
    assert c.rejected_commands == before + 10
    assert c.command_received == (0.0, 0.0, 0.0)
    assert c.standing and still(h) < 0.005


def test_recovery_from_upside_down_pre_empts_walking_and_hands_back(walker):
    walker.reset()
    h, c = walker.harness, walker.controller
    states = []
    c.on_fall_state = lambda state, recovering: states.append((state, recovering))
    try:
        h.robot.set_base_pose((0.0, 0.0, 0.16), (math.pi, 0.0, 0.0))
        h.robot.set_base_twist((0, 0, 0), (0, 0, 0))
        t0 = h.time
        walker.send(0.03, 0.0, 0.0, 1.0)            # walking is asked for: recovery comes first
        assert c.recovering and states[0] == ('upside_down', True)
        while c.recovering and h.time - t0 < 10.0:
            walker.send(0.03, 0.0, 0.0, 0.1)
        assert not c.recovering and h.time - t0 < 10.0
        assert c.fall.state == 'upright' and pose(h)[3] < 30.0
        assert states[-1] == ('upright', False)
        assert 'back on its feet: walk_controller resumes' in c.events
        walker.send(0.03, 0.0, 0.0, 3.0)            # and walks again
        assert not c.standing and not c.recovering
    finally:
        c.on_fall_state = None


def test_a_jump_lands_upright():
    results = bench_jump.run_jumps(1)
    assert results[0].gain >= 0.10 and results[0].upright and results[0].finite, results


def test_walk_controller_conflicts_with_the_position_controllers():
    h = Harness(run_xacro(XACRO, {'yaw_joints': 'true'}))
    try:
        for name in ('gurdy_control.yaml', 'control/yaw_joints.yaml',
                     'control/walk_controller.yaml'):
            h.load_params(os.path.join(CONFIG, name))
        h.start('joint_state_controller', *POSITION, *YAW_POSITION)
        h.load('walk_controller')
        walk = h.controller('walk_controller')
        assert walk.claimed_resources == [('hardware_interface::EffortJointInterface', [
            j for n in (1, 2, 3) for j in ('head_upperlegM%d_yaw_joint' % n,
                                           'head_upperlegM%d_joint' % n,
                                           'upperlegM%d_lowerlegM%d_joint' % (n, n))])]
        with pytest.raises(GurdyError, match=r'Could not switch controllers, due to resource '
                           r'conflict'):
            h.switch(start=['walk_controller'])
        assert ('warn', 'Resource conflict on [head_upperlegM1_joint].  Controllers = '
                '[head_upperlegM1_joint_position_controller, walk_controller, ]') in h.log.records
        h.switch(start=['walk_controller'], stop=POSITION + YAW_POSITION)
        states = {info.name: info.state for info in h.manager.list()}
        assert states['walk_controller'] == 'running' and states['joint_state_controller'] == \
            'running'
        assert all(states[n] == 'stopped' for n in POSITION + YAW_POSITION)
        with pytest.raises(GurdyError, match='resource conflict'):
            h.switch(start=[POSITION[0]])
        h.switch(start=POSITION + YAW_POSITION, stop=['walk_controller'])   # and back
    finally:
        h.close()


def without_transmission(xml, joint):
    from lxml import etree
    robot = etree.fromstring(xml.encode())
    for t in robot.findall('transmission'):
        if t.find('joint').get('name') == joint:
            robot.remove(t)
    return etree.tostring(robot, encoding='unicode')


LEGLESS = '''<robot name="box"><link name="base_link"><inertial><mass value="1"/>
<inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
<collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
<gazebo><plugin name="gazebo_ros_control" filename="libgazebo_ros_control.so"/></gazebo></robot>'''


@pytest.mark.parametrize('model,controller,line', [
    ('no_transmission', 'walk_controller', "Could not find resource 'head_upperlegM2_joint' in "
     "'hardware_interface::EffortJointInterface'."),
    ('legless', 'walk_controller', 'my_gurdy_description/WalkController: robot box has no legs '
     '(chains from base_link to a foot with a hip and a knee joint about horizontal axes)'),
    ('no_imu', 'walk_controller', "No resource in 'hardware_interface::ImuSensorInterface': the "
     "robot has none"),
    ('legless', 'jump_controller', 'my_gurdy_description/JumpController: robot box has no legs'),
])
def test_a_model_without_what_it_needs_fails_to_load_with_one_line(model, controller, line):
    xml = run_xacro(XACRO, {})
    if model == 'no_transmission':
        xml = without_transmission(xml, 'head_upperlegM2_joint')
    elif model == 'legless':
        xml = LEGLESS
    elif model == 'no_imu':
        from lxml import etree
        robot = etree.fromstring(xml.encode())
        for g in robot.findall('gazebo'):
            if g.find('plugin') is not None and g.find('plugin').get('filename') == \
                    'libgazebo_ros_imu.so':
                robot.remove(g)
        xml = etree.tostring(robot, encoding='unicode')
    h = Harness(xml)
    try:
        for name in ('gurdy_control.yaml', 'control/walk_controller.yaml',
                     'control/jump_controller.yaml'):
            h.load_params(os.path.join(CONFIG, name))
        if model != 'legless':
            h.start('joint_state_controller')
        with pytest.raises(GurdyError) as error:
            h.load(controller)
        first, second = str(error.value).split('; ')
        assert first.startswith(line), first
        assert second == "Initializing controller '%s' failed" % controller
        assert h.controller(controller) is None
        if model != 'legless':                       # the others keep running
            h.run(0.1)
            assert h.controller('joint_state_controller').published > 0
    finally:
        h.close()


def test_stepped_runs_repeat_bit_for_bit(walker):
    h, c = walker.harness, walker.controller

    def script():
        h.reset_simulation()
        trace = []
        for command, seconds in (((0.0, 0.0, 0.0), 0.5), ((0.03, 0.01, 0.0), 1.5),
                                 ((0.0, 0.0, 0.3), 1.0)):
            for _ in range(int(seconds / 0.1)):
                c.set_command(*command)
                h.step(100)
                trace.append(h.robot.base_pose())
        return trace
    assert script() == script()


def test_fall_recovery_alone_on_the_base_model():
    """config/control/fall_controller.yaml: it holds the legs, and recovers from upside down."""
    h = Harness(run_xacro(XACRO, {}))
    try:
        h.load_params(os.path.join(CONFIG, 'control', 'fall_controller.yaml'))
        c, = h.start('fall_controller')
        assert c.resources == ['head_upperlegM%d_joint' % n if k == 0 else
                               'upperlegM%d_lowerlegM%d_joint' % (n, n)
                               for n in (1, 2, 3) for k in (0, 1)]
        h.run(0.5)
        h.robot.set_base_pose((0.0, 0.0, 0.16), (math.pi, 0.0, 0.0))
        h.robot.set_base_twist((0, 0, 0), (0, 0, 0))
        h.run(1.0)
        assert c.recovering
        t0 = h.time
        while (c.recovering or c.fall.state != 'upright') and h.time - t0 < 10.0:
            h.run(0.1)
        assert not c.recovering and c.fall.state == 'upright' and pose(h)[3] < 30.0
    finally:
        h.close()
