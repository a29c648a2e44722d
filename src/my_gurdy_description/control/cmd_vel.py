"""The cmd_vel input of the walking behaviours (ROS-free): WalkController and PolicyController.

A command (set_command, which the ROS side calls for every <ns>/cmd_vel geometry_msgs/Twist:
linear.x, linear.y in base_link, m/s, angular.z rad/s) is stamped with the sim time of the first
control update that sees it; older than cmd_vel_timeout s sim, it counts as zero. Non-finite
commands are ignored, finite ones beyond the limits clamped (set_command says which). Limits per
axis, as diff_drive_controller's linear/x, linear/y, angular/z: has_velocity_limits,
max_velocity, has_acceleration_limits, max_acceleration.
"""
import math

from .legged import param_number

OK, CLAMPED, IGNORED = 'ok', 'clamped', 'ignored'
AXES = (('linear', 'x'), ('linear', 'y'), ('angular', 'z'))


class AxisLimits:
    """diff_drive_controller's SpeedLimiter for one axis (velocity and acceleration); `low` and
    `high` are the velocity bounds (-max_velocity, max_velocity unless narrowed)."""

    def __init__(self, params, where):
        def flag(key):
            return bool(params.get(key, False))
        self.max_velocity = (param_number(params, 'max_velocity', 0.0, where, positive=True)
                             if flag('has_velocity_limits') else math.inf)
        self.max_acceleration = (param_number(params, 'max_acceleration', 0.0, where,
                                              positive=True)
                                 if flag('has_acceleration_limits') else math.inf)
        self.low, self.high = -self.max_velocity, self.max_velocity

    def clamp(self, v):
        return max(self.low, min(self.high, v))

    def limit(self, v, last, dt):
        v = self.clamp(v)
        step = self.max_acceleration * dt
        return max(last - step, min(last + step, v))


def axis_limits(params, namespace):
    """[AxisLimits] of linear/x, linear/y, angular/z from a controller's params."""
    out = []
    for group, axis in AXES:
        section = (params.get(group) or {}).get(axis) or {}
        out.append(AxisLimits(section, '%s/%s/%s' % (namespace, group, axis)))
    return out


def limit_all(limits, values, last, dt):
    """The three axes' limited values one step of dt after `last`."""
    return tuple(lim.limit(v, prev, dt) for lim, v, prev in zip(limits, values, last))


class CmdVelInput:
    """The cmd_vel input of a controller (a mixin: see the module docstring). The controller
    calls setup_cmd_vel(params, namespace) once, reset_cmd_vel() in starting() and
    cmd_vel_now(time) in each tick of its control loop."""

    def setup_cmd_vel(self, params, namespace):
        self.timeout = param_number(params, 'cmd_vel_timeout', 0.5, namespace, positive=True)
        self.limits = axis_limits(params, namespace)
        self._received = (0.0, 0.0, 0.0, 0)    # the latest command and its sequence number
        self._seen = 0
        self.cmd_time = None

    # -- the command (any thread) ----------------------------------------------------------
    def set_command(self, vx, vy, wz):
        """Store a cmd_vel command: IGNORED (non-finite, nothing changes), CLAMPED (beyond the
        velocity limits) or OK."""
        values = (vx, vy, wz)
        if not all(isinstance(v, (int, float)) and math.isfinite(v) for v in values):
            self.rejected_commands += 1
            return IGNORED
        clamped = tuple(lim.clamp(float(v)) for lim, v in zip(self.limits, values))
        self._received = clamped + (self._received[3] + 1,)      # one tuple: an atomic swap
        return CLAMPED if clamped != tuple(float(v) for v in values) else OK

    @property
    def command_received(self):
        return self._received[:3]

    # -- the control loop ------------------------------------------------------------------
    def reset_cmd_vel(self):
        self._received = (0.0, 0.0, 0.0, self._received[3])
        self._seen, self.cmd_time = self._received[3], None

    def cmd_vel_now(self, time):
        """The command in force at sim `time` (zero when none came or it timed out)."""
        vx, vy, wz, seq = self._received
        if seq != self._seen:
            self._seen, self.cmd_time = seq, time
        if self.cmd_time is None or time - self.cmd_time > self.timeout + 1e-9:
            return 0.0, 0.0, 0.0
        return vx, vy, wz
