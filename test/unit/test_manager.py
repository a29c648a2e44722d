"""The ROS-free controller manager: load / unload / switch / conflicts / reset, upstream texts."""
import threading

import pytest

from fake_hw import FakeRobotHW
from my_gurdy_description.control.hardware import JointData
from my_gurdy_description.control.manager import BEST_EFFORT, STRICT, ControllerManager

DT = 0.001
PID = {'p': 3.0, 'i': 1.0, 'd': 0.0}
PARAMS = {
    '/gurdy/jsc': {'type': 'joint_state_controller/JointStateController', 'publish_rate': 50},
    '/gurdy/hip_ctrl': {'type': 'effort_controllers/JointPositionController', 'joint': 'hip',
                        'pid': PID},
    '/gurdy/hip_other': {'type': 'effort_controllers/JointPositionController', 'joint': 'hip',
                         'pid': PID},
    '/gurdy/knee_ctrl': {'type': 'effort_controllers/JointPositionController', 'joint': 'knee',
                         'pid': PID},
    '/gurdy/bad_type': {'type': 'effort_controllers/Nope'},
    '/gurdy/no_joint': {'type': 'effort_controllers/JointPositionController', 'pid': PID},
}


@pytest.fixture
def mgr():
    hw = FakeRobotHW([JointData('hip', 'revolute', -1.55, 0.0, 1.0, 0.005, 'effort'),
                      JointData('knee', 'revolute', -2.9, 1.5708, 1.0, 0.005, 'effort')], DT)
    return ControllerManager(hw, '/gurdy', PARAMS.get)


def switch(m, start, stop, strictness=STRICT, time=0.0):
    req = m.request_switch(start, stop, strictness)
    if req is not None:
        m.update(time, DT)
        assert req.done.is_set()
    return req is not None


def states(m):
    return {c.name: c.state for c in m.list()}


def test_types(mgr):
    types = dict(mgr.list_types())
    assert types['effort_controllers/JointPositionController'] == \
        'controller_interface::ControllerBase'
    assert set(types) >= {'joint_state_controller/JointStateController',
                          'position_controllers/JointPositionController',
                          'effort_controllers/JointEffortController'}


def test_load_list_unload(mgr):
    assert mgr.load('jsc') and mgr.load('hip_ctrl')
    info = {c.name: c for c in mgr.list()}
    assert info['hip_ctrl'].state == 'initialized'
    assert info['hip_ctrl'].type == 'effort_controllers/JointPositionController'
    assert info['hip_ctrl'].claimed_resources == \
        [('hardware_interface::EffortJointInterface', ['hip'])]
    assert mgr.unload('hip_ctrl')
    assert [c.name for c in mgr.list()] == ['jsc']


def test_load_errors(mgr):
    assert not mgr.load('missing')
    assert not mgr.load('bad_type')
    assert not mgr.load('no_joint')
    mgr.load('jsc')
    assert not mgr.load('jsc')
    assert mgr.log.texts('error') == [
        "Could not load controller 'missing' because the type was not specified. Did you load "
        "the controller configuration on the parameter server (namespace: '/gurdy/missing')?",
        "Could not load controller 'bad_type' because controller type 'effort_controllers/Nope' "
        "does not exist.",
        "Use 'rosservice call controller_manager/list_controller_types' to get the available "
        "types",
        "No joint given (namespace: /gurdy/no_joint)",
        "Initializing controller 'no_joint' failed",
        "A controller named 'jsc' was already loaded inside the controller manager",
    ]
    assert [c.name for c in mgr.list()] == ['jsc']


@pytest.mark.parametrize('name', ['bad name!', '', '/abs', '~private', '2nd', 'a//b'])
def test_load_refuses_names_that_are_not_ros_names(mgr, name):
    assert not mgr.load(name)
    assert mgr.log.texts('error') == [
        "Could not load controller '%s' because its name is not a legal ROS name (letters, "
        "digits, _ and /, each part starting with a letter)" % name]
    assert mgr.list() == []


