"""Rollouts: one episode of a linear policy in an environment, and the pools that run many.

`rollout(env, weights, obs_mean, obs_std, seed[, command])` -> Rollout (return, steps, and the sum
and sum of squares of every observation seen, for the running normalisation). A job is
(weights, obs_mean, obs_std, seed[, command]). `LocalPool` runs jobs in this process; `RayPool` spreads
them over Ray actors (`RolloutWorker`), each holding its own environment (its own World), jobs
dealt out in turn (job k to worker k mod n) and results returned in job order, so the outcome
does not depend on how many workers there are.

Ray: `start_ray(address, workers)` starts a private Ray instance in this process (no dashboard,
every server on 127.0.0.1) or, with an address ('auto' or host:port), joins a running cluster
(`ray start --head` on one machine, `ray start --address=...` on the others); `stop_ray()`.
"""
import logging
import os
import time
from typing import NamedTuple

import numpy as np

from .policy import LinearPolicy

LOCAL_ONLY = 'RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER'
WORKER_NICENESS = 'RAY_worker_niceness'
_SET = []          # the variables start_ray set (stop_ray takes them away again)
QUIET_LOGGERS = ('my_gurdy_description.sim.world', 'my_gurdy_description.sim.robot')


class Rollout(NamedTuple):
    total: float
    steps: int
    obs_sum: np.ndarray
    obs_sumsq: np.ndarray


def rollout(env, weights, obs_mean, obs_std, seed, command=None):
    """One episode from reset(seed=seed) until terminated or truncated (see the module docstring),
    with `command` (vx, vy, wz) held throughout, or the command the reset draws (None)."""
    obs, _ = env.reset(seed=int(seed), options=None if command is None else
                       {'command': tuple(command)})
    policy = LinearPolicy(weights, obs_mean, obs_std)
    total, steps = 0.0, 0
    s = np.zeros(obs.shape, np.float64)
    ss = np.zeros(obs.shape, np.float64)
    while True:
        x = obs.astype(np.float64)
        s += x
        ss += x * x
        action = policy.act(obs)
        obs, reward, terminated, truncated, _ = env.step(action)
        total += reward
        steps += 1
        if terminated or truncated:
            return Rollout(total, steps, s, ss)


def make_env(variant, config):
    for name in QUIET_LOGGERS:             # the URDF's notes, once per world: not per worker
        logging.getLogger(name).setLevel(logging.ERROR)
    from .env import GurdyWalkEnv
    return GurdyWalkEnv(variant=variant, config=config)


class LocalPool:
    """Jobs run one after the other in this process, in one environment."""

    def __init__(self, variant, config):
        self.env = make_env(variant, config)
        self.size = 1

    def run(self, jobs):
        return [rollout(self.env, *job) for job in jobs]

    def cpu_seconds(self):
        return time.process_time()

    def close(self):
        self.env.close()


class _Worker:
    """A Ray actor's state: its own environment."""

    def __init__(self, variant, config):
        self.env = make_env(variant, config)

    def run(self, jobs):
        return [rollout(self.env, *job) for job in jobs]

    def ping(self):
        return True

    def cpu_seconds(self):
        """CPU time of this worker's process so far (for the benchmark's per-CPU rates)."""
        return time.process_time()


class RayPool:
    """`n` RolloutWorker actors (one CPU each); see the module docstring."""

    def __init__(self, variant, config, n):
        import ray
        self.ray = ray
        worker = ray.remote(num_cpus=1)(_Worker)
        self.workers = [worker.remote(variant, config) for _ in range(n)]
        ray.get([w.ping.remote() for w in self.workers])
        self.size = n

    def run(self, jobs):
        n = self.size
        parts = [self.workers[i].run.remote(jobs[i::n]) for i in range(n)]
        done = self.ray.get(parts)
        out = [None] * len(jobs)
        for i, results in enumerate(done):
            out[i::n] = results
        return out

    def cpu_seconds(self):
        """Every worker's process CPU time so far, summed."""
        return sum(self.ray.get([w.cpu_seconds.remote() for w in self.workers]))

    def close(self):
        for w in self.workers:
            self.ray.kill(w)
        self.workers = []


def start_ray(address=None, workers=2):
    """A private in-process Ray instance bound to loopback, or join `address` (see above)."""
    # Ray takes its node's address from the network unless clusters are off, whatever
    # _node_ip_address says (ray/_private/services.py resolve_ip_for_localhost); with 127.0.0.1
    # as its address every Ray server listens on loopback only (ray/src/ray/rpc/grpc_server.cc).
    # The variable reaches the Ray processes this one starts; the constant, a Ray imported earlier.
    if not address:
        os.environ[LOCAL_ONLY] = '0'
        # Ray runs its workers at nice 15 (its RayConfig worker_niceness, read from RAY_<name>)
        # so they never slow the driver; here the driver only waits for them, and at nice 15 on
        # a busy machine they get a few percent of a core (the rollouts ran ~5x slower).
        if WORKER_NICENESS not in os.environ:
            os.environ[WORKER_NICENESS] = '0'
            _SET.append(WORKER_NICENESS)
    import ray
    if ray.is_initialized():
        return ray
    if not address:
        from ray._private import ray_constants
        ray_constants.ENABLE_RAY_CLUSTER = False
    if address:
        ray.init(address=address, log_to_driver=False)
    else:
        ray.init(num_cpus=max(1, workers), include_dashboard=False, _node_ip_address='127.0.0.1',
                 log_to_driver=False, configure_logging=False)
    return ray


def stop_ray():
    import ray
    if ray.is_initialized():
        ray.shutdown()
    os.environ.pop(LOCAL_ONLY, None)
    while _SET:
        os.environ.pop(_SET.pop(), None)
