"""The joint controllers on a tiny in-memory robot (no ROS)."""
import math

import pytest

from my_gurdy_description.control.controllers import (
    EffortJointGroupPositionController,
    EffortJointEffortController, EffortJointPositionController, JointStateController,
    PositionJointPositionController)
from fake_hw import FakeRobotHW
from my_gurdy_description.control.hardware import JointData
from my_gurdy_description.errors import GurdyError

DT = 0.001
PID = {'p': 3.0, 'i': 1.0, 'd': 0.0}


def robot():
    return FakeRobotHW([
        JointData('hip', 'revolute', -1.55, 0.0, 1.0, 0.005, 'effort'),
        JointData('knee', 'revolute', -2.9, 1.5708, 1.0, 0.005, 'effort'),
        JointData('wheel', 'continuous', interface='effort'),
        JointData('slider', 'prismatic', -0.1, 0.1, interface='effort'),
        JointData('arm', 'revolute', -1.0, 1.0, interface='position'),
    ], DT)


def effort_position(hw, joint='hip', pid=PID):
    c = EffortJointPositionController()
    c.init('c', {'joint': joint, 'pid': dict(pid)}, hw, '/gurdy/c')
    return c


def test_effort_position_command_clamped_to_limits():
    hw = robot()
    hw.joint('hip').position = -0.5
    c = effort_position(hw)
    c.starting(0.0)
    assert c.set_command(-3.0)
    c.update(0.001, DT)
    assert c.snapshot.set_point == -1.55
    assert hw.joint('hip').command == pytest.approx(3.0 * (-1.55 + 0.5))
    c.set_command(1.0)
    c.update(0.002, DT)
    assert hw.joint('hip').command == pytest.approx(3.0 * 0.5)


def test_effort_position_holds_current_position_on_start():
    hw = robot()
    hw.joint('knee').position = 0.7
    c = effort_position(hw, 'knee')
    c.set_command(-1.0)
    c.starting(0.0)               # discards the earlier command, as upstream
    assert c.command == 0.7
    c.update(0.001, DT)
    assert hw.joint('knee').command == pytest.approx(0.0)


def test_effort_position_starts_at_the_set_configuration_once():
    """gazebo_ros_pkgs #93 fixed: a joint set by set_model_configuration (spawn_model -J) is
    held there by the controller that starts next, even if it drifted meanwhile; once."""
    hw = robot()
    knee = hw.joint('knee')
    knee.hold_position, knee.position = -1.2, -0.9
    c = effort_position(hw, 'knee')
    c.starting(0.0)
    assert c.command == -1.2
    assert knee.hold_position is None
    c.update(0.001, DT)
    assert knee.command == pytest.approx(3.0 * (-1.2 + 0.9))
    c.starting(0.002)              # a later restart holds where the joint is
    assert c.command == -0.9


def test_effort_position_start_outside_limits_holds_the_limit():
    hw = robot()
    hw.joint('hip').position = 0.2
    c = effort_position(hw)
    c.starting(0.0)
    assert c.command == 0.0


def test_effort_position_errors_by_joint_type():
    hw = robot()
    wheel = effort_position(hw, 'wheel', {'p': 1.0})
    hw.joint('wheel').position = math.pi - 0.1
    wheel.starting(0.0)
    wheel.set_command(-math.pi + 0.1)
    wheel.update(0.001, DT)
    assert wheel.snapshot.error == pytest.approx(0.2)     # shortest way, across pi
    slider = effort_position(hw, 'slider', {'p': 1.0})
    slider.starting(0.0)
    slider.set_command(0.05)
    slider.update(0.001, DT)
    assert slider.snapshot.error == pytest.approx(0.05)


def test_effort_position_state_every_tenth_update():
    hw = robot()
    c = effort_position(hw)
    seen = []
    c.on_state = seen.append
    c.starting(0.0)
    for k in range(1, 26):
        c.update(k * DT, DT)
    assert [round(s.time, 6) for s in seen] == [0.001, 0.011, 0.021]
    s = seen[-1]
    assert (s.p, s.i, s.d, s.i_clamp, s.antiwindup, s.time_step) == (3.0, 1.0, 0.0, 0.0, False, DT)


def test_effort_position_converges_on_fake_robot():
    hw = robot()
    c = effort_position(hw, 'knee', {'p': 3.0, 'd': 0.3})
    c.starting(0.0)
    c.set_command(-1.0)
    for k in range(1, 3001):
        c.update(k * DT, DT)
        hw.write()
    assert hw.joint('knee').position == pytest.approx(-1.0, abs=0.01)


def test_nan_and_inf_commands_ignored():
    hw = robot()
    c = effort_position(hw)
    c.starting(0.0)
    c.set_command(-0.3)
    assert not c.set_command(math.nan)
    assert not c.set_command(math.inf)
    assert c.command == -0.3 and c.rejected_commands == 2


