"""GurdyWalk-v0: Gurdy follows a commanded planar velocity, as a gymnasium environment.

A thin layer on the ROS-free harness (sim/harness.py): the World, the hardware interface and the
course's effort_controllers/JointPositionController of every leg joint (config/gurdy_control.yaml,
plus config/control/yaw_joints.yaml for the yaw variant) that `roslaunch` runs, stepped by the
same lockstep loop at 1 kHz. One env step hands the controllers new position targets
(rl/policy_io.py) and steps the loop 1000 / policy_rate times; nothing else steps the physics.

    env = gymnasium.make('GurdyWalk-v0', variant='yaw_joints', render_mode='rgb_array')

reset(seed): /gazebo/reset_simulation (a freshly built world: the same seed gives the same
trajectory bit for bit, whatever ran before), the command drawn from config/rl/walk.yaml's
ranges for the variant (per axis, or one of its directions at a drawn speed, then the next
direction every command_seconds; or options={'command': (vx, vy, wz)}, held), domain randomisation drawn and
applied (rl/randomise.py), then settle_seconds standing. The robot spawns in the walking
controller's stand pose. step(action) -> observation (rl/policy_io.py), reward (config's reward
section; see the README), terminated when the fall classifier the fall-recovery controller runs
(gait/fall.py on the IMU's orientation) reports a fallen state, truncated after episode_seconds.
Observations come from the IMU of the URDF's gazebo_ros_imu plugin (sensors/imu.py, its
angular rate in the IMU frame as ros_control's IMU handle gives it) and the joints' states.
"""
import collections
import copy
import math
import os
import tempfile

import gymnasium as gym
import numpy as np

from .. import sim_math
from ..control.bank import J_POS, J_VEL
from ..description.generate import run_xacro
from ..errors import GurdyError
from ..gait import ik
from ..gait.fall import load_fall_config, FallClassifier
from ..gait.legs import LegMap
from ..resources import resource
from ..sensors.imu import Imu
from ..sim.harness import Harness
from . import randomise
from .config import VARIANTS, load_env_config
from .policy_io import PolicyIO

XACRO = resource('urdf', 'gurdy.urdf.xacro')
CONTROL_YAML = {'base': [resource('config', 'gurdy_control.yaml')],
                'yaw_joints': [resource('config', 'gurdy_control.yaml'),
                               resource('config', 'control', 'yaw_joints.yaml')]}
POSITION_CONTROLLER = 'effort_controllers/JointPositionController'
SPAWN_CLEARANCE = 0.002     # m between the feet and the ground at spawn


def model_xml(variant):
    """The URDF of a variant: urdf/gurdy.urdf.xacro with yaw_joints:=true|false."""
    if variant not in VARIANTS:
        raise GurdyError('variant must be one of %s, got %r' % (', '.join(VARIANTS), variant))
    return run_xacro(XACRO, {'yaw_joints': 'true' if variant == 'yaw_joints' else 'false'})


