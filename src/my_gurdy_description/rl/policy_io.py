"""Observation and action of a Gurdy walking policy: the one implementation the environment
(rl/env.py) and a ros_control controller in the loop both call, so the two see the same numbers.

Joints: the leg joints of the robot's leg map (gait/legs.py), leg by leg (M1, M2, M3), each leg's
yaw (the yaw_joints variant only), hip (`upper`) and knee (`lower`): 6 on the course's model, 9 on
the yaw variant. Their neutral pose is the walking controller's stand pose (config/gait/walk.yaml
through gait/walk.py), so action 0 stands as `gurdy_walk.launch` does.

Action: n numbers in [-1, 1] -> position targets stand + action_scale * a, clipped to the joint
limits (what effort_controllers/JointPositionController would clamp them to anyway).

Observation (float32), in this order (`observation_names()` spells each entry):
  joint positions (n, rad), joint velocities (n, rad/s),
  gravity in the IMU frame (3: the IMU orientation without its heading, a unit vector; (0, 0, -1)
      standing level), the IMU's angular rate in its own frame (3, rad/s, REP 145),
  the previous action (n), the gait clock (sin, cos of 2 pi f t, t the time since the episode's
      first action), the command (3: vx, vy m/s in base_link, wz rad/s, each divided by the env
      config's observation.command_scale),
  with observation.clock_command (6 more): the scaled command times the clock (vx sin, vx cos,
      vy sin, vy cos, wz sin, wz cos). A linear policy cannot otherwise make a gait whose phase
      depends on the command: walking backward needs the hips' swing reversed against the knees',
      which a constant added to every joint's target does not do. Without the section (a policy
      file made before it), scale 1 and no products.
  with observation.bias: 1 (a linear policy's constant term: a gait's mean pose need not flip
      with the command, which matters where a joint stands at its limit, as Gurdy's hips do),
  with observation.command_parts (18 more): the positive and negative parts of each scaled
      command entry (vx+, vx-, vy+, vy-, wz+, wz-), then each part times the clock (sin, cos):
      every direction gets a gait of its own, not the mirror image of the opposite one.
  with observation.heading_parts (18 more): each command part (as in command_parts) times the
      heading error over heading_limit (order 1; the error as below), alone and times the clock:
      every direction's gait gets a heading correction of its own, learnt with it.
The command in every command entry is the one the policy is to follow: with
observation.heading_gain k > 0 its scaled wz is less k times the heading error (rad, clipped to
+-heading_limit), the IMU's heading less a reference that starts at the heading of the first
observation (time 0) and turns with the commanded wz. So the policy holds its heading with the
turns it learns for wz, a yaw rate command in proportion to the error (as a heading-hold loop of
a walking controller).
"""
import math

import numpy as np

from ..gait.config import read_yaml
from ..gait.walk import gait_for_legs
from ..gait.walk_config import WALK_YAML, parse_walk_config

ROLES = ('yaw', 'upper', 'lower')


def stand_pose(legs, walk_config=None):
    """{joint: rad} of the walking controller's stand pose for this leg map (a yaw joint the gait
    does not drive holds 0, as control/walk_controller.py does)."""
    config = walk_config or parse_walk_config(read_yaml(WALK_YAML), str(WALK_YAML))
    pose = gait_for_legs(config, legs).stand()
    for leg in legs:
        if leg.yaw is not None:
            pose.setdefault(leg.yaw.name, 0.0)
    return pose


