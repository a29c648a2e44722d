"""Sim-time arithmetic shared by the simulator, its sensors and plugins (no ROS, no pybullet).

Rates and periods become whole numbers of physics steps here, in one place: the strict forms
(`steps_per_period`, `steps_per_rate`) refuse a period that is not a multiple of the physics step,
as rates are checked at start; `steps_near_rate` rounds (Gazebo plugins whose <updateRate> is
only a wish); `steps_in` is a duration rounded to whole steps.
"""
import math

from .errors import GurdyError


def steps_per_period(period, time_step, what):
    """Whole number of physics steps in `period` (s); GurdyError unless it divides exactly."""
    if period is None or period == 0:
        return 1
    if not (period > 0 and math.isfinite(period)):
        raise GurdyError('%s period must be > 0, got %r' % (what, period))
    n = round(period / time_step)
    if n < 1 or abs(n * time_step - period) > 1e-9 * max(1.0, period):
        raise GurdyError('%s period %g s is not a multiple of the physics step %g s'
                         % (what, period, time_step))
    return int(n)


def steps_per_rate(rate, time_step, what):
    """Physics steps per update at `rate` Hz (0 = every step); GurdyError unless the physics
    rate is divisible by it."""
    if rate == 0:
        return 1
    if not (rate > 0 and math.isfinite(rate)):
        raise GurdyError('%s rate must be >= 0, got %r' % (what, rate))
    return steps_per_period(1.0 / rate, time_step, '%s (%g Hz)' % (what, rate))


def steps_near_rate(rate, time_step):
    """Physics steps per update at about `rate` Hz (rounded, at least 1; rate <= 0 = every
    step)."""
    if not rate > 0:
        return 1
    return max(1, int(round(1.0 / (rate * time_step))))


def steps_in(seconds, time_step):
    """`seconds` of sim time as a whole number of physics steps (rounded)."""
    return int(round(seconds / time_step))
