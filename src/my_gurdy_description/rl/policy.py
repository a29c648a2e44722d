"""The policy file: a linear policy with its observation normalisation, as numpy .npz.

    action = clip(weights @ clip((observation - obs_mean) / obs_std, -OBS_CLIP, OBS_CLIP), -1, 1)

Arrays of the file (numpy.load(path) reads it; nothing is pickled):
  format            'gurdy-linear-policy/1'
  weights           float64 (n_actions, n_observations)
  obs_mean, obs_std float64 (n_observations,): the running statistics of every observation the
                    training saw (std at least STD_FLOOR)
  obs_count         float64 (): how many observations they were computed from
  obs_names         str (n_observations,): rl/policy_io.py's observation_names()
  action_names      str (n_actions,): the joints whose targets the actions are, in order
  env_id, variant   str: 'GurdyWalk-v0', 'base' or 'yaw_joints'
  env_config        str: the environment's configuration as JSON (config/rl/walk.yaml's keys)
  training          str: JSON of the trainer's state ({} for a policy made elsewhere): method,
                    seed, iteration, hyperparameters, the learning curve
A policy trained with another library can be written here when it is linear; otherwise use the
environment with that library's own files (see the README's section for learners).
"""
import json
import math
import os
import sys

import numpy as np

from ..errors import GurdyError

FORMAT = 'gurdy-linear-policy/1'
# An observation that hardly varied in training (a joint velocity while standing) is divided by
# this, not by ~0, and no normalised entry goes beyond OBS_CLIP: a policy met with more motion than
# it has seen does not saturate every action at once.
STD_FLOOR = 0.1
OBS_CLIP = 5.0


class LinearPolicy:
    """See the module docstring."""

    def __init__(self, weights, obs_mean, obs_std, obs_count=0.0, obs_names=(), action_names=(),
                 env_id='GurdyWalk-v0', variant='base', env_config=None, training=None):
        self.weights = np.array(weights, np.float64)
        self.obs_mean = np.array(obs_mean, np.float64)
        self.obs_std = np.maximum(np.array(obs_std, np.float64), STD_FLOOR)
        n_act, n_obs = self.weights.shape
        if self.obs_mean.shape != (n_obs,) or self.obs_std.shape != (n_obs,):
            raise GurdyError('policy: weights are %dx%d but the normalisation has %s / %s entries'
                             % (n_act, n_obs, self.obs_mean.shape, self.obs_std.shape))
        self.obs_count = float(obs_count)
        self.obs_names = [str(n) for n in obs_names]
        self.action_names = [str(n) for n in action_names]
        self.env_id, self.variant = str(env_id), str(variant)
        self.env_config = env_config or {}
        self.training = training or {}

    @classmethod
    def zeros(cls, io, **kwargs):
        """The policy that stands (all actions 0) for a PolicyIO."""
        return cls(np.zeros((io.n, io.obs_size)), np.zeros(io.obs_size), np.ones(io.obs_size),
                   obs_names=io.observation_names(), action_names=io.joints, **kwargs)

    @classmethod
    def clock_gait(cls, io, amplitude=0.6, seed=0, **kwargs):
        """A hand-made policy for a PolicyIO, to try a deployment without training: the gait
        clock swings every joint by `amplitude` (leg k a third of a cycle after leg k-1, knees a
        quarter after their hips), plus small seeded weights on every other observation and on
        the command. It does not walk where it is told; it moves without falling (on the course's
        model, 0.8 s of it from the stand moved the base ~1 cm: `ROSTEST_ONLY=policy_sim bash
        test/run_rostests.sh` logs it)."""
        rng = np.random.default_rng(seed)
        names = io.observation_names()
        weights = rng.normal(0.0, 0.02, (io.n, io.obs_size))
        s, c = names.index('clock/sin'), names.index('clock/cos')
        per_leg = io.n // 3
        for j, joint in enumerate(io.joints):
            knee = j % per_leg == per_leg - 1
            phase = 2.0 * math.pi * (j // per_leg) / 3.0 + (0.5 * math.pi if knee else 0.0)
            weights[j, s], weights[j, c] = amplitude * math.cos(phase), amplitude * math.sin(phase)
            for axis in ('vx', 'vy'):
                weights[j, names.index('command/' + axis)] = rng.normal(0.0, 0.3)
        return cls(weights, np.zeros(io.obs_size), np.ones(io.obs_size), obs_names=names,
                   action_names=io.joints, **kwargs)

    def act(self, observation):
        x = (np.asarray(observation, np.float64) - self.obs_mean) / self.obs_std
        return np.clip(self.weights @ np.clip(x, -OBS_CLIP, OBS_CLIP), -1.0, 1.0).astype(np.float32)

    def save(self, path):
        """Write the .npz (path as given; numpy adds .npz when it is missing)."""
        np.savez(path, format=np.array(FORMAT), weights=self.weights, obs_mean=self.obs_mean,
                 obs_std=self.obs_std, obs_count=np.array(self.obs_count),
                 obs_names=np.array(self.obs_names, dtype=str),
                 action_names=np.array(self.action_names, dtype=str),
                 env_id=np.array(self.env_id), variant=np.array(self.variant),
                 env_config=np.array(json.dumps(self.env_config, sort_keys=True)),
                 training=np.array(json.dumps(self.training, sort_keys=True)))

    @classmethod
    def load(cls, path):
        """Read a policy file; GurdyError (one line) for anything else."""
        try:
            with np.load(path, allow_pickle=False) as data:
                fmt = str(data['format'])
                if fmt != FORMAT:
                    raise GurdyError('%s: not a %s file (format %r)' % (path, FORMAT, fmt))
                return cls(data['weights'], data['obs_mean'], data['obs_std'],
                           float(data['obs_count']), data['obs_names'].tolist(),
                           data['action_names'].tolist(), str(data['env_id']),
                           str(data['variant']), json.loads(str(data['env_config'])),
                           json.loads(str(data['training'])))
        except (OSError, ValueError, KeyError) as exc:
            raise GurdyError('%s: cannot read the policy file: %s' % (path, exc)) from None


def load_for(path, variant):
    """The LinearPolicy of the file at `path`, made for `variant`; GurdyError (one line) else."""
    if not os.path.isfile(path):
        raise GurdyError('%s: no such policy file' % path)
    policy = LinearPolicy.load(path)
    if policy.variant != variant:
        raise GurdyError('%s: a policy for the %s model, this robot is the %s model '
                         '(yaw_joints:=%s runs it)' % (path, policy.variant, variant,
                                                       str(policy.variant == 'yaw_joints').lower()))
    return policy


def main(argv=None):
    """scripts/policy_file FILE YAW_JOINTS (gurdy_policy.launch's check, run as the launch is
    read): the absolute path of FILE when it is a policy for the model (yaw_joints true|false),
    else one error line and exit code 1."""
    argv = sys.argv[1:] if argv is None else argv
    try:
        if len(argv) != 2 or argv[1] not in ('true', 'false'):
            raise GurdyError('usage: policy_file FILE true|false (the yaw_joints variant)')
        path = argv[0]
        load_for(path, 'yaw_joints' if argv[1] == 'true' else 'base')
    except GurdyError as exc:
        print('gurdy_policy.launch: error: %s' % exc, file=sys.stderr)
        return 1
    sys.stdout.write(os.path.abspath(path))      # the param's value: no newline
    return 0