class PolicyIO:
    """See the module docstring. `legs`: a gait.legs.LegMap; `config`: the env config (rl/config.py:
    action_scale, gait_clock_hz)."""

    def __init__(self, legs, config, stand=None):
        self.joints = legs.joints(*ROLES)
        self.n = len(self.joints)
        limits = {j.name: (j.lower, j.upper) for leg in legs for j in
                  (leg.joint(r) for r in ROLES) if j is not None}
        self.lower = np.array([limits[j][0] for j in self.joints])
        self.upper = np.array([limits[j][1] for j in self.joints])
        stand = stand or stand_pose(legs)
        # the stand pose within the limits, as the controllers would clamp it
        self.stand = np.clip([stand[j] for j in self.joints], self.lower, self.upper)
        self.action_scale = float(config['action_scale'])
        self.clock_hz = float(config['gait_clock_hz'])
        observation = config.get('observation') or {}
        self.command_scale = tuple(float(v) for v in observation.get('command_scale', (1, 1, 1)))
        self.clock_command = bool(observation.get('clock_command', False))
        self.bias = bool(observation.get('bias', False))
        self.command_parts = bool(observation.get('command_parts', False))
        self.heading_gain = float(observation.get('heading_gain', 0.0))
        self.heading_limit = float(observation.get('heading_limit', 1.0))
        self.heading_parts = bool(observation.get('heading_parts', False))
        self.obs_size = (3 * self.n + 11 + (6 if self.clock_command else 0)
                         + (1 if self.bias else 0) + (18 if self.command_parts else 0)
                         + (18 if self.heading_parts else 0))
        self._reference = self._last_time = None

    def observation_names(self):
        n = self.joints
        return ([j + '/position' for j in n] + [j + '/velocity' for j in n]
                + ['imu/gravity_' + a for a in 'xyz'] + ['imu/angular_velocity_' + a for a in 'xyz']
                + [j + '/previous_action' for j in n] + ['clock/sin', 'clock/cos']
                + ['command/vx', 'command/vy', 'command/wz']
                + (['clock_command/%s_%s' % (a, f) for a in ('vx', 'vy', 'wz') for f in ('sin', 'cos')]
                   if self.clock_command else [])
                + (['bias'] if self.bias else [])
                + (['command_parts/%s%s' % (a, s) for a in ('vx', 'vy', 'wz') for s in '+-']
                   + ['command_parts/%s%s_%s' % (a, s, f) for a in ('vx', 'vy', 'wz')
                      for s in '+-' for f in ('sin', 'cos')] if self.command_parts else [])
                + (['heading_parts/%s%s%s' % (a, s, f) for a in ('vx', 'vy', 'wz') for s in '+-'
                    for f in ('', '_sin', '_cos')] if self.heading_parts else []))

    def targets(self, action):
        """Joint position targets (float64, self.joints' order) for an action."""
        a = np.clip(np.asarray(action, np.float64), -1.0, 1.0)
        return np.minimum(np.maximum(self.stand + self.action_scale * a, self.lower), self.upper)

    def clock(self, time):
        phase = 2.0 * math.pi * self.clock_hz * time
        return math.sin(phase), math.cos(phase)

    def observation(self, positions, velocities, orientation, angular_velocity, previous_action,
                    time, command):
        """The observation vector; orientation (x, y, z, w) world, angular_velocity in the IMU
        frame, time since the episode's first action, command (vx, vy, wz)."""
        x, y, z, w = orientation
        norm2 = x * x + y * y + z * z + w * w
        # R(q)^T (0, 0, -1): minus the third row of the rotation matrix (any norm > 0)
        gravity = (-2.0 * (x * z - w * y) / norm2, -2.0 * (y * z + w * x) / norm2,
                   -1.0 + 2.0 * (x * x + y * y) / norm2)
        out = np.empty(self.obs_size, np.float32)
        n = self.n
        out[:n] = positions
        out[n:2 * n] = velocities
        out[2 * n + 6:3 * n + 6] = previous_action
        out[2 * n:2 * n + 6] = gravity + tuple(angular_velocity)
        clock = self.clock(time)
        scaled = [c / k for c, k in zip(command, self.command_scale)]
        error = (self.heading_error(orientation, time, command[2])
                 if self.heading_gain or self.heading_parts else 0.0)
        if self.heading_gain:
            scaled[2] -= self.heading_gain * error
        out[3 * n + 6:3 * n + 11] = clock + tuple(scaled)
        k = 3 * n + 11
        if self.clock_command:
            out[k:k + 6] = [c * f for c in scaled for f in clock]
            k += 6
        if self.bias:
            out[k] = 1.0
            k += 1
        parts = [p for c in scaled for p in (max(c, 0.0), max(-c, 0.0))]
        if self.command_parts:
            out[k:k + 6] = parts
            out[k + 6:k + 18] = [p * f for p in parts for f in clock]
            k += 18
        if self.heading_parts:
            e = error / self.heading_limit
            out[k:k + 18] = [p * e * f for p in parts for f in (1.0,) + clock]
        return out

    def heading_error(self, orientation, time, wz):
        """rad in [-heading_limit, heading_limit]: the heading of orientation (x, y, z, w) less the
        reference (see the module docstring), which this call moves on to `time` at `wz`."""
        x, y, z, w = orientation
        heading = math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))
        if time <= 0.0 or self._reference is None:
            self._reference = heading
        else:
            self._reference += wz * (time - self._last_time)
        self._last_time = time
        error = math.remainder(heading - self._reference, 2.0 * math.pi)
        return min(max(error, -self.heading_limit), self.heading_limit)
