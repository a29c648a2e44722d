"""Throughput of the gymnasium environment GurdyWalk-v0 (rl/env.py), measured in one run:

  1. one env in this process: env steps per wall s (the stand action) against the simulator's own
     loop stepping the same world with the same controllers (Harness.step of as many physics
     steps), timed in turns, best of `repeat`; also per CPU s of this thread (which other
     processes' load does not stretch). The goal: the env keeps >= 0.9 of the loop's rate.
  2. vector envs of 2 envs (2 worker processes) against the one env of 1, timed in turns with it:
     rl/vector.py's make_vec (GurdyVectorEnv, the one the README recommends: the goal) and
     gymnasium's own AsyncVectorEnv; with each, the CPU time per env step of its workers (against
     the one env's) and of this process (which merges their results between steps).
  3. the trainer's rollouts (rl/workers.py) on 1, 2 and 4 Ray workers against the same rollouts
     in this process (LocalPool): env steps per wall s, the scaling table. The goal on a 2-core
     machine: 2 workers (and 2 vector envs) >= 1.8 x one process.
The machine's load average is printed beside the figures: other processes share its cores.

    python3 -m my_gurdy_description.bench.rl [--quick] [--repeat 3] [--workers 1 2 4]
"""
import argparse
import logging
import os
import sys
import time

import gymnasium as gym
import numpy as np

GOALS = {'env_vs_loop': 0.9, 'parallel_x': 1.8}


def _best(fns, repeat):
    """Best (wall, thread CPU) seconds of each function, timed in turns."""
    wall = [float('inf')] * len(fns)
    cpu = [float('inf')] * len(fns)
    for _ in range(repeat):
        for n, fn in enumerate(fns):
            c0, t0 = time.thread_time(), time.perf_counter()
            fn()
            wall[n] = min(wall[n], time.perf_counter() - t0)
            cpu[n] = min(cpu[n], time.thread_time() - c0)
    return wall, cpu


def single(steps, repeat):
    """One env in this process against the loop alone, and the vector envs of `vector_runs`,
    timed in turns: {'env', 'loop': env steps per wall s; *_cpu: per CPU s of this thread;
    name: (env steps per wall s, CPU s of its workers per env step, of this process per
    vector step)}."""
    from ..rl.workers import make_env
    env = make_env('base', _long_config())
    vecs = {}
    try:
        env.reset(seed=0)
        zero = np.zeros(env.action_space.shape, np.float32)
        n = env.substeps
        sample = (env.observation_space.shape[0], env.action_space.shape[0], env.step(zero)[4])

        def run_env():
            for _ in range(steps):
                env.step(zero)

        def run_loop():
            env.harness.step(steps * n)
        runs = [run_env, run_loop]
        for name, make in VECTORS:
            vecs[name] = _VectorRun(make(), steps)
            runs.append(vecs[name].run)
        wall, cpu = _best(runs, repeat)
    finally:
        env.close()
        for v in vecs.values():
            v.close()
    out = {'env': steps / wall[0], 'loop': steps / wall[1], 'env_cpu': steps / cpu[0],
           'loop_cpu': steps / cpu[1],
           'sample': sample}
    for k, (name, v) in enumerate(vecs.items()):
        out[name] = (v.vec.num_envs * steps / wall[2 + k], v.worker_cpu(), cpu[2 + k] / steps)
    return out


def _long_config():
    from ..rl.config import load_env_config
    return load_env_config(episode_seconds=3600.0, randomisation={'enabled': False})


def _make_vec(n=2):
    """The vector env the README recommends (rl/vector.py)."""
    from ..rl.vector import make_vec
    return make_vec(n, config=_long_config())


def _gym_async(n=2):
    """gymnasium's own AsyncVectorEnv of the same envs, for comparison."""
    import my_gurdy_description.rl  # noqa: F401
    config = _long_config()
    return gym.vector.AsyncVectorEnv([lambda: gym.make('GurdyWalk-v0', config=config)] * n)


VECTORS = (('make_vec', _make_vec), ('AsyncVectorEnv', _gym_async))