def test_switch_start_stop_and_unload_rules(mgr):
    mgr.load('jsc'), mgr.load('hip_ctrl')
    assert switch(mgr, ['jsc', 'hip_ctrl'], [])
    assert states(mgr) == {'jsc': 'running', 'hip_ctrl': 'running'}
    assert not mgr.unload('hip_ctrl')
    assert mgr.log.texts('error')[-1] == \
        "Could not unload controller with name 'hip_ctrl' because it is still running"
    assert switch(mgr, [], ['hip_ctrl'])
    assert states(mgr)['hip_ctrl'] == 'stopped'
    assert mgr.unload('hip_ctrl')
    assert not mgr.unload('hip_ctrl')
    assert mgr.log.texts('error')[-1] == ("Could not unload controller with name 'hip_ctrl' "
                                          "because no controller with this name exists")


def test_switch_strict_errors(mgr):
    mgr.load('hip_ctrl')
    assert not switch(mgr, ['nope'], [])
    assert mgr.log.texts('error')[-1] == \
        "Could not start controller with name 'nope' because no controller with this name exists"
    assert not switch(mgr, [], ['hip_ctrl'])
    assert mgr.log.texts('error')[-1] == \
        "Could not stop controller 'hip_ctrl' since it is not running"
    assert switch(mgr, ['hip_ctrl'], [])
    assert not switch(mgr, ['hip_ctrl'], [])
    assert mgr.log.texts('error')[-1] == "Controller 'hip_ctrl' is already running"


def test_switch_best_effort_skips_unknown_and_strictness_zero_warns(mgr):
    mgr.load('hip_ctrl')
    assert switch(mgr, ['hip_ctrl', 'nope'], ['knee_ctrl'], BEST_EFFORT)
    assert states(mgr) == {'hip_ctrl': 'running'}
    assert switch(mgr, [], ['hip_ctrl'], 0)
    assert 'Defaulting to ::BEST_EFFORT.' in mgr.log.texts('warn')[-1]
    assert states(mgr) == {'hip_ctrl': 'stopped'}


def test_resource_conflict(mgr):
    mgr.load('hip_ctrl'), mgr.load('hip_other')
    assert not switch(mgr, ['hip_ctrl', 'hip_other'], [])
    assert mgr.log.texts('warn')[-1] == \
        'Resource conflict on [hip].  Controllers = [hip_ctrl, hip_other, ]'
    assert mgr.log.texts('error')[-1] == 'Could not switch controllers, due to resource conflict'
    assert switch(mgr, ['hip_ctrl'], [])
    assert not switch(mgr, ['hip_other'], [])
    assert switch(mgr, ['hip_other'], ['hip_ctrl'])    # swapping in one switch is fine
    assert states(mgr) == {'hip_ctrl': 'stopped', 'hip_other': 'running'}


def test_switch_is_carried_out_by_update_and_waits(mgr):
    mgr.load('hip_ctrl')
    result = []
    waiter = threading.Thread(target=lambda: result.append(mgr.switch(['hip_ctrl'], [], STRICT)))
    waiter.start()
    waiter.join(0.2)
    assert waiter.is_alive() and states(mgr)['hip_ctrl'] == 'initialized'
    mgr.hw.joint('hip').position = -0.4
    mgr.update(1.0, DT)
    waiter.join(2.0)
    assert result == [True]
    assert mgr.controller('hip_ctrl').command == -0.4      # starting() at the loop's state


def test_switch_timeout_cancels(mgr):
    mgr.load('hip_ctrl')
    assert not mgr.switch(['hip_ctrl'], [], STRICT, timeout=0.1)
    assert mgr.log.texts('error') == [
        'Controller Manager: switch timed out after 0.1 s: no control update ran to carry it '
        'out (is the simulation paused?); nothing was switched']
    mgr.update(0.0, DT)
    assert states(mgr)['hip_ctrl'] == 'initialized'


