"""GurdyWalk-v0 envs stepped together: an AsyncVectorEnv with a light step.

    import gymnasium, my_gurdy_description.rl
    vec = gymnasium.make_vec('GurdyWalk-v0', num_envs=2)          # = rl.vector.make_vec(2)
    vec = my_gurdy_description.rl.vector.make_vec(4, variant='yaw_joints', context='forkserver')
    vec = my_gurdy_description.rl.vector.make_vec(2, in_process=False)  # a process per env

`GurdyVectorEnv` is a `gymnasium.vector.AsyncVectorEnv` (the same reset, call, get_attr,
set_attr, close, autoreset modes and error reporting) with a cheaper step. make_vec runs env 0 in
the calling process and each other env in a worker process: a step sends the workers their
actions, steps env 0 here, then reads the workers' replies, so the caller's share of a step
(sending, merging) overlaps the workers' physics, and n envs take n processes, one per core.
in_process=False gives every env a worker, as gymnasium's AsyncVectorEnv does: an env that
crashes its process then cannot take the caller with it, at the cost of one process more than
there are envs. `python3 -m my_gurdy_description.bench.rl` times both in turns with a lone env:
on this 2-core machine env 0 here was the faster in 10 of 12 runs (1.76-1.85x a lone env on an
idle machine, against 1.46-1.73x; docs/learning.md).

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
from gymnasium.vector.utils import (CloudpickleWrapper, batch_space, clear_mpi_env_vars,
                                    create_shared_memory, read_from_shared_memory)
from gymnasium.vector.vector_env import AutoresetMode

from ..errors import GurdyError
from . import ENV_ID

STEP = b's'       # first byte of a step message, both ways (a pickle starts with b'\x80')


class GurdyVectorEnv(AsyncVectorEnv):
    """AsyncVectorEnv(env_fns, copy=, context=, daemon=, autoreset_mode=, in_process=) with the
    light step of the module docstring; observations always go through shared memory.
    in_process=False (the default): one worker process per env, as in gymnasium's
    AsyncVectorEnv; True: env 0 runs in this process and the others in worker processes."""

    def __init__(self, env_fns, copy=True, context=None, daemon=True,
                 autoreset_mode=AutoresetMode.NEXT_STEP, in_process=False):
        # AsyncVectorEnv's attributes, set here: its __init__ starts a process for every env
        # (and builds env 0 once more to read the spaces); every other method is its own.
        self.env_fns = env_fns
        self.shared_memory, self.copy, self.context, self.daemon = True, copy, context, daemon
        self.worker, self.observation_mode, self.max_concurrency = _worker, 'same', None
        self.autoreset_mode = AutoresetMode(autoreset_mode)
        self.num_envs = len(env_fns)
        first = env_fns[0]()
        self.metadata = dict(first.metadata, autoreset_mode=self.autoreset_mode)
        self.render_mode = first.render_mode
        self.single_action_space = first.action_space
        self.single_observation_space = first.observation_space
        for space in (self.single_action_space, self.single_observation_space):
            if not isinstance(space, gym.spaces.Box):
                first.close()
                raise GurdyError('GurdyVectorEnv needs Box spaces, got %s' % (space,))
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self._action_shape = (self.num_envs,) + self.single_action_space.shape
        ctx = multiprocessing.get_context(context)
        buffer = create_shared_memory(self.single_observation_space, n=self.num_envs, ctx=ctx)
        self.observations = read_from_shared_memory(self.single_observation_space, buffer,
                                                    n=self.num_envs)
        self.error_queue = ctx.Queue()
        self.parent_pipes, self.processes = [], []
        if in_process:
            self.parent_pipes.append(_LocalPipe(_EnvServer(0, first, buffer, self.error_queue,
                                                           self.autoreset_mode)))
        else:
            first.close()
        self._state = AsyncState.DEFAULT
        with clear_mpi_env_vars():
            for index in range(len(self.parent_pipes), self.num_envs):
                parent_pipe, child_pipe = ctx.Pipe()
                process = ctx.Process(
                    target=_worker, name='Worker<%s>-%d' % (type(self).__name__, index),
                    args=(index, CloudpickleWrapper(env_fns[index]), child_pipe, parent_pipe,
                          buffer, self.error_queue, self.autoreset_mode, None), daemon=daemon)
                self.parent_pipes.append(parent_pipe)
                self.processes.append(process)
                process.start()
                child_pipe.close()
        self._check_spaces()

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
        """The replies in env order: env 0's step (in this process) runs while the workers
        step theirs."""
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


class _EnvServer:
    """One env behind the worker protocol: handle(message) -> reply, both bytes. A step is
    STEP + action bytes, answered with STEP + pickle of (reward, terminated, truncated, info),
    the observation written into the shared buffer; every other command is gymnasium's
    (async_vector_env._async_worker: a pickled (command, data), answered with a pickled
    (result, success)). An error is put on error_queue and answered (None, False); the env is
    closed then, as on 'close' (done)."""

    def __init__(self, index, env, shared_memory, error_queue, autoreset_mode):
        self.index, self.env, self.error_queue = index, env, error_queue
        self.autoreset_mode = autoreset_mode
        space = env.observation_space
        size = int(np.prod(space.shape))
        self.own = np.frombuffer(shared_memory.get_obj(), space.dtype)[index * size:
                                                                       (index + 1) * size]
        self.obs_dtype = space.dtype
        self.act_dtype, self.act_shape = env.action_space.dtype, env.action_space.shape
        self.autoreset = False
        self.done = False

    def _put(self, observation):
        self.own[:] = np.asarray(observation, self.obs_dtype).reshape(-1)

    def handle(self, message):
        try:
            if message[:1] == STEP:
                return self._step(message)
            return pickle.dumps(self._command(*pickle.loads(message)), pickle.HIGHEST_PROTOCOL)
        except (KeyboardInterrupt, Exception):
            error_type, error_message, _ = sys.exc_info()
            self.error_queue.put((self.index, error_type, error_message, traceback.format_exc()))
            self.close()
            return pickle.dumps((None, False), pickle.HIGHEST_PROTOCOL)

    def _step(self, message):
        env = self.env
        action = np.frombuffer(message, self.act_dtype, offset=1).reshape(self.act_shape).copy()
        if self.autoreset_mode == AutoresetMode.NEXT_STEP and self.autoreset:
            observation, info = env.reset()
            reward, terminated, truncated = 0.0, False, False
        else:
            observation, reward, terminated, truncated, info = env.step(action)
            if self.autoreset_mode == AutoresetMode.SAME_STEP and (terminated or truncated):
                final, final_info = observation, info
                observation, info = env.reset()
                info = {'final_info': final_info, 'final_obs': final, **info}
        self.autoreset = bool(terminated or truncated)
        self._put(observation)
        return STEP + pickle.dumps((reward, terminated, truncated, info), pickle.HIGHEST_PROTOCOL)

    def _command(self, command, data):
        env = self.env
        if command == 'reset':
            observation, info = env.reset(**data)
            self._put(observation)
            self.autoreset = False
            return (None, info), True
        if command == 'reset-noop':
            return (None, {}), True
        if command == 'close':
            self.close()
            return None, True
        if command == '_call':
            name, args, kwargs = data
            if name in ('reset', 'step', 'close', '_setattr', '_check_spaces'):
                raise ValueError('Trying to call function `%s` with `call`, use `%s` '
                                 'directly instead.' % (name, name))
            attr = env.get_wrapper_attr(name)
            return (attr(*args, **kwargs) if callable(attr) else attr), True
        if command == '_setattr':
            name, value = data
            env.set_wrapper_attr(name, value)
            return None, True
        if command == '_check_spaces':
            mode, single_obs, single_act = data
            same = (single_obs == env.observation_space if mode == 'same' else
                    is_space_dtype_shape_equiv(single_obs, env.observation_space))
            return (same, single_act == env.action_space), True
        raise RuntimeError('Received unknown command `%s`.' % (command,))

    def close(self):
        if not self.done:
            self.done = True
            self.env.close()


class _LocalPipe:
    """The parent's end of a pipe to an env in this process (_EnvServer): what is sent is
    carried out when its reply is read, so env 0's step runs while the workers step theirs."""

    def __init__(self, server):
        self.server = server
        self.closed = False
        self._pending = None

    def send_bytes(self, message):
        self._pending = message

    def send(self, obj):
        self._pending = pickle.dumps(obj, pickle.HIGHEST_PROTOCOL)

    def poll(self, timeout=0.0):
        return self._pending is not None

    def recv_bytes(self):
        message, self._pending = self._pending, None
        return self.server.handle(message)

    def recv(self):
        return pickle.loads(self.recv_bytes())

    def close(self):
        self.closed = True
        self.server.close()


