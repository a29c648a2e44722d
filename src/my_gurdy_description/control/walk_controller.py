"""The walking controller (ROS-free): cmd_vel walking in the control loop, as diff_drive_controller.

type: my_gurdy_description/WalkController (config/control/walk_controller.yaml). The cmd_vel
command, its timeout and its velocity and acceleration limits: control/cmd_vel.py. The limited
command drives the gait of the robot's legs (gait/walk.py, config/gait/walk.yaml as `gait`):
with a yaw joint on every leg the 2-D yaw gait, closed-loop on the base state handle (heading:
HeadingHold, velocity: VelocityHold); on the base model the wave gait (angular.z ignored while
it walks) and the turn on the spot (gait/spin.py, closed-loop on the yaw). A zero (or timed-out) command stands.
"""
from ..gait.holds import HeadingHold, VelocityHold
from ..gait.spin import SpinTurner, parse_turn_config
from ..gait.walk import YawWalkGait, gait_for_legs
from ..gait.walk_config import WALK_YAML, parse_walk_config
from .. import sim_math
from .cmd_vel import CmdVelInput, limit_all
from .legged import LeggedController, config_section


class WalkController(CmdVelInput, LeggedController):
    TYPE = 'my_gurdy_description/WalkController'

    def setup(self, params, namespace, hw):
        config = config_section(params, 'gait', WALK_YAML, parse_walk_config, namespace)
        self.gait = gait_for_legs(config, self.legs)
        self.turns = isinstance(self.gait, YawWalkGait)
        self.base = hw.base_state(params.get('base_state'))
        self.setup_cmd_vel(params, namespace)
        self.hold = self.velocity = self.spinner = None
        if self.turns:
            g = config.yaw_gait
            self.hold = HeadingHold(g.heading_gain, g.max_heading_rate)
            self.velocity = VelocityHold(g.velocity_gain, g.velocity_window, g.max_speed)
        else:
            turn = config_section(params, 'gait', WALK_YAML, parse_turn_config, namespace)
            self.spinner = SpinTurner(config, turn, self.legs, self.stand)
        self.stand_targets = self.stand()
        self.warned_wz = False

    def stand(self):
        targets = self.gait.stand()
        for leg in self.legs:                 # a yaw joint the gait does not drive holds 0
            if leg.yaw is not None:
                targets.setdefault(leg.yaw.name, 0.0)
        return targets

    # -- the behaviour (control loop) ------------------------------------------------------
    def starting(self, time):
        self.reset_cmd_vel()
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
        vx, vy, wz = self.cmd_vel_now(time)
        if not self.turns and (vx or vy) and wz:
            if not self.warned_wz:
                self.warned_wz = True
                self.event('angular.z ignored while walking: the base model turns only on the '
                           'spot (linear zero); yaw_joints:=true turns while it walks')
            wz = 0.0
        self.limited = limit_all(self.limits, (vx, vy, wz), self.limited, dt)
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
