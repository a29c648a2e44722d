"""GurdyWalk-v0 envs in worker processes, stepped together: an AsyncVectorEnv with a light step.

    import gymnasium, my_gurdy_description.rl
    vec = gymnasium.make_vec('GurdyWalk-v0', num_envs=2)          # = rl.vector.make_vec(2)
    vec = my_gurdy_description.rl.vector.make_vec(4, variant='yaw_joints', context='forkserver')

`GurdyVectorEnv` is a `gymnasium.vector.AsyncVectorEnv` (one process per env; the same reset,
call, get_attr, set_attr, close, autoreset modes and error reporting) with a cheaper step.

Why: one env step is 20 ms of simulated time, about 1.35 ms of CPU, and a vector env steps its
envs in lockstep: every step is a round trip to every worker, and what the round trip costs is
paid while the workers wait for their next action. In gymnasium's AsyncVectorEnv (1.4) that
cost is large next to 1.35 ms. The parent pickles each action with multiprocessing's
ForkingPickler, which builds a new pickler and copies its dispatch table for every message. It
also iterates over the action space, merges the infos (with a spare array per key and env) and
copies the observations. Each worker unpickles the action, pickles its reply the same way and
writes its observation with gymnasium.vector.utils.write_to_shared_memory, which makes a new
numpy view of the ctypes buffer every time. Ray's rollouts do not pay this: they make one round
trip per episode. `python3 -m my_gurdy_description.bench.rl` times both vector envs against a
lone env in one run, and the round trip alone with envs that do no work (docs/learning.md).

Here a step sends raw bytes: a marker byte and the action's bytes to each worker, and the marker
and a plain pickle of (reward, terminated, truncated, info) back. The worker writes its
observation into gymnasium's shared observation buffer through a view made once. The infos are
merged into the same arrays and masks as VectorEnv._add_info, each made once per step. Every
other command keeps gymnasium's pipe protocol (pickled (command, data), answered with
(result, success), as in async_vector_env._async_worker). Action and observation spaces must be
Boxes, as GurdyWalk-v0's are. The observations always go through shared memory.
"""
import multiprocessing
import pickle
import sys
import traceback
from functools import partial

import gymnasium as gym
import numpy as np
from gymnasium.error import AlreadyPendingCallError, NoAsyncCallError
from gymnasium.spaces.utils import is_space_dtype_shape_equiv
from gymnasium.vector.async_vector_env import AsyncState, AsyncVectorEnv
from gymnasium.vector.vector_env import AutoresetMode

from ..errors import GurdyError
from . import ENV_ID

STEP = b's'       # first byte of a step message, both ways (a pickle starts with b'\x80')


class GurdyVectorEnv(AsyncVectorEnv):
    """AsyncVectorEnv(env_fns, copy=, context=, daemon=, autoreset_mode=) with the light step of
    the module docstring; observations always go through shared memory."""

    def __init__(self, env_fns, copy=True, context=None, daemon=True,
                 autoreset_mode=AutoresetMode.NEXT_STEP):
        super().__init__(env_fns, shared_memory=True, copy=copy, context=context, daemon=daemon,
                         worker=_worker, autoreset_mode=autoreset_mode)
        for space in (self.single_action_space, self.single_observation_space):
            if not isinstance(space, gym.spaces.Box):
                self.close()
                raise GurdyError('GurdyVectorEnv needs Box spaces, got %s' % (space,))
        self._action_shape = (self.num_envs,) + self.single_action_space.shape

    def step_async(self, actions):
        self._assert_is_running()
        if self._state != AsyncState.DEFAULT:
            raise AlreadyPendingCallError(
                'Calling `step_async` while waiting for a pending call to `%s` to complete.'
                % self._state.value, str(self._state.value))
        actions = np.asarray(actions, self.single_action_space.dtype)
        if actions.shape != self._action_shape:
            raise GurdyError('actions must have shape %s, got %s'
                             % (self._action_shape, actions.shape))
        for pipe, action in zip(self.parent_pipes, actions):
            pipe.send_bytes(STEP + action.tobytes())
        self._state = AsyncState.WAITING_STEP

    def step_wait(self, timeout=None):
        self._assert_is_running()
        if self._state != AsyncState.WAITING_STEP:
            raise NoAsyncCallError('Calling `step_wait` without any prior call to `step_async`.',
                                   AsyncState.WAITING_STEP.value)
        if not self._poll_pipe_envs(timeout):
            self._state = AsyncState.DEFAULT
            raise multiprocessing.TimeoutError(
                'The call to `step_wait` has timed out after %s second(s).' % timeout)
        n = self.num_envs
        rewards = np.zeros(n, np.float64)
        terminations = np.zeros(n, np.bool_)
        truncations = np.zeros(n, np.bool_)
        infos, successes = {}, []
        for i, pipe in enumerate(self.parent_pipes):
            message = pipe.recv_bytes()
            ok = message[:1] == STEP
            successes.append(ok)
            if ok:
                rewards[i], terminations[i], truncations[i], info = pickle.loads(message[1:])
                infos = self._add_info(infos, info, i)
        self._raise_if_errors(successes)
        self._state = AsyncState.DEFAULT
        obs = self.observations
        return (obs.copy() if self.copy else obs), rewards, terminations, truncations, infos

    def _add_info(self, vector_infos, env_info, env_num):
        """VectorEnv._add_info's result (every key an array over the envs, `_key` its mask; a
        number a numeric array, an array a stacked one, anything else an object array), with each
        array and mask made once per step (gymnasium makes a spare mask per key and env)."""
        n = self.num_envs
        for key, value in env_info.items():
            if key == 'final_obs' or isinstance(value, dict):
                super()._add_info(vector_infos, {key: value}, env_num)
                continue
            array = vector_infos.get(key)
            if array is None:
                kind = type(value)
                if kind in (int, float, bool) or issubclass(kind, np.number):
                    array = np.zeros(n, kind)
                elif isinstance(value, np.ndarray):
                    array = np.zeros((n,) + value.shape, value.dtype)
                else:
                    array = np.empty(n, object)          # every element None
                vector_infos[key] = array
                vector_infos['_' + key] = np.zeros(n, np.bool_)
            array[env_num] = value
            vector_infos['_' + key][env_num] = True
        return vector_infos


