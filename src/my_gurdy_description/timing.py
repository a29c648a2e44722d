"""Sim-time arithmetic shared by the simulator, its sensors and plugins (no ROS, no pybullet).

Any rate is taken, as Gazebo takes it; two rules decide at which physics steps an update falls
(a step k is at sim time k * dt):

* `SensorSchedule` (gazebo/sensors/Sensor.cc, Sensor::NeedsUpdate / Sensor::Update, gazebo11):
  a sensor of period P = 1 / <update_rate> keeps due times D, D + P, D + 2P, ... and updates at
  the first step at or after each (Update carries the lateness over in `updateDelay`); once it
  is a whole period late (P shorter than the step) it starts again from the step it updated at.
  So the mean rate is the requested one wherever the step allows (30 Hz at 1 ms: steps 34, 67,
  100, 134, ...), and every step when P <= dt; <update_rate> 0 = every step.
* `steps_after` (the model plugins' own throttles: gazebo_ros_control_plugin.cpp Update,
  gazebo_ros_imu.cpp / gazebo_ros_p3d.cpp UpdateChild, gazebo_ros_camera.cpp OnNewFrame): an
  update when `now - last >= period`, then `last = now`: every ceil(P / dt) steps (at least
  one). gazebo_ros_control passes that elapsed time to the controllers as their period.

A period shorter than the physics step is taken (one warning line, `faster_than_step`), as
gazebo_ros_control does ("Desired controller update period ... is faster than the gazebo
simulation period"). `steps_near_rate` rounds (the server's own pacing); `steps_in` is a
duration rounded to whole steps.
"""
import math

from .errors import GurdyError

# Gazebo's common::Time is whole nanoseconds: a due time within this many steps of a step (1 ns
# at a 1 ms step) is that step's, so 3 periods of 1/30 s fall on step 100 exactly.
EPS_STEPS = 1e-6


def period_of_rate(rate, what):
    """The period (s) of `rate` Hz; 0 (every step) for rate 0. GurdyError when negative or not
    finite."""
    if rate is None or rate == 0:
        return 0.0
    if not (rate > 0 and math.isfinite(rate)):
        raise GurdyError('%s rate must be >= 0 Hz, got %r' % (what, rate))
    return 1.0 / rate


def check_period(period, what):
    """`period` (s; None = 0 = every step) checked: GurdyError when negative or not finite."""
    if period is None or period == 0:
        return 0.0
    if not (period > 0 and math.isfinite(period)):
        raise GurdyError('%s period must be >= 0 s, got %r' % (what, period))
    return float(period)


def steps_after(period, time_step):
    """Steps between updates of a plugin throttled by `now - last >= period`: ceil(period / dt),
    at least 1 (period 0 = every step)."""
    if not period > 0:
        return 1
    return max(1, int(math.ceil(period / time_step - EPS_STEPS)))


def faster_than_step(period, time_step, what):
    """The one-line warning for a period shorter than the physics step (None otherwise)."""
    if 0 < period < time_step * (1 - EPS_STEPS):
        return ('%s: update period %g s (%g Hz) is faster than the physics step %g s: it '
                'updates every step, as Gazebo' % (what, period, 1.0 / period, time_step))
    return None


class SensorSchedule:
    """The steps at which a Gazebo sensor of period `period` (s, 0 = every step) updates, with
    physics step `time_step` (see the module docstring). `first(step)` starts it at `step` (the
    first update one period later) and returns that update's step; `after(step)`, called when
    it updated at `step`, returns the next one."""
    __slots__ = ('period', 'time_step', 'p', 'due')

    def __init__(self, period, time_step):
        self.period = float(period)
        self.time_step = time_step
        self.p = self.period / time_step      # the period in steps (not a whole number)
        self.due = 0.0

    def _step_of(self, due, after):
        return max(after + 1, int(math.ceil(due - EPS_STEPS)))

    def first(self, step):
        self.due = step + self.p
        return self._step_of(self.due, step)

    def after(self, step):
        late = step - self.due
        self.due = step + self.p if late >= self.p - EPS_STEPS else self.due + self.p
        return self._step_of(self.due, step)

    def steps(self, start, n):
        """The first `n` update steps after `start` (for tests and tools)."""
        out = [self.first(start)]
        while len(out) < n:
            out.append(self.after(out[-1]))
        return out


def steps_near_rate(rate, time_step):
    """Physics steps per update at about `rate` Hz (rounded, at least 1; rate <= 0 = every
    step)."""
    if not rate > 0:
        return 1
    return max(1, int(round(1.0 / (rate * time_step))))


def steps_in(seconds, time_step):
    """`seconds` of sim time as a whole number of physics steps (rounded)."""
    return int(round(seconds / time_step))
