"""Pure logic of the server side: pacing, throttles, clock arithmetic, rotations, spawn_model CLI."""
import math

import pytest

from my_gurdy_description import sim_math
from my_gurdy_description.errors import GurdyError
from my_gurdy_description.gazebo.pacing import Pacer, Throttle
from my_gurdy_description.gazebo.spawn_model import parse_args, read_model_xml

from fake_wall_clock import FakeClock


def test_pacer_real_time_sleeps_to_schedule():
    clk = FakeClock()
    pacer = Pacer(0.001, 1.0, slack=0.002, clock=clk, sleep=clk.sleep)
    for _ in range(1000):
        clk.t += 0.0001  # each step costs 0.1 ms of wall time
        pacer.wait()
    assert clk.t == pytest.approx(1.0, abs=0.0025)  # 1000 steps of 1 ms at rtf 1
    assert len(clk.slept) < 400  # sleeps in chunks, not every step


def test_pacer_half_speed_and_max_speed():
    clk = FakeClock()
    pacer = Pacer(0.001, 0.5, clock=clk, sleep=clk.sleep)
    for _ in range(100):
        pacer.wait()
    assert clk.t == pytest.approx(0.2, abs=0.0025)
    fast = Pacer(0.001, 0.0, clock=clk, sleep=clk.sleep)
    before = len(clk.slept)
    for _ in range(100):
        fast.wait()
    assert len(clk.slept) == before


def test_pacer_resyncs_after_a_stall():
    clk = FakeClock()
    pacer = Pacer(0.001, 1.0, clock=clk, sleep=clk.sleep)
    pacer.wait()
    clk.t += 1.0  # a one second stall
    pacer.wait()
    start = clk.t
    for _ in range(10):
        pacer.wait()
    assert clk.t - start == pytest.approx(0.010, abs=0.0025)  # no catch-up burst afterwards


def test_throttle_every_step_and_rate():
    every = Throttle(0, 0.001)
    assert all(every.due(s) for s in range(10))
    t = Throttle(50, 0.001)
    due = [s for s in range(100) if t.due(s)]
    assert due == [0, 20, 40, 60, 80]
    t.reset()
    assert t.due(5)


def test_quaternion_round_trip_and_tilt():
    q = sim_math.quaternion_from_rpy(0.3, -0.2, 1.0)
    assert sim_math.rpy_from_quaternion(q) == pytest.approx((0.3, -0.2, 1.0))
    assert sim_math.tilt_from_quaternion(sim_math.quaternion_from_rpy(math.pi, 0, 0)) == pytest.approx(math.pi)
    assert sim_math.tilt_from_quaternion(sim_math.quaternion_from_rpy(0, 0, 2.0)) == pytest.approx(0.0)


def test_relative_and_compose_are_inverse():
    fpos, fq = (1.0, 2.0, 0.5), sim_math.quaternion_from_rpy(0.1, 0.2, 0.3)
    pos, q = (0.3, -0.4, 0.2), sim_math.quaternion_from_rpy(0.0, 0.5, -1.0)
    wpos, wq = sim_math.compose_pose(fpos, fq, pos, q)
    rpos, rq = sim_math.relative_pose(fpos, fq, wpos, wq)
    assert rpos == pytest.approx(pos)
    assert rq == pytest.approx(q)
    assert sim_math.rotate(sim_math.quaternion_from_rpy(0, 0, math.pi / 2), (1, 0, 0)) == pytest.approx((0, 1, 0))


def test_spawn_model_command_line():
    a = parse_args('-urdf -param robot_description -model gurdy -z 0.2 -Y 1.5 '
                   '-J head_upperlegM1_joint -0.5 -J upperlegM1_lowerlegM1_joint 0.3 -unpause -b'.split())
    assert (a.urdf, a.param, a.model, a.z, a.Y, a.unpause, a.b) == (
        True, 'robot_description', 'gurdy', 0.2, 1.5, True, True)
    assert a.joints == [('head_upperlegM1_joint', -0.5), ('upperlegM1_lowerlegM1_joint', 0.3)]
    assert a.gazebo_namespace == '/gazebo'
    a = parse_args('-sdf -database table -model t'.split())
    assert (a.sdf, a.database) == (True, 'table')
    assert '<uri>model://table</uri>' in read_model_xml(a)


@pytest.mark.parametrize('argv, message', [
    ('-param robot_description -model g', 'one of the arguments -urdf -sdf is required'),
    ('-urdf -param p', 'the following arguments are required: -model'),
    ('-urdf -file a -param b -model g', 'not allowed with argument'),
    ('-urdf -database box -model g', '-database needs -sdf'),
    ('-urdf -file a -model g -J j nope', 'position is not a number'),
    ('-urdf -file a -model g -J j nan', 'position must be finite'),
    ('-urdf -file a -model g -z inf', '-z inf: must be finite'),
    ('-urdf -file a -model g -robot_namespace bad+ns', "-robot_namespace 'bad\\+ns' is not a "
                                                       "legal ROS name"),
    ('-urdf -file a -model g -robot_namespace 2nd', "'2nd' is not a legal ROS name"),
    ('-urdf -file a -model g -robot_namespace /a/1b', "'/a/1b' is not a legal ROS name"),
    ('-urdf -file a -model a::b', "model name 'a::b': no whitespace"),
    ('-urdf -file a -model g -gazebo_namespace /ga-zebo', "-gazebo_namespace '/ga-zebo'"),
])
def test_spawn_model_bad_command_lines(argv, message):
    with pytest.raises(GurdyError, match=message):
        parse_args(argv.split())


def test_spawn_model_bad_namespace_with_a_space():
    with pytest.raises(GurdyError, match="-robot_namespace 'bad ns!' is not a legal ROS name"):
        parse_args(['-urdf', '-param', 'p', '-model', 'g2', '-robot_namespace', 'bad ns!'])
    with pytest.raises(GurdyError, match="model name 'my robot': no whitespace"):
        parse_args(['-urdf', '-param', 'p', '-model', 'my robot'])


@pytest.mark.parametrize('name', ['gurdy', '/gurdy', 'g2/sub', '/a/b/'])
def test_legal_namespaces(name):
    from my_gurdy_description.ros_util import check_ros_name
    assert check_ros_name(name, 'ns') == name


def test_rospys_shutdown_race_is_kept_out_of_the_node_log(monkeypatch):
    import logging
    import rospy
    from my_gurdy_description.ros_util import _ShutdownRace
    race = logging.LogRecord('rospy.internal', logging.ERROR, 'tcpros_base.py', 739,
                             'Traceback (most recent call last):\n  ...\nOSError: [Errno 9] '
                             'Bad file descriptor', None, None)
    other = logging.LogRecord('rospy.internal', logging.ERROR, 'tcpros_base.py', 739,
                              'unexpected error', None, None)
    monkeypatch.setattr(rospy.core, 'is_shutdown', lambda: True)
    assert not _ShutdownRace().filter(race) and _ShutdownRace().filter(other)
    monkeypatch.setattr(rospy.core, 'is_shutdown', lambda: False)
    assert _ShutdownRace().filter(race)           # not shutting down: it is a real error
