"""Stepping the paused world (gazebo/stepping.py, the rules of /gazebo/step_physics) on the real
simulation through the ROS-free harness: exactly N steps with the controllers while paused;
refused, with the world unchanged, while running and for N <= 0; requests run in slices by the
loop, queue, and end early when cancelled (pause, unpause, reset)."""
import pytest

from my_gurdy_description.gazebo import stepping
from my_gurdy_description.sim.harness import Harness

from my_gurdy_description.resources import resource
from my_gurdy_description.resources import gurdy_urdf_text


@pytest.fixture(scope='module')
def harness():
    h = Harness(gurdy_urdf_text())
    h.load_params(resource('config', 'gurdy_control.yaml'))
    h.start('joint_state_controller', 'head_upperlegM1_joint_position_controller')
    yield h
    h.close()


def snapshot(h):
    return h.world.steps, h.robot.base_pose(), dict(h.robot.joint_positions())


def drain(queue, step, batch=20):
    """What the server's loop does while paused: one slice at a time until no request waits."""
    while True:
        k = queue.next_slice(batch)
        if not k:
            return
        step(k)
        queue.took(k, k)


def test_exactly_n_steps_while_paused_in_slices(harness):
    calls = []

    def step(k):
        calls.append(k)
        harness.step(k)
    before = harness.world.steps
    queue = stepping.StepQueue()
    request = queue.submit(45)
    drain(queue, step)
    assert request.wait(0) and request.success and request.message == '45 steps done'
    assert calls == [20, 20, 5]
    assert harness.world.steps == before + 45


def test_the_controllers_run_while_stepping(harness):
    c = harness.controller('head_upperlegM1_joint_position_controller')
    c.set_command(-1.0)
    queue = stepping.StepQueue()
    queue.submit(500)
    drain(queue, harness.step)
    assert harness.robot.joints['head_upperlegM1_joint'].position == pytest.approx(-1.0, abs=0.1)


@pytest.mark.parametrize('paused,steps,why', [
    (False, 10, 'the simulation is running: pause it first (/gazebo/pause_physics)'),
    (True, 0, 'steps must be > 0, got 0'),
    (True, -5, 'steps must be > 0, got -5'),
    (True, stepping.MAX_STEPS + 1, 'at most %d steps per call, got %d'
     % (stepping.MAX_STEPS, stepping.MAX_STEPS + 1)),
    (True, 2.5, 'steps must be a whole number, got 2.5'),
])
def test_refused_requests(paused, steps, why):
    assert stepping.refusal(paused, steps) == why
    assert stepping.refusal(True, stepping.MAX_STEPS) is None


def test_requests_queue_first_come_first_served():
    queue = stepping.StepQueue()
    first, second = queue.submit(30), queue.submit(5)
    slices = []
    drain(queue, slices.append)
    assert slices == [20, 10, 5]
    assert (first.done, second.done) == (30, 5) and first.success and second.success


def test_cancel_ends_the_running_and_the_queued_requests():
    queue = stepping.StepQueue()
    running, queued = queue.submit(1000), queue.submit(10)
    for _ in range(3):
        queue.took(queue.next_slice(20), 0)
    assert queue.cancel('pause_physics', 60) == 2
    assert running.wait(0) and queued.wait(0)
    assert not running.success and running.done == 60 and running.stamp == 60
    assert running.message == '60 of 1000 steps done: cancelled by pause_physics'
    assert queued.message == '0 of 10 steps done: cancelled by pause_physics'
    assert queue.next_slice(20) == 0 and len(queue) == 0
