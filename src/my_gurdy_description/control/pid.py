"""control_toolbox::Pid (noetic-devel), ROS-free and in plain floats.

    cmd = p*e + i_term + d*e_dot
    i_error += dt*e
    antiwindup:     i_error clamped to [i_min/i, i_max/i] (sorted; only when i != 0),
                    i_term = i*i_error
    no antiwindup:  i_term = clamp(i*i_error, i_min, i_max)

So with i_clamp = 0 (the default) the integral term is always 0, whatever i is.
compute_command(e, dt) takes e_dot as the finite difference of e against the previous call
(against 0 right after reset(), as upstream); dt == 0 or a NaN/inf error returns 0.0 and leaves
the state untouched. Gains are swapped as one tuple, so a dynamic_reconfigure thread can change
them while the control loop runs.
"""
import math
from typing import NamedTuple

from ..errors import GurdyError

INF = float('inf')
# The most |gain| a pid parameter may hold, at load and through dynamic_reconfigure: the ranges
# of control_toolbox's Parameters.cfg (the reconfigure server upstream offers for every Pid;
# it would clamp a value beyond them silently). A NaN, inf or a value beyond is refused.
GAIN_LIMITS = {'p': 100000.0, 'i': 1000.0, 'd': 1000.0, 'i_clamp': 1000.0,
               'i_clamp_min': 1000.0, 'i_clamp_max': 1000.0}


class Gains(NamedTuple):
    p: float = 0.0
    i: float = 0.0
    d: float = 0.0
    i_max: float = 0.0
    i_min: float = -0.0
    antiwindup: bool = False


def _clamp(value, low, high):
    """boost::algorithm::clamp."""
    if value < low:
        return low
    if high < value:
        return high
    return value


class Pid:
    """A PID loop with control_toolbox's update rules (see the module docstring)."""

    __slots__ = ('gains', 'p_error_last', 'p_error', 'i_error', 'd_error', 'cmd')

    def __init__(self, p=0.0, i=0.0, d=0.0, i_max=0.0, i_min=-0.0, antiwindup=False):
        self.set_gains(p, i, d, i_max, i_min, antiwindup)
        self.reset()

    def set_gains(self, p, i, d, i_max, i_min, antiwindup=False):
        """Swap all gains at once (safe against a concurrent compute_command)."""
        self.gains = Gains(float(p), float(i), float(d), float(i_max), float(i_min),
                           bool(antiwindup))

    def reset(self):
        self.p_error_last = 0.0
        self.p_error = 0.0
        self.i_error = 0.0
        self.d_error = 0.0
        self.cmd = 0.0

    def compute_command(self, error, dt):
        """Command for `error` (target - state) after `dt` seconds; e_dot by finite difference."""
        if dt == 0.0 or not -INF < error < INF:
            return 0.0
        error_dot = self.d_error
        if dt > 0.0:
            error_dot = (error - self.p_error_last) / dt
            self.p_error_last = error
        return self.compute_command_with_rate(error, error_dot, dt)

    def compute_command_with_rate(self, error, error_dot, dt):
        """Command for `error` and a given `error_dot` (control_toolbox's 3-argument form)."""
        p, i, d, i_max, i_min, antiwindup = self.gains
        self.p_error = error
        self.d_error = error_dot
        if dt == 0.0 or not -INF < error < INF or not -INF < error_dot < INF:
            return 0.0
        self.i_error += dt * error
        if antiwindup:
            if i != 0.0:
                low, high = i_min / i, i_max / i
                if high < low:
                    low, high = high, low
                self.i_error = _clamp(self.i_error, low, high)
            i_term = i * self.i_error
        else:
            i_term = _clamp(i * self.i_error, i_min, i_max)
        self.cmd = p * error + i_term + d * error_dot
        return self.cmd


def _number(params, key, namespace, default):
    value = params.get(key, default)
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise GurdyError("pid parameter '%s' must be a number, got %r (namespace: %s)"
                         % (key, value, namespace))
    why = gain_refusal(key, value)
    if why:
        raise GurdyError('%s (namespace: %s)' % (why, namespace))
    return float(value)


def gain_refusal(key, value):
    """Why pid parameter `key` cannot take `value` (one line), or None."""
    limit = GAIN_LIMITS.get(key)
    if limit is not None and not (math.isfinite(value) and abs(value) <= limit):
        return "pid parameter '%s' must be finite and within [-%g, %g], got %r" % (
            key, limit, limit, value)
    return None


def gains_from_params(params, namespace):
    """Pid::init(nh) on a parameter dict (the contents of `<controller>/pid`).

    p is required; i, d, i_clamp default to 0; i_clamp sets [-|i_clamp|, |i_clamp|];
    i_clamp_min / i_clamp_max, when present, override as -|v| / |v|; antiwindup defaults to false.
    Differs from upstream only in failing loudly on a non-numeric value (upstream silently
    falls back to the default)."""
    if not isinstance(params, dict) or 'p' not in params:
        raise GurdyError('No p gain specified for pid.  Namespace: %s' % namespace)
    i_clamp = abs(_number(params, 'i_clamp', namespace, 0.0))
    i_max, i_min = i_clamp, -i_clamp
    if 'i_clamp_min' in params:
        i_min = -abs(_number(params, 'i_clamp_min', namespace, 0.0))
    if 'i_clamp_max' in params:
        i_max = abs(_number(params, 'i_clamp_max', namespace, 0.0))
    antiwindup = params.get('antiwindup', False)
    if not isinstance(antiwindup, bool):
        raise GurdyError("pid parameter 'antiwindup' must be true or false, got %r (namespace: %s)"
                         % (antiwindup, namespace))
    return Gains(_number(params, 'p', namespace, None), _number(params, 'i', namespace, 0.0),
                 _number(params, 'd', namespace, 0.0), i_max, i_min, antiwindup)


def pid_from_params(params, namespace):
    """A reset Pid with the gains of a `<controller>/pid` parameter dict."""
    return Pid(*gains_from_params(params, namespace))