class NoWorkEnv(gym.Env):
    """GurdyWalk-v0's spaces and a step info of it (`info`) without the simulation: a vector env
    of these times its own round trip per step."""
    metadata = {}

    def __init__(self, obs_size, act_size, info):
        self.observation_space = gym.spaces.Box(-np.inf, np.inf, (obs_size,), np.float32)
        self.action_space = gym.spaces.Box(-1.0, 1.0, (act_size,), np.float32)
        self.obs = np.zeros(obs_size, np.float32)
        self.info = info

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        return self.obs.copy(), {}

    def step(self, action):
        return self.obs.copy(), 0.0, False, False, dict(self.info)


def round_trips(sample, steps):
    """{name: (wall s, CPU s of this process per vector step, CPU s of its workers per env step)}
    of both vector envs of 2 over envs that do no work; sample: (observation size, action size,
    a step's info) of GurdyWalk-v0."""
    import functools
    from ..rl.vector import GurdyVectorEnv
    out = {}
    for name, cls in (('make_vec', GurdyVectorEnv), ('AsyncVectorEnv', gym.vector.AsyncVectorEnv)):
        vec = cls([functools.partial(NoWorkEnv, *sample)] * 2)
        try:
            run = _VectorRun(vec, steps)
            wall, cpu = _best([run.run], 3)
        finally:
            vec.close()
        out[name] = (wall[0] / steps, cpu[0] / steps, run.worker_cpu())
    return out


def cpu_seconds(pid):
    """CPU time of every thread of process `pid` so far, in ns resolution (the kernel's
    scheduler statistics, /proc/PID/task/TID/schedstat: its first field)."""
    total = 0
    for tid in os.listdir('/proc/%d/task' % pid):
        try:
            with open('/proc/%d/task/%s/schedstat' % (pid, tid)) as f:
                total += int(f.read().split()[0])
        except OSError:                     # a thread that ended meanwhile
            pass
    return total * 1e-9


class _VectorRun:
    """`steps` steps of a vector env (all its envs' steps count), and the CPU time of its worker
    processes in each run."""

    def __init__(self, vec, steps):
        self.vec, self.steps, self.cpu = vec, steps, []
        vec.reset(seed=0)
        self.zero = np.zeros((vec.num_envs,) + vec.single_action_space.shape, np.float32)
        for _ in range(5):
            vec.step(self.zero)
        self.pids = [proc.pid for proc in vec.processes]

    def _worker_seconds(self):
        return sum(cpu_seconds(pid) for pid in self.pids)

    def run(self):
        c0 = self._worker_seconds()
        for _ in range(self.steps):
            self.vec.step(self.zero)
        self.cpu.append(self._worker_seconds() - c0)

    def worker_cpu(self):
        """CPU s of its workers per env step, the least of the runs."""
        return min(self.cpu) / (self.vec.num_envs * self.steps)

    def close(self):
        self.vec.close()


def rollouts(worker_counts, jobs, seconds, repeat):
    """{0 (this process) or n workers: (env steps per wall s, per CPU s of all workers)} of the
    same `jobs` rollouts, best of `repeat` runs."""
    from ..rl import workers
    from ..rl.config import load_env_config
    config = load_env_config(episode_seconds=seconds)
    from ..rl.env import GurdyWalkEnv
    probe = GurdyWalkEnv(config=config)
    shape = (probe.io.n, probe.io.obs_size)
    probe.close()
    batch = [(np.zeros(shape), np.zeros(shape[1]), np.ones(shape[1]), 1000 + k)
             for k in range(jobs)]
    out = {}

    def timed(pool):
        pool.run(batch[:pool.size])                 # every worker's first rollout: warm
        steps, cpu = [], []

        def run():
            c0 = pool.cpu_seconds()
            steps.append(sum(r.steps for r in pool.run(batch)))
            cpu.append(pool.cpu_seconds() - c0)
        wall = _best([run], repeat)[0][0]
        return steps[0] / wall, steps[0] / min(cpu)
    local = workers.LocalPool('base', config)
    try:
        out[0] = timed(local)
    finally:
        local.close()
    workers.start_ray(None, max(worker_counts))
    try:
        for n in worker_counts:
            pool = workers.RayPool('base', config, n)
            try:
                out[n] = timed(pool)
            finally:
                pool.close()
    finally:
        workers.stop_ray()
    return out


