"""The walking controller (ROS-free): cmd_vel walking in the control loop, as diff_drive_controller.

type: my_gurdy_description/WalkController (config/control/walk_controller.yaml). The command (set_command,
which the ROS side calls for every <ns>/cmd_vel geometry_msgs/Twist: linear.x, linear.y in
base_link, m/s, angular.z rad/s) is stamped with the sim time of the first control update that
sees it; older than cmd_vel_timeout s sim, it counts as zero. Non-finite commands are ignored,
finite ones beyond the limits clamped (set_command says which). Limits per axis, as
diff_drive_controller's linear/x, linear/y, angular/z: has_velocity_limits, max_velocity,
has_acceleration_limits, max_acceleration. The limited command drives the gait of the robot's
legs (gait/walk.py, config/gait/walk.yaml as `gait`): with a yaw joint on every leg the 2-D yaw
gait, closed-loop on the base state handle (heading: HeadingHold, velocity: VelocityHold); on
the base model the wave gait (angular.z ignored while it walks) and the turn on the spot
(gait/spin.py, closed-loop on the yaw). A zero (or timed-out) command stands.
"""
import math

from ..gait.holds import HeadingHold, VelocityHold
from ..gait.spin import SpinTurner, parse_turn_config
from ..gait.walk import YawWalkGait, gait_for_legs
from ..gait.walk_config import WALK_YAML, parse_walk_config
from .. import sim_math
from .legged import LeggedController, config_section, param_number

OK, CLAMPED, IGNORED = 'ok', 'clamped', 'ignored'
AXES = (('linear', 'x'), ('linear', 'y'), ('angular', 'z'))


class AxisLimits:
    """diff_drive_controller's SpeedLimiter for one axis (velocity and acceleration)."""

    def __init__(self, params, where):
        def flag(key):
            return bool(params.get(key, False))
        self.max_velocity = (param_number(params, 'max_velocity', 0.0, where, positive=True)
                             if flag('has_velocity_limits') else math.inf)
        self.max_acceleration = (param_number(params, 'max_acceleration', 0.0, where,
                                              positive=True)
                                 if flag('has_acceleration_limits') else math.inf)

    def clamp(self, v):
        return max(-self.max_velocity, min(self.max_velocity, v))

    def limit(self, v, last, dt):
        v = self.clamp(v)
        step = self.max_acceleration * dt
        return max(last - step, min(last + step, v))


class WalkController(LeggedController):
    TYPE = 'my_gurdy_description/WalkController'

    def setup(self, params, namespace, hw):
        config = config_section(params, 'gait', WALK_YAML, parse_walk_config, namespace)
        self.gait = gait_for_legs(config, self.legs)
        self.turns = isinstance(self.gait, YawWalkGait)
        self.base = hw.base_state(params.get('base_state'))
        self.timeout = param_number(params, 'cmd_vel_timeout', 0.5, namespace, positive=True)
        self.limits = []
        for group, axis in AXES:
            section = (params.get(group) or {}).get(axis) or {}
            self.limits.append(AxisLimits(section, '%s/%s/%s' % (namespace, group, axis)))
        self.hold = self.velocity = self.spinner = None
        if self.turns:
            g = config.yaw_gait
            self.hold = HeadingHold(g.heading_gain, g.max_heading_rate)
            self.velocity = VelocityHold(g.velocity_gain, g.velocity_window, g.max_speed)
        else:
            turn = config_section(params, 'gait', WALK_YAML, parse_turn_config, namespace)
            self.spinner = SpinTurner(config, turn, self.legs, self.stand)
        self.stand_targets = self.stand()
        self._received = (0.0, 0.0, 0.0, 0)    # the latest command and its sequence number
        self._seen = 0
        self.cmd_time = None
        self.warned_wz = False

    def stand(self):
        targets = self.gait.stand()
        for leg in self.legs:                 # a yaw joint the gait does not drive holds 0
            if leg.yaw is not None:
                targets.setdefault(leg.yaw.name, 0.0)
        return targets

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

    # -- the behaviour (control loop) ------------------------------------------------------
    def starting(self, time):
        self._received = (0.0, 0.0, 0.0, self._received[3])
        self._seen, self.cmd_time = self._received[3], None
        super().starting(time)

    def begin(self, time):
        self.limited = (0.0, 0.0, 0.0)
        self.standing = False
        self.gait_time = 0.0
        self._reset_loops()
        self.command(self.stand_targets)

    def _reset_loops(self):
        for loop in (self.hold, self.velocity, self.spinner):
            if loop is not None:
                loop.reset()

    def behaviour(self, time, dt):
        vx, vy, wz, seq = self._received
        if seq != self._seen:
            self._seen, self.cmd_time = seq, time
        if self.cmd_time is None or time - self.cmd_time > self.timeout + 1e-9:
            vx = vy = wz = 0.0
        if not self.turns and (vx or vy) and wz:
            if not self.warned_wz:
                self.warned_wz = True
                self.event('angular.z ignored while walking: the base model turns only on the '
                           'spot (linear zero); yaw_joints:=true turns while it walks')
            wz = 0.0
        self.limited = tuple(lim.limit(v, last, dt)
                             for lim, v, last in zip(self.limits, (vx, vy, wz), self.limited))
        vx, vy, wz = self.limited
        if abs(vx) < 1e-9 and abs(vy) < 1e-9 and abs(wz) < 1e-9:
            if self.standing:
                return None
            self.standing, self.gait_time = True, 0.0
            self._reset_loops()
            return self.stand_targets
        self.standing = False
        base = self.base
        x, y = base.position[0], base.position[1]
        yaw = sim_math.rpy_from_quaternion(base.orientation)[2]
        if self.spinner is not None and vx == 0 and vy == 0:
            return self.spinner.targets(time, yaw, wz)
        self.gait_time += dt
        if self.turns:
            vx, vy = self.velocity.command(self.gait_time, x, y, yaw, vx, vy)
            wz = self.hold.rate(self.gait_time, yaw, wz)
        return self.gait.targets(self.gait_time, vx, vy, wz)