@pytest.mark.parametrize('params, text', [
    ({'pid': PID}, r'^No joint given \(namespace: /gurdy/c\)$'),
    ({'joint': 'hip'}, r'^No p gain specified for pid.  Namespace: /gurdy/c/pid$'),
    ({'joint': 'nope', 'pid': PID},
     r"^Could not find resource 'nope' in 'hardware_interface::EffortJointInterface'.$"),
    ({'joint': 'arm', 'pid': PID},
     r"^Could not find resource 'arm' in 'hardware_interface::EffortJointInterface'.$"),
])
def test_effort_position_init_errors(params, text):
    with pytest.raises(GurdyError, match=text):
        EffortJointPositionController().init('c', params, robot(), '/gurdy/c')


def test_forward_controllers():
    hw = robot()
    hw.joint('arm').position = 0.4
    pos = PositionJointPositionController()
    pos.init('p', {'joint': 'arm'}, hw)
    pos.starting(0.0)
    pos.update(0.001, DT)
    assert hw.joint('arm').command == 0.4        # holds the current position
    eff = EffortJointEffortController()
    eff.init('e', {'joint': 'hip'}, hw)
    eff.set_command(0.7)
    eff.starting(0.0)                            # starts with effort 0
    eff.update(0.001, DT)
    assert hw.joint('hip').command == 0.0
    eff.set_command(0.7)
    eff.update(0.002, DT)
    assert hw.joint('hip').command == 0.7
    assert pos.claimed_resources == [('hardware_interface::PositionJointInterface', ['arm'])]
    with pytest.raises(GurdyError, match="Could not find resource 'hip' in "
                                         "'hardware_interface::PositionJointInterface'"):
        PositionJointPositionController().init('p', {'joint': 'hip'}, hw)


def test_joint_state_timing_at_50_hz_by_sim_time():
    hw = robot()
    c = JointStateController()
    c.init('joint_state_controller', {'publish_rate': 50}, hw)
    stamps = []
    c.on_publish = lambda t, names, pos, vel, eff: stamps.append(round(t, 6))
    start = 0.0
    c.starting(start)
    t = start
    for _ in range(1000):
        t += DT                                  # accumulated floats, as a sim loop does
        c.update(t, DT)
    # due when last + 0.02 < time: the first at 0.021, then every 0.02 s
    assert stamps[:3] == [0.021, 0.041, 0.061]
    assert len(stamps) == 49
    assert c.claimed_resources == [('hardware_interface::JointStateInterface', [])]


def test_joint_state_alphabetical_with_state():
    hw = robot()
    hw.joint('knee').position, hw.joint('knee').velocity, hw.joint('knee').effort = 0.5, 0.1, 0.2
    c = JointStateController()
    c.init('jsc', {'publish_rate': 100.0}, hw)
    got = []
    c.on_publish = lambda *a: got.append(a)
    c.starting(0.0)
    c.update(0.011, DT)
    _t, names, pos, vel, eff = got[0]
    assert names == ['arm', 'hip', 'knee', 'slider', 'wheel']
    assert (pos[2], vel[2], eff[2]) == (0.5, 0.1, 0.2)


def test_joint_state_publish_rate_required():
    with pytest.raises(GurdyError, match="^Parameter 'publish_rate' not set$"):
        JointStateController().init('jsc', {}, robot())


def test_group_position_controller_sets_every_target_in_the_same_update():
    hw = robot()
    c = EffortJointGroupPositionController()
    c.init('g', {'joints': ['hip', 'knee'], 'hip': {'pid': PID}, 'knee': {'pid': {'p': 2.0}}},
           hw, '/gurdy/g')
    hw.joint('hip').position, hw.joint('knee').position = -0.5, 0.3
    c.starting(0.0)
    c.update(0.001, DT)
    assert (hw.joint('hip').command, hw.joint('knee').command) == (0.0, 0.0)   # holds
    assert c.set_command([-3.0, 1.3])
    c.update(0.002, DT)
    assert hw.joint('hip').command == pytest.approx(3.0 * (-1.55 + 0.5))       # clamped
    assert hw.joint('knee').command == pytest.approx(2.0 * (1.3 - 0.3))
    assert not c.set_command([0.0])                       # wrong size: refused, nothing changed
    assert not c.set_command([0.0, float('nan')])
    c.update(0.003, DT)
    assert hw.joint('hip').command == pytest.approx(3.0 * (-1.55 + 0.5))
    assert c.claimed_resources == [('hardware_interface::EffortJointInterface', ['hip', 'knee'])]
    with pytest.raises(GurdyError, match='List of joint names is empty'):
        EffortJointGroupPositionController().init('g', {'joints': []}, hw, '/gurdy/g')