def load():
    return '%.2f %.2f %.2f' % os.getloadavg()


def main(argv=None):
    ap = argparse.ArgumentParser(
        prog='python3 -m my_gurdy_description.bench.rl',
        description='Throughput of the GurdyWalk-v0 environment: one env against the '
                    "simulator's own loop, AsyncVectorEnv and Ray workers against one process, "
                    'measured in one run.')
    ap.add_argument('--quick', action='store_true', help='shorter timings (a smoke run).')
    ap.add_argument('--repeat', type=int, default=3,
                    help='turns of each timing (the best counts; default: 3).')
    ap.add_argument('--workers', type=int, nargs='+', default=[1, 2, 4],
                    help='Ray worker counts of the scaling table (default: 1 2 4).')
    args = ap.parse_args(argv)
    logging.getLogger('my_gurdy_description').setLevel(logging.ERROR)
    steps = 100 if args.quick else 500
    print('GurdyWalk-v0 throughput (cores: %d, load average before: %s)'
          % (os.cpu_count(), load()))
    s = single(steps, args.repeat)
    ratio, ratio_cpu = s['env'] / s['loop'], s['env_cpu'] / s['loop_cpu']
    print('  one env       %7.0f env steps/s   the loop alone %7.0f /s (x20 physics steps)'
          % (s['env'], s['loop']))
    print('  env / loop    %.3f wall, %.3f CPU  (goal >= %.1f) %s'
          % (ratio, ratio_cpu, GOALS['env_vs_loop'], 'ok' if ratio >= GOALS['env_vs_loop']
             else 'MISSED'))
    one_cpu = 1e3 / s['env_cpu']
    print('  vector envs of 2, timed in turns with the one env (CPU per env step: one env %.3f ms):'
          % one_cpu)
    for name, _ in VECTORS:
        wall, workers, parent = s[name]
        x = wall / s['env']
        goal = (' (goal >= %.1f) %s' % (GOALS['parallel_x'], 'ok' if x >= GOALS['parallel_x']
                                       else 'MISSED')) if name == 'make_vec' else ''
        print('    %-15s %5.0f env steps/s = %.2f x one env%s' % (name, wall, x, goal))
        print('    %15s CPU: workers %.3f ms per env step (%.2f x one env), this process %.3f ms'
              ' per vector step' % ('', 1e3 * workers, 1e3 * workers / one_cpu, 1e3 * parent))
    trips = round_trips(s['sample'], 4 * steps)
    print('    the round trip alone (envs that do no work), CPU per vector step here and per env step'
          ' in the workers:')
    for name, (wall, cpu, workers) in trips.items():
        print('    %-15s %4.0f us here, %4.0f us in the workers (%4.0f us wall)'
              % (name, 1e6 * cpu, 1e6 * workers, 1e6 * wall))
    jobs, seconds = (4, 1.0) if args.quick else (8, 4.0)
    table = rollouts(args.workers, jobs, seconds, 1 if args.quick else 2)
    print('  rollouts (%d episodes of %g s, the trainer\'s pools):' % (jobs, seconds))
    print('    workers   env steps/s   x one process   steps per CPU s (x one process)')
    base, base_cpu = table[0]
    print('    process   %11.0f   1.00            %5.0f (1.00)' % (base, base_cpu))
    for n in args.workers:
        wall, cpu = table[n]
        print('    %7d   %11.0f   %.2f            %5.0f (%.2f)' % (n, wall, wall / base, cpu,
                                                              cpu / base_cpu))
    print('  (steps per CPU s: what each core does; n workers on n free cores run n x that)')
    if 2 in table:
        x2 = table[2][0] / base
        print('  Ray x2 %.2f x one process (goal >= %.1f) %s'
              % (x2, GOALS['parallel_x'], 'ok' if x2 >= GOALS['parallel_x'] else 'MISSED'))
    print('  load average after: %s' % load())
    return 0


if __name__ == '__main__':
    sys.exit(main())