def _worker(index, env_fn, pipe, parent_pipe, shared_memory, error_queue, autoreset_mode,
            semaphore):
    """A worker process: gymnasium's worker protocol (async_vector_env._async_worker: a
    pickled (command, data), answered with a pickled (result, success)) for every command, and
    the light step (STEP + action bytes, answered with STEP + pickle of (reward, terminated,
    truncated, info), the observation written into the shared buffer)."""
    env = env_fn()
    obs_space, act_space = env.observation_space, env.action_space
    parent_pipe.close()
    size = int(np.prod(obs_space.shape))
    own = np.frombuffer(shared_memory.get_obj(), obs_space.dtype)[index * size:(index + 1) * size]
    autoreset = False

    def put(observation):
        own[:] = np.asarray(observation, obs_space.dtype).reshape(-1)
    try:
        while True:
            message = pipe.recv_bytes()
            if message[:1] == STEP:
                action = np.frombuffer(message, act_space.dtype, offset=1).reshape(
                    act_space.shape).copy()
                if autoreset_mode == AutoresetMode.NEXT_STEP and autoreset:
                    observation, info = env.reset()
                    reward, terminated, truncated = 0.0, False, False
                else:
                    observation, reward, terminated, truncated, info = env.step(action)
                    if autoreset_mode == AutoresetMode.SAME_STEP and (terminated or truncated):
                        final, final_info = observation, info
                        observation, info = env.reset()
                        info = {'final_info': final_info, 'final_obs': final, **info}
                autoreset = bool(terminated or truncated)
                put(observation)
                pipe.send_bytes(STEP + pickle.dumps((reward, terminated, truncated, info),
                                                    pickle.HIGHEST_PROTOCOL))
                continue
            command, data = pickle.loads(message)
            if command == 'reset':
                observation, info = env.reset(**data)
                put(observation)
                autoreset = False
                pipe.send(((None, info), True))
            elif command == 'reset-noop':
                pipe.send(((None, {}), True))
            elif command == 'close':
                pipe.send((None, True))
                break
            elif command == '_call':
                name, args, kwargs = data
                if name in ('reset', 'step', 'close', '_setattr', '_check_spaces'):
                    raise ValueError('Trying to call function `%s` with `call`, use `%s` '
                                     'directly instead.' % (name, name))
                attr = env.get_wrapper_attr(name)
                pipe.send((attr(*args, **kwargs) if callable(attr) else attr, True))
            elif command == '_setattr':
                name, value = data
                env.set_wrapper_attr(name, value)
                pipe.send((None, True))
            elif command == '_check_spaces':
                mode, single_obs, single_act = data
                same = (single_obs == obs_space if mode == 'same' else
                        is_space_dtype_shape_equiv(single_obs, obs_space))
                pipe.send(((same, single_act == act_space), True))
            else:
                raise RuntimeError('Received unknown command `%s`.' % (command,))
    except (KeyboardInterrupt, Exception):
        error_type, error_message, _ = sys.exc_info()
        error_queue.put((index, error_type, error_message, traceback.format_exc()))
        pipe.send((None, False))
    finally:
        env.close()


def make_vec(num_envs=2, context=None, copy=True, autoreset_mode=AutoresetMode.NEXT_STEP,
             **env_kwargs):
    """GurdyVectorEnv of `num_envs` GurdyWalk-v0 envs, each gymnasium.make(ENV_ID, **env_kwargs)
    (variant=, config=, render_mode=, overrides); also the id's vector entry point:
    gymnasium.make_vec('GurdyWalk-v0', num_envs=n, **env_kwargs)."""
    if int(num_envs) < 1:
        raise GurdyError('num_envs must be at least 1, got %r' % (num_envs,))
    return GurdyVectorEnv([partial(gym.make, ENV_ID, **env_kwargs)] * int(num_envs),
                          copy=copy, context=context, autoreset_mode=autoreset_mode)
