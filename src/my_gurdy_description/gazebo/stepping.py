"""Stepping the paused world for clients (ROS-free): the rules of /gazebo/step_physics.

While the simulation is paused, a request for N > 0 physics steps runs exactly N lockstep
iterations (controllers, physics, sensors, as when it runs) and then replies with the sim time
reached. Refused, with the world unchanged, while it runs, for N <= 0 and for more than
MAX_STEPS in one call (the services wait for the stepping to end).
"""
from typing import NamedTuple

MAX_STEPS = 1000000          # per call: 1000 s sim at the default 1 ms step


def refusal(paused, steps):
    """Why a step request cannot run (one line), or None when it can."""
    if isinstance(steps, bool) or not isinstance(steps, int):
        return 'steps must be a whole number, got %r' % (steps,)
    if not paused:
        return 'the simulation is running: pause it first (/gazebo/pause_physics)'
    if steps <= 0:
        return 'steps must be > 0, got %d' % steps
    if steps > MAX_STEPS:
        return 'at most %d steps per call, got %d' % (MAX_STEPS, steps)
    return None


def run_steps(step, steps, batch, stop=lambda: False):
    """Call step(k) in batches of at most `batch` until `steps` are done or stop() is true;
    returns the number of steps taken."""
    done = 0
    while done < steps and not stop():
        k = min(batch, steps - done)
        step(k)
        done += k
    return done


class StepResult(NamedTuple):
    success: bool
    message: str
    steps_done: int


def step_paused(paused, steps, step, batch, stop=lambda: False):
    """The whole request: refused (nothing stepped) or `steps` steps through step(k)."""
    why = refusal(paused, steps)
    if why is not None:
        return StepResult(False, why, 0)
    done = run_steps(step, steps, batch, stop)
    return StepResult(done == steps, '%d steps done' % done, done)
