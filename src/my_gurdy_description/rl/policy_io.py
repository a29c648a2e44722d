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
        self.obs_size = 3 * self.n + 11 + (6 if self.clock_command else 0)

    def observation_names(self):
        n = self.joints
        return ([j + '/position' for j in n] + [j + '/velocity' for j in n]
                + ['imu/gravity_' + a for a in 'xyz'] + ['imu/angular_velocity_' + a for a in 'xyz']
                + [j + '/previous_action' for j in n] + ['clock/sin', 'clock/cos']
                + ['command/vx', 'command/vy', 'command/wz']
                + (['clock_command/%s_%s' % (a, f) for a in ('vx', 'vy', 'wz') for f in ('sin', 'cos')]
                   if self.clock_command else []))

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
        out[3 * n + 6:3 * n + 11] = clock + tuple(scaled)
        if self.clock_command:
            out[3 * n + 11:] = [c * f for c in scaled for f in clock]
        return out
