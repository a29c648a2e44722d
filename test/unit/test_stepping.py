"""Stepping the paused world (gazebo/stepping.py, the rules of /gazebo/step_physics) on the real
simulation through the ROS-free harness: exactly N steps with the controllers while paused;
refused, with the world unchanged, while running and for N <= 0."""
import pytest

from my_gurdy_description.gazebo import stepping
from my_gurdy_description.sim.harness import Harness

from my_gurdy_description.resources import resource
from my_gurdy_description.sim.rig import gurdy_urdf_text


@pytest.fixture(scope='module')
def harness():
    h = Harness(gurdy_urdf_text())
    h.load_params(resource('config', 'gurdy_control.yaml'))
    h.start('joint_state_controller', 'head_upperlegM1_joint_position_controller')
    yield h
    h.close()


def snapshot(h):
    return h.world.steps, h.robot.base_pose(), dict(h.robot.joint_positions())


def test_exactly_n_steps_while_paused_in_batches(harness):
    calls = []

    def step(k):
        calls.append(k)
        harness.step(k)
    before = harness.world.steps
    result = stepping.step_paused(True, 45, step, batch=20)
    assert result == stepping.StepResult(True, '45 steps done', 45)
    assert calls == [20, 20, 5]
    assert harness.world.steps == before + 45


def test_the_controllers_run_while_stepping(harness):
    c = harness.controller('head_upperlegM1_joint_position_controller')
    c.set_command(-1.0)
    stepping.step_paused(True, 500, harness.step, batch=20)
    assert harness.robot.joints['head_upperlegM1_joint'].position == pytest.approx(-1.0, abs=0.1)


@pytest.mark.parametrize('paused,steps,why', [
    (False, 10, 'the simulation is running: pause it first (/gazebo/pause_physics)'),
    (True, 0, 'steps must be > 0, got 0'),
    (True, -5, 'steps must be > 0, got -5'),
    (True, stepping.MAX_STEPS + 1, 'at most %d steps per call, got %d'
     % (stepping.MAX_STEPS, stepping.MAX_STEPS + 1)),
    (True, 2.5, 'steps must be a whole number, got 2.5'),
])
def test_refused_requests_leave_the_world_unchanged(harness, paused, steps, why):
    before = snapshot(harness)
    result = stepping.step_paused(paused, steps, harness.step, batch=20)
    assert result == stepping.StepResult(False, why, 0)
    assert snapshot(harness) == before


def test_stop_ends_a_long_request_early(harness):
    done = []
    result = stepping.step_paused(True, 1000, lambda k: done.append(k), batch=20,
                                  stop=lambda: len(done) >= 3)
    assert result == stepping.StepResult(False, '60 steps done', 60)