def _worker(index, env_fn, pipe, parent_pipe, shared_memory, error_queue, autoreset_mode,
            semaphore):
    """A worker process: its env behind _EnvServer, answering the parent over the pipe."""
    parent_pipe.close()
    try:
        env = env_fn()
    except (KeyboardInterrupt, Exception):
        error_type, error_message, _ = sys.exc_info()
        error_queue.put((index, error_type, error_message, traceback.format_exc()))
        pipe.send((None, False))
        return
    server = _EnvServer(index, env, shared_memory, error_queue, autoreset_mode)
    try:
        while not server.done:
            pipe.send_bytes(server.handle(pipe.recv_bytes()))
    finally:
        server.close()


def make_vec(num_envs=2, context=None, copy=True, autoreset_mode=AutoresetMode.NEXT_STEP,
             in_process=True, **env_kwargs):
    """GurdyVectorEnv of `num_envs` GurdyWalk-v0 envs, each gymnasium.make(ENV_ID, **env_kwargs)
    (variant=, config=, render_mode=, overrides), env 0 in this process (in_process=False: a
    worker process per env); also the id's vector entry point:
    gymnasium.make_vec('GurdyWalk-v0', num_envs=n, **env_kwargs)."""
    if int(num_envs) < 1:
        raise GurdyError('num_envs must be at least 1, got %r' % (num_envs,))
    return GurdyVectorEnv([partial(gym.make, ENV_ID, **env_kwargs)] * int(num_envs),
                          copy=copy, context=context, autoreset_mode=autoreset_mode,
                          in_process=in_process)