@pytest.mark.parametrize('timeout', [float('nan'), float('inf'), -float('inf')])
def test_switch_refuses_a_non_finite_timeout(mgr, timeout):
    mgr.load('hip_ctrl')
    assert not mgr.switch(['hip_ctrl'], [], STRICT, timeout=timeout)
    assert mgr.log.texts('error') == [
        'Controller Manager: switch timeout must be a finite number of seconds (0 waits '
        'forever), got %r; nothing was switched' % timeout]
    mgr.update(0.0, DT)
    assert states(mgr)['hip_ctrl'] == 'initialized'


def test_switch_refuses_an_unknown_strictness(mgr):
    mgr.load('hip_ctrl')
    assert mgr.request_switch(['hip_ctrl'], [], 7) is None
    assert mgr.log.texts('error') == [
        'Controller Manager: strictness must be 1 (BEST_EFFORT) or 2 (STRICT), got 7; nothing '
        'was switched']


def test_update_runs_only_running_controllers(mgr):
    mgr.load('hip_ctrl'), mgr.load('knee_ctrl')
    switch(mgr, ['hip_ctrl'], [])
    mgr.controller('hip_ctrl').set_command(-1.0)
    mgr.controller('knee_ctrl').set_command(-1.0)
    mgr.update(0.001, DT)
    assert mgr.hw.joint('hip').command == pytest.approx(-3.0)
    assert mgr.hw.joint('knee').command == 0.0


def test_reset_restarts_running_controllers(mgr):
    mgr.load('jsc'), mgr.load('hip_ctrl'), mgr.load('knee_ctrl')
    switch(mgr, ['jsc', 'hip_ctrl'], [])
    hip = mgr.controller('hip_ctrl')
    hip.set_command(-1.0)
    jsc = mgr.controller('jsc')
    for k in range(1, 5001):
        mgr.update(k * DT, DT)
        mgr.hw.write()
    published = jsc.published
    hip.pid.i_error = 0.3
    mgr.hw.joint('hip').position = -0.2       # the simulator put the joint back
    mgr.reset()
    mgr.update(0.0, DT)                        # sim time back to 0
    assert hip.command == -0.2 and hip.pid.i_error == 0.0
    assert states(mgr) == {'jsc': 'running', 'hip_ctrl': 'running', 'knee_ctrl': 'initialized'}
    for k in range(1, 30):
        mgr.update(k * DT, DT)
    assert jsc.published == published + 1      # publishing again right after time went back


def test_restart_now_keeps_a_command_sent_after_it(mgr):
    """reset_simulation restarts at once, so a command sent right after the reset (while
    paused) is the one the first update uses (the same script gives the same run)."""
    mgr.load('hip_ctrl')
    switch(mgr, ['hip_ctrl'], [])
    hip = mgr.controller('hip_ctrl')
    hip.set_command(-1.0)
    mgr.update(DT, DT)
    mgr.hw.joint('hip').position = -0.3
    mgr.restart_now(0.0)
    assert hip.command == -0.3
    hip.set_command(-0.8)
    mgr.update(0.0, DT)
    assert hip.command == -0.8


def test_reload_libraries(mgr):
    mgr.load('hip_ctrl')
    assert not mgr.reload_libraries(False)
    assert mgr.log.texts('error')[-1] == ('Controller manager: Cannot reload controller libraries '
                                          'because there are still 1 controllers running')
    switch(mgr, ['hip_ctrl'], [])
    done = []
    t = threading.Thread(target=lambda: done.append(mgr.reload_libraries(True)))
    t.start()
    while t.is_alive():
        mgr.update(0.0, DT)
        t.join(0.01)
    assert done == [True] and mgr.list() == []


def test_root_namespace():
    m = ControllerManager(FakeRobotHW([]), '/', {}.get)
    m.load('x')
    assert "(namespace: '/x')" in m.log.texts('error')[0]
