"""The policy controller (ROS-free): a learned walking policy in the control loop, on cmd_vel.

type: my_gurdy_description/PolicyController (config/control/policy_controller.yaml). Param
`policy`: a policy file (rl/policy.py's LinearPolicy, trained in GurdyWalk-v0 for this robot's
variant); its env_config gives the policy rate, the settle time, the action scale and the gait
clock. The cmd_vel input is WalkController's (control/cmd_vel.py: timeout, limits), the
velocity bounds further narrowed to the command ranges the policy was trained on (a command
beyond them is clamped, with the ROS side's warning).

As the environment's episode (rl/env.py), from starting() (and again once a fall recovery has
put the robot back on its feet): the stand pose for settle_seconds, then at every policy tick
(policy_rate Hz) the observation of rl/policy_io.py (the leg joints' states, the IMU handle's
orientation and angular rate, the previous action, the gait clock since the first action, the
command after the acceleration limits) -> the policy's action -> the joints' position targets.
Fall detection and recovery (fall_recovery, the default) as every behaviour controller's.
"""
import numpy as np

from ..errors import GurdyError
from ..rl.config import AXES, check_env_config, command_bounds, load_env_config
from ..rl.policy import load_for
from ..rl.policy_io import PolicyIO
from .cmd_vel import CmdVelInput, limit_all
from .legged import LeggedController


def variant_of(legs):
    """'yaw_joints' when every leg has a yaw joint, else 'base' (rl/config.py's VARIANTS)."""
    return 'yaw_joints' if legs and all(leg.yaw is not None for leg in legs) else 'base'


def policy_for(path, legs):
    """(LinearPolicy, PolicyIO, env config) of the policy file at `path` for a robot with leg
    map `legs`; GurdyError (one line) when the file is bad or made for another robot."""
    policy = load_for(path, variant_of(legs))
    config = check_env_config(policy.env_config, path) if policy.env_config else load_env_config()
    io = PolicyIO(legs, config)
    n_act, n_obs = policy.weights.shape
    if (n_act, n_obs) != (io.n, io.obs_size):
        raise GurdyError('%s: the policy maps %d observations to %d actions, this robot has %d '
                         'and %d' % (path, n_obs, n_act, io.obs_size, io.n))
    for what, have, want in (('actions', policy.action_names, io.joints),
                             ('observations', policy.obs_names, io.observation_names())):
        if have and list(have) != list(want):
            raise GurdyError('%s: the policy\'s %s are not this robot\'s (%s, wanted %s)'
                             % (path, what, ', '.join(have[:3]) + ' ...',
                                ', '.join(want[:3]) + ' ...'))
    return policy, io, config


def narrow_to_training(limits, config, variant):
    """Narrow the cmd_vel velocity bounds (control/cmd_vel.py's AxisLimits of linear/x,
    linear/y, angular/z) to the command ranges of env config `config` for `variant`."""
    ranges = command_bounds(config, variant)
    for lim, axis in zip(limits, AXES):
        low, high = ranges[axis]
        lim.low, lim.high = max(lim.low, low), min(lim.high, high)
    return limits


class PolicyController(CmdVelInput, LeggedController):
    TYPE = 'my_gurdy_description/PolicyController'

    def setup(self, params, namespace, hw):
        path = params.get('policy')
        if not isinstance(path, str) or not path:
            raise GurdyError("%s: parameter 'policy' (the policy file) is required" % namespace)
        self.policy, self.io, config = policy_for(path, self.legs)
        if self.io.joints != self.legs.joints(*self.ROLES):
            raise GurdyError('%s: the policy\'s joints are not the legs\' order' % namespace)
        self.rate = config['policy_rate']
        settle = config['settle_seconds'] * self.rate
        if abs(settle - round(settle)) > 1e-6:
            raise GurdyError('%s: settle_seconds %g of the policy is not a whole number of policy '
                             'periods (1/%g s)' % (path, config['settle_seconds'], self.rate))
        self.settle_ticks = int(round(settle))
        self.imu = hw.imu_sensor(params.get('imu'))
        self.setup_cmd_vel(params, namespace)
        narrow_to_training(self.limits, config, self.policy.variant)
        self.stand_targets = dict(zip(self.io.joints, self.io.stand.tolist()))
        self.observation = self.action = None

    def starting(self, time):
        self.reset_cmd_vel()
        super().starting(time)

    def begin(self, time):
        self.ticks = 0
        self.t0 = None
        self.limited = (0.0, 0.0, 0.0)
        self.previous = np.zeros(self.io.n, np.float32)
        self.command(self.stand_targets)

    def behaviour(self, time, dt):
        command = self.cmd_vel_now(time)
        self.ticks += 1
        if self.ticks <= self.settle_ticks:
            return None
        if self.t0 is None:
            self.t0 = time
        self.limited = limit_all(self.limits, command, self.limited, dt)
        members = self.group.members
        imu = self.imu
        self.observation = self.io.observation(
            [m.joint.position for m in members], [m.joint.velocity for m in members],
            imu.orientation, imu.angular_velocity, self.previous, time - self.t0, self.limited)
        self.action = self.policy.act(self.observation)
        self.previous = self.action
        return dict(zip(self.io.joints, self.io.targets(self.action).tolist()))