class GurdyWalkEnv(gym.Env):
    """See the module docstring. config: None (config/rl/walk.yaml), a path or a mapping;
    further keywords override its top-level keys (e.g. randomisation={'enabled': False})."""
    metadata = {'render_modes': ['rgb_array'], 'render_fps': 50}

    def __init__(self, variant='base', config=None, render_mode=None, **overrides):
        if render_mode is not None and render_mode not in self.metadata['render_modes']:
            raise GurdyError('render_mode must be None or rgb_array, got %r' % (render_mode,))
        self.variant = variant
        self.config = load_env_config(config, **overrides)
        self.render_mode = render_mode
        self.urdf_xml = model_xml(variant)
        legs = LegMap.from_urdf(self.urdf_xml)
        self.io = PolicyIO(legs, self.config)
        stand = dict(zip(self.io.joints, self.io.stand.tolist()))
        self.harness = Harness(self.urdf_xml, pose=((0.0, 0.0, self._spawn_height(legs, stand)),
                                                    (0.0, 0.0, 0.0)), joint_positions=stand)
        try:
            self._start_controllers(variant)
        except GurdyError:
            self.harness.close()
            raise
        self.robot = self.harness.robot
        world = self.harness.world
        self.time_step = world.time_step
        self.substeps = int(round(1.0 / (self.config['policy_rate'] * self.time_step)))
        if self.substeps < 1 or abs(self.substeps * self.time_step * self.config['policy_rate']
                                    - 1.0) > 1e-9:
            raise GurdyError('policy_rate %g Hz is not a whole divisor of the physics rate %g Hz'
                             % (self.config['policy_rate'], 1.0 / self.time_step))
        self.dt = self.substeps * self.time_step
        self.metadata = dict(self.metadata, render_fps=self.config['policy_rate'])  # a frame a step
        self.max_steps = int(round(self.config['episode_seconds'] / self.dt))
        self.settle_steps = int(round(self.config['settle_seconds'] / self.time_step))
        self.command_steps = int(round(self.config['command_seconds'] / self.dt))
        cols = self.robot.hw.bank_columns
        columns = [cols.column[j] for j in self.io.joints]
        contiguous = columns == list(range(columns[0], columns[0] + len(columns)))
        self._columns = slice(columns[0], columns[-1] + 1) if contiguous else np.array(columns)
        self._bank = world.bank
        imu = self.robot.gazebo.imus[0]
        self.imu = Imu(imu.body_name, self.time_step, frame_name=imu.frame_name,
                       gaussian_noise=imu.gaussian_noise, rpy_offset=imu.rpy_offset,
                       gravity=world.gravity, rep145=True, seed=self.config['imu_noise_seed'])
        self._imu_on_root = imu.body_name in (None, '', self.robot.parsed.root_link)
        self.fall_config = load_fall_config()
        self.classifier = FallClassifier(self.fall_config.classifier)
        self.nominal = randomise.nominal(self.robot, self.controllers)
        self.links = list(self.robot.link_index)
        n = self.io.n
        self.action_space = gym.spaces.Box(-1.0, 1.0, (n,), np.float32)
        self.observation_space = gym.spaces.Box(-np.inf, np.inf, (self.io.obs_size,), np.float32)
        self._replay = None
        self._urdf_dir = None
        self.command = (0.0, 0.0, 0.0)
        self._schedule = None
        self.draw = None
        self._reset_state()

    def _start_controllers(self, variant):
        """Load the variant's controller YAML files and start the position controller of every
        leg joint, in the policy's joint order (self.controllers)."""
        for path in CONTROL_YAML[variant]:
            self.harness.load_params(path)
        params = self.harness.params(self.harness.namespace) or {}
        by_joint = {v.get('joint'): k for k, v in params.items()
                    if isinstance(v, dict) and v.get('type') == POSITION_CONTROLLER}
        missing = [j for j in self.io.joints if j not in by_joint]
        if missing:
            raise GurdyError('no position controller for joint(s) %s' % ', '.join(missing))
        self.controllers = self.harness.start(*(by_joint[j] for j in self.io.joints))

    @staticmethod
    def _spawn_height(legs, stand):
        """base_link height with the lowest foot on the ground in the stand pose."""
        return max(ik.foot_position(leg, stand[leg.hip.name], stand[leg.knee.name])[2]
                   + leg.foot_radius for leg in legs) + SPAWN_CLEARANCE

    def _reset_state(self):
        self.steps = 0
        self.prev_action = np.zeros(self.io.n, np.float32)
        self.t0 = self.harness.time

    # ------------------------------------------------------------------------ gymnasium API
    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        rng = self.np_random
        ranges = self.config['command'][self.variant]
        command = (options or {}).get('command')
        self._schedule = None
        if command is None and 'directions' in ranges:
            self._schedule = int(rng.integers(len(ranges['directions'])))
            command = self._draw_command()
        elif command is None:
            command = tuple(float(rng.uniform(*ranges[a])) for a in ('vx', 'vy', 'wz'))
        self.command = tuple(float(c) for c in command)
        if len(self.command) != 3 or not all(math.isfinite(c) for c in self.command):
            raise GurdyError('command must be 3 finite numbers, got %r' % (command,))
        rand = self.config['randomisation']
        self.harness.reset_simulation()
        if rand['enabled']:
            self.draw = randomise.sample(rng, rand, self.links, self.time_step)
            randomise.apply(self.robot, self.controllers, self.nominal, self.draw)
        else:
            self.draw = None
        self.latency = self.draw['latency_steps'] if self.draw else 0
        self.classifier.reset()
        self.imu.start(self.harness.time, self.robot.imu_body_state(self.imu.body_name))
        if self.settle_steps:
            self.harness.step(self.settle_steps)
        self._reset_state()
        obs, (pos, yaw, tilt, state) = self._observe()
        self._pose = (pos, yaw)
        self._heading = self._turned = 0.0
        self._history = collections.deque([(self.harness.time, pos[0], pos[1], 0.0)])
        info = self._info(state, (0.0, 0.0, 0.0))
        info['randomisation'] = copy.deepcopy(self.draw)
        return obs, info

    def step(self, action):
        action = np.clip(np.asarray(action, np.float32), -1.0, 1.0)
        if action.shape != self.action_space.shape:
            raise GurdyError('action must have shape %s, got %s'
                             % (self.action_space.shape, action.shape))
        targets = self.io.targets(action).tolist()
        late = min(self.latency, self.substeps)
        if late:
            self.harness.step(late)
        for c, t in zip(self.controllers, targets):
            c.set_command(t)
        self.harness.step(self.substeps - late)
        previous = self.prev_action
        self.prev_action = action
        self.steps += 1
        command = self.command
        if self._schedule is not None and self.command_steps and \
                self.steps % self.command_steps == 0:
            self._schedule += 1
            self.command = self._draw_command()
        obs, (pos, yaw, tilt, state) = self._observe()
        (x0, y0, _), yaw0 = self._pose
        self._pose = (pos, yaw)
        dx, dy = pos[0] - x0, pos[1] - y0
        c, s = math.cos(yaw0), math.sin(yaw0)
        velocity = ((c * dx + s * dy) / self.dt, (-s * dx + c * dy) / self.dt,
                    math.remainder(yaw - yaw0, 2 * math.pi) / self.dt)
        self._heading += velocity[2] * self.dt
        self._turned += command[2] * self.dt
        fallen = state in self.fall_config.recovery.fallen_states
        reward = self._reward(command, self._window_velocity(pos, yaw), self.prev_action - previous,
                              tilt, fallen)
        truncated = self.steps >= self.max_steps and not fallen
        return obs, reward, fallen, truncated, self._info(state, velocity)

    def _observe(self):
        """(observation, (base position, yaw, tilt rad, fall state)) now."""
        time = self.harness.time
        robot = self.robot
        if self._imu_on_root:          # the state imu_body_state gives, with one pose read
            pos, q = robot.base_pose()
            lin, ang = robot.base_twist()
            reading = self.imu.update(time, (q, ang, lin))
        else:
            reading = self.imu.update(time, robot.imu_body_state(self.imu.body_name))
            pos, q = robot.base_pose()
        J = self._bank.J
        obs = self.io.observation(J[J_POS, self._columns], J[J_VEL, self._columns],
                                  reading.orientation, reading.angular_velocity,
                                  self.prev_action, time - self.t0, self.command)
        fall_state = self.classifier.update(reading.orientation, time)
        yaw = sim_math.rpy_from_quaternion(q)[2]
        return obs, (pos, yaw, sim_math.tilt_from_quaternion(q), fall_state)

    def _window_velocity(self, pos, yaw):
        """(vx, vy, wz) over the last reward.velocity_window s (at least the last step): the
        planar displacement in the present heading's frame, the heading change, over the time."""
        now = self.harness.time
        window = self.config['reward']['velocity_window']
        history = self._history
        history.append((now, pos[0], pos[1], self._heading))
        while len(history) > 2 and now - history[1][0] >= window:
            history.popleft()      # the oldest kept is the last at least `window` s ago
        t0, x0, y0, h0 = history[0]
        span = now - t0
        dx, dy = pos[0] - x0, pos[1] - y0
        c, s = math.cos(yaw), math.sin(yaw)
        return ((c * dx + s * dy) / span, (-s * dx + c * dy) / span, (self._heading - h0) / span)

    def _draw_command(self):
        """The next command of a {directions, speed} range: the directions in turn from the one
        reset drew, each time at a speed drawn uniformly."""
        ranges = self.config['command'][self.variant]
        direction = ranges['directions'][self._schedule % len(ranges['directions'])]
        speed = float(self.np_random.uniform(*ranges['speed']))
        return tuple(speed * d for d in direction)

    def _reward(self, command, velocity, action_change, tilt, fallen):
        """The reward section of the config (see config/rl/walk.yaml) for the step just made
        under `command`."""
        w = self.config['reward']
        vx, vy, wz = command
        speed = math.hypot(vx, vy)
        err = math.hypot(velocity[0] - vx, velocity[1] - vy) / max(speed, w['velocity_scale'])
        yaw_err = (velocity[2] - wz) / w['yaw_rate_scale']
        drift = abs(self._heading - self._turned)
        change = action_change.tolist()
        reward = (w['tracking'] * (1.0 - min(err, 3.0))
                  + w['yaw_tracking'] * math.exp(-yaw_err ** 2) - w['heading'] * drift
                  - w['action_rate'] * sum(d * d for d in change) / len(change)
                  - w['tilt'] * tilt * tilt)
        return reward - w['fall'] if fallen else reward

    def _info(self, state, velocity):
        (x, y, _), yaw = self._pose
        return {'fall_state': state, 'velocity': velocity, 'command': list(self.command),
                'time': self.harness.time, 'position': (x, y), 'yaw': yaw}

    # ------------------------------------------------------------------------------ render
    def render(self):
        """An RGB picture (240 x 320 x 3 uint8) of the robot now, by the demo's renderer
        (record/render.py), or None without render_mode='rgb_array'."""
        if self.render_mode != 'rgb_array':
            return None
        if self._replay is None:
            from ..record.render import Replay
            self._urdf_dir = tempfile.TemporaryDirectory(prefix='gurdy_rl_')
            path = os.path.join(self._urdf_dir.name, 'gurdy.urdf')
            with open(path, 'w', encoding='utf-8') as f:
                f.write(self.urdf_xml)
            self._replay = Replay(path)
        pos, q = self.robot.base_pose()
        self._replay.pose(pos, q, self.robot.joint_positions())
        return self._replay.render((pos[0], pos[1], 0.05))

    def close(self):
        if self._replay is not None:
            self._replay.close()
            self._replay = None
        if self._urdf_dir is not None:
            self._urdf_dir.cleanup()
            self._urdf_dir = None
        if self.harness is not None:
            self.harness.close()
            self.harness = None
