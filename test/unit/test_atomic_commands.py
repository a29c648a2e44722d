"""Every command path hands its whole command over in one swap: a control loop updating in one
thread while another floods commands never sees a mix of two commands (no ROS)."""
import sys
import threading

import pytest

from my_gurdy_description.control.controllers import (
    EffortJointGroupPositionController, EffortJointPositionController)
from my_gurdy_description.control.hardware import JointData
from fake_hw import FakeRobotHW

DT = 0.001
COMMANDS = 20000


def value(k):
    """The k-th command's target: distinct from its neighbours', within +-1 rad."""
    return -0.001 * (k % 997 + 1)


@pytest.fixture
def fast_switching():
    """Thread switches as often as the interpreter allows, so a torn command would show."""
    old = sys.getswitchinterval()
    sys.setswitchinterval(1e-6)
    yield
    sys.setswitchinterval(old)


def _flood_while_updating(send, update, check):
    """Run send(k) for k = 1..COMMANDS in a thread while update() + check() loop here; returns
    (updates done, the mixes check() reported)."""
    done = threading.Event()

    def flood():
        for k in range(1, COMMANDS + 1):
            send(k)
        done.set()
    thread = threading.Thread(target=flood)
    thread.start()
    updates, mixes = 0, []
    while not done.is_set() or updates < 100:
        update()
        updates += 1
        mix = check()
        if mix:
            mixes.append(mix)
    thread.join()
    return updates, mixes


def test_group_command_is_never_seen_half_applied(fast_switching):
    names = ['j%d' % i for i in range(6)]
    hw = FakeRobotHW([JointData(n, 'revolute', -3.0, 3.0, 1e9, 1e9, 'effort')
                      for n in names], DT)
    c = EffortJointGroupPositionController()
    c.init('g', {'joints': names, **{n: {'pid': {'p': 1.0}} for n in names}}, hw, '/g')
    c.starting(0.0)
    joints = [hw.joint(n) for n in names]   # at position 0: each effort is p * its target

    def check():
        efforts = {j.command for j in joints}
        return sorted(efforts) if len(efforts) > 1 else None
    updates, mixes = _flood_while_updating(lambda k: c.set_command([value(k)] * 6),
                                           lambda: c.update(0.0, DT), check)
    assert updates > 100
    assert not mixes, '%d of %d updates mixed two commands, e.g. %s' % (
        len(mixes), updates, mixes[0])
    assert c.commands == [value(COMMANDS)] * 6


def test_position_and_velocity_target_arrive_together(fast_switching):
    hw = FakeRobotHW([JointData('j', 'revolute', -3.0, 3.0, 1e9, 1e9, 'effort')], DT)
    c = EffortJointPositionController()
    c.init('c', {'joint': 'j', 'pid': {'p': 1.0, 'd': 1.0}}, hw, '/c')
    c.starting(0.0)
    joint = hw.joint('j')
    # position -v with velocity +v: p * e + d * (v - 0) is 0 unless two commands are mixed
    updates, mixes = _flood_while_updating(
        lambda k: c.set_command(value(k), -value(k)),
        lambda: c.update(0.0, DT),
        lambda: joint.command if abs(joint.command) > 1e-12 else None)
    assert updates > 100 and not mixes
