"""Throughput of the gymnasium environment GurdyWalk-v0 (rl/env.py), measured in one run:

  1. one env in this process: env steps per wall s (the stand action) against the simulator's own
     loop stepping the same world with the same controllers (Harness.step of as many physics
     steps), an env step and a loop step in turn; also per CPU s of this thread (which other
     processes' load does not stretch). The goal: the env keeps >= 0.9 of the loop's rate.
  2. vector envs of 2 envs against the one env, timed in the same turns: rl/vector.py's make_vec
     (GurdyVectorEnv, env 0 in this process and one worker: gymnasium.make_vec's, the goal), the
     same with a worker per env (in_process=False) and gymnasium's own AsyncVectorEnv; with
     each, the CPU time per env step of all its processes (against the one env's) and of this
     process per vector step.
  3. the trainer's rollouts (rl/workers.py) on 1, 2 and 4 Ray workers against the same rollouts
     in this process (LocalPool): env steps per wall s, the scaling table. The goal on a 2-core
     machine: 2 workers (and 2 vector envs) >= 1.8 x one process.
The machine's load average is printed beside the figures: other processes share its cores.

    python3 -m my_gurdy_description.bench.rl [--quick] [--repeat 10] [--workers 1 2 4]
"""
import argparse
import logging
import os
import sys
import time

import gymnasium as gym
import numpy as np

GOALS = {'env_vs_loop': 0.9, 'parallel_x': 1.8}


def _turns(fns, turns):
    """Wall and thread-CPU seconds of each function in each turn, timed in turns:
    (wall[fn][turn], cpu[fn][turn])."""
    wall = [[] for _ in fns]
    cpu = [[] for _ in fns]
    for _ in range(turns):
        for n, fn in enumerate(fns):
            c0, t0 = time.thread_time(), time.perf_counter()
            fn()
            wall[n].append(time.perf_counter() - t0)
            cpu[n].append(time.thread_time() - c0)
    return wall, cpu


def _median_ratio(base, other, scale=1.0):
    """The median over the turns of base / other time (x scale): how much faster `other` ran
    than `base` in the same turn. This machine's speed changes from second to second; turns a
    fraction of a second apart see the same speed."""
    return float(np.median([scale * b / o for b, o in zip(base, other)]))


def single(steps, turns):
    """One env in this process against the loop alone, and the vector envs of VECTORS, timed in
    turns of `steps` env steps: {'env', 'loop': env steps per wall s (median turn);
    'env_vs_loop', 'env_vs_loop_cpu': the env's rate / the loop's, by wall and thread-CPU time
    (median of the turns); name: (env steps per wall s, x one env, CPU s of all its processes per
    env step, of this process per vector step)}."""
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

        times = np.zeros((2, 2))             # (env, loop) x (wall, CPU) s

        def run_pairs():
            """An env step, then the loop alone over as many physics steps, in turn: each pair
            a millisecond or two apart sees the same machine speed."""
            clock, cpu_clock = time.perf_counter, time.thread_time
            for _ in range(steps):
                c0, t0 = cpu_clock(), clock()
                env.step(zero)
                c1, t1 = cpu_clock(), clock()
                env.harness.step(n)
                times[:, 0] += (t1 - t0, clock() - t1)
                times[:, 1] += (c1 - c0, cpu_clock() - c1)
        runs = [run_env, run_pairs]
        for name, make in VECTORS:
            vecs[name] = _VectorRun(make(), steps)
            runs.append(vecs[name].run)
        wall, cpu = _turns(runs, turns)
    finally:
        env.close()
        for v in vecs.values():
            v.close()
    pairs = steps * turns
    out = {'env': pairs / times[0, 0], 'loop': pairs / times[1, 0],
           'env_vs_loop': times[1, 0] / times[0, 0], 'env_vs_loop_cpu': times[1, 1] / times[0, 1],
           'env_cpu': float(np.median(cpu[0])) / steps, 'sample': sample}
    for k, (name, v) in enumerate(vecs.items()):
        w, c, envs = wall[2 + k], cpu[2 + k], v.vec.num_envs
        total = [(here + there) / (envs * steps) for here, there in zip(c, v.cpu)]
        out[name] = (envs * steps / float(np.median(w)), _median_ratio(wall[0], w, envs),
                     float(np.median(total)), float(np.median(c)) / steps)
    return out


def _long_config():
    from ..rl.config import load_env_config
    return load_env_config(episode_seconds=3600.0, randomisation={'enabled': False})


def _make_vec(n=2, in_process=True):
    """gymnasium.make_vec's vector env (rl/vector.py)."""
    from ..rl.vector import make_vec
    return make_vec(n, config=_long_config(), in_process=in_process)


def _gym_async(n=2):
    """gymnasium's own AsyncVectorEnv of the same envs, for comparison."""
    import my_gurdy_description.rl  # noqa: F401
    config = _long_config()
    return gym.vector.AsyncVectorEnv([lambda: gym.make('GurdyWalk-v0', config=config)] * n)


VECTORS = (('make_vec', _make_vec),
           ('in_process=False', lambda: _make_vec(in_process=False)),
           ('AsyncVectorEnv', _gym_async))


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
    of both vector envs of 2, a worker per env, over envs that do no work (least of 3 runs);
    sample: (observation size, action size, a step's info) of GurdyWalk-v0."""
    import functools
    from ..rl.vector import GurdyVectorEnv
    out = {}
    kinds = (('in_process=False', functools.partial(GurdyVectorEnv, in_process=False)),
             ('AsyncVectorEnv', gym.vector.AsyncVectorEnv))
    for name, cls in kinds:
        vec = cls([functools.partial(NoWorkEnv, *sample)] * 2)
        try:
            run = _VectorRun(vec, steps)
            wall, cpu = _turns([run.run], 3)
        finally:
            vec.close()
        out[name] = (min(wall[0]) / steps, min(cpu[0]) / steps, run.worker_cpu())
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
        wall = min(_turns([run], repeat)[0][0])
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
    ap.add_argument('--repeat', type=int, default=10,
                    help='turns of the env and vector timings (their median counts; default: 10,'
                         ' 4 with --quick); the rollouts take the best of 2 runs.')
    ap.add_argument('--workers', type=int, nargs='+', default=[1, 2, 4],
                    help='Ray worker counts of the scaling table (default: 1 2 4).')
    args = ap.parse_args(argv)
    logging.getLogger('my_gurdy_description').setLevel(logging.ERROR)
    steps = 100 if args.quick else 200
    turns = min(args.repeat, 4) if args.quick else args.repeat
    print('GurdyWalk-v0 throughput (cores: %d, load average before: %s)'
          % (os.cpu_count(), load()))
    s = single(steps, turns)
    ratio, ratio_cpu = s['env_vs_loop'], s['env_vs_loop_cpu']
    print('  one env       %7.0f env steps/s   the loop alone %7.0f /s (x20 physics steps, a step'
          ' of each in turn)'
          % (s['env'], s['loop']))
    print('  env / loop    %.3f wall, %.3f CPU  (goal >= %.1f) %s'
          % (ratio, ratio_cpu, GOALS['env_vs_loop'], 'ok' if ratio >= GOALS['env_vs_loop']
             else 'MISSED'))
    one_cpu = 1e3 * s['env_cpu']
    print('  vector envs of 2, timed in %d turns of %d steps with the one env (median turn;'
          ' CPU per env step: one env %.3f ms):' % (turns, steps, one_cpu))
    for name, _ in VECTORS:
        wall, x, total, here = s[name]
        goal = (' (goal >= %.1f) %s' % (GOALS['parallel_x'], 'ok' if x >= GOALS['parallel_x']
                                       else 'MISSED')) if name == 'make_vec' else ''
        print('    %-16s %5.0f env steps/s = %.2f x one env%s' % (name, wall, x, goal))
        print('    %16s CPU: %.3f ms per env step in all its processes (%.2f x one env), this'
              ' process %.3f ms per vector step' % ('', 1e3 * total, 1e3 * total / one_cpu,
                                                    1e3 * here))
    trips = round_trips(s['sample'], 4 * steps)
    print('    the round trip alone (envs that do no work, a worker per env), CPU per vector step'
          ' here and per env step in the workers:')
    for name, (wall, cpu, workers) in trips.items():
        print('    %-16s %4.0f us here, %4.0f us in the workers (%4.0f us wall)'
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
