"""Evaluate a walking policy file in GurdyWalk-v0: seeded episodes in each goal direction, a table
of how well the commands were followed, and the verdict against the walking goals.

    python3 -m my_gurdy_description.rl.evaluate --policy FILE [--episodes 100] [--seconds 20]
        [--seed 0] [--workers 1] [--no-randomisation] [--check]

Episode i (seed: SeedSequence([seed, i])) is commanded forward, backward, left, right in turn
(i mod 4), at a speed drawn uniformly from the variant's goal range (GOALS), in the environment
the policy was trained with (its file's env config; domain randomisation as trained unless
--no-randomisation), episode_seconds set to --seconds. Metrics per episode: rl/metrics.py (from
the base's planar positions and heading at every env step), a fall is the env's termination.
--check exits 1 when the goal is not met.
"""
import argparse
import math
import sys

import numpy as np

from ..errors import GurdyError
from .metrics import summarise, walk_metrics
from .policy import LinearPolicy

# The walking goals per variant: commanded speeds (m/s) and the limits summarise() checks. The
# yaw variant is told 0.065-0.075 m/s so that its floor, 0.06 m/s (the hand-written gait's best is
# ~0.04), is within the speed error allowed (0.8 x 0.075): told 0.06-0.07, a policy 3 % slow at the
# low end failed the floor while well within the accuracy goal.
GOALS = {
    'base': {'speed': (0.02, 0.03), 'speed_error': 0.2, 'heading_drift': math.radians(15.0),
             'fall_fraction': 0.05, 'min_speed': 0.0},
    'yaw_joints': {'speed': (0.065, 0.075), 'speed_error': 0.2,
                   'heading_drift': math.radians(15.0), 'fall_fraction': 0.05,
                   'min_speed': 0.06},
}
DIRECTIONS = ((1.0, 0.0), (-1.0, 0.0), (0.0, 1.0), (0.0, -1.0))


def episode_plan(episodes, seed, speed):
    """[(episode seed, (vx, vy, 0))] of the evaluation (see the module docstring)."""
    plan = []
    for i in range(episodes):
        ss = np.random.SeedSequence([seed, i])
        rng = np.random.default_rng(ss)
        v = float(rng.uniform(*speed))
        dx, dy = DIRECTIONS[i % len(DIRECTIONS)]
        plan.append((int(ss.generate_state(1)[0]), (v * dx, v * dy, 0.0)))
    return plan


def run_episode(env, policy, seed, command):
    """One episode of `policy` under `command` -> walk_metrics plus 'command' and 'fell'."""
    obs, info = env.reset(seed=seed, options={'command': command})
    times, xy, yaw = [info['time']], [info['position']], [info['yaw']]
    fell = False
    while True:
        obs, _, terminated, truncated, info = env.step(policy.act(obs))
        times.append(info['time'])
        xy.append(info['position'])
        yaw.append(info['yaw'])
        if terminated or truncated:
            fell = bool(terminated)
            break
    row = walk_metrics(times, xy, yaw, command)
    row.update(command=list(command), fell=fell)
    return row


def make_env(policy, seconds, randomise=True):
    from .workers import make_env as make
    config = dict(policy.env_config, episode_seconds=float(seconds))
    if not randomise:
        config['randomisation'] = dict(config['randomisation'], enabled=False)
    env = make(policy.variant, config)
    if env.observation_space.shape[0] != policy.weights.shape[1]:
        env.close()
        raise GurdyError('policy takes %d observations, its environment gives %d'
                         % (policy.weights.shape[1], env.observation_space.shape[0]))
    return env


_WORKER = {}


def _init_worker(path, seconds, randomise):
    policy = LinearPolicy.load(path)
    _WORKER.update(policy=policy, env=make_env(policy, seconds, randomise))


def _run_job(job):
    return run_episode(_WORKER['env'], _WORKER['policy'], *job)


def evaluate(path, episodes=100, seconds=20.0, seed=0, workers=1, randomise=True):
    """(policy, rows) of the evaluation episodes, in the plan's order."""
    policy = LinearPolicy.load(path)
    plan = episode_plan(episodes, seed, GOALS[policy.variant]['speed'])
    if workers <= 1:
        env = make_env(policy, seconds, randomise)
        try:
            return policy, [run_episode(env, policy, *job) for job in plan]
        finally:
            env.close()
    import multiprocessing
    with multiprocessing.get_context('spawn').Pool(
            workers, initializer=_init_worker, initargs=(path, seconds, randomise)) as pool:
        return policy, pool.map(_run_job, plan, chunksize=1)


def report(policy, rows, say=print):
    """Print the table and the verdict; returns summarise()'s overall dict."""
    goal = GOALS[policy.variant]
    table, overall = summarise(rows, goal)
    say('%-9s %8s %12s %10s %12s %22s %6s' % ('direction', 'episodes', 'command m/s', 'speed m/s',
                                            'speed error', 'heading drift mean/max', 'falls'))
    for e in table:
        say('%-9s %8d %12.4f %10.4f %11.0f%% %14.1f / %5.1f deg %5.0f%%' % (
            e['direction'], e['episodes'], e['command_speed'], e['speed_along'],
            100 * e['speed_error'], math.degrees(e['heading_drift']),
            math.degrees(e['heading_drift_max']), 100 * e['fall_fraction']))
    limits = 'speed error <= %.0f %%, heading drift <= %.0f deg, falls <= %.0f %%%s' % (
        100 * goal['speed_error'], math.degrees(goal['heading_drift']),
        100 * goal['fall_fraction'],
        ', speed >= %.2f m/s' % goal['min_speed'] if goal['min_speed'] else '')
    say('goal (%s): %s: %s' % (policy.variant, limits, 'PASS' if overall['passed'] else
                               'FAIL (%s)' % '; '.join(overall['reasons'])))
    return overall


def build_parser():
    ap = argparse.ArgumentParser(
        prog='python3 -m my_gurdy_description.rl.evaluate',
        description='Evaluate a walking policy file in GurdyWalk-v0: seeded episodes forward, '
                    'backward, left and right, speed, heading drift and falls against the goals.')
    ap.add_argument('--policy', required=True, help='the policy file (.npz).')
    ap.add_argument('--episodes', type=int, default=100, help='episodes in all (default: 100).')
    ap.add_argument('--seconds', type=float, default=20.0, help='s of sim each (default: 20).')
    ap.add_argument('--seed', type=int, default=0, help='the evaluation\'s seed (default: 0).')
    ap.add_argument('--workers', type=int, default=1,
                    help='processes running episodes side by side (default: 1).')
    ap.add_argument('--no-randomisation', action='store_true',
                    help='no domain randomisation (the world users run through ROS).')
    ap.add_argument('--check', action='store_true', help='exit 1 when the goal is not met.')
    return ap


def main(argv=None):
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.episodes < 1 or args.workers < 1:
        parser.error('--episodes and --workers must be >= 1')
    if not (args.seconds > 0 and math.isfinite(args.seconds)):
        parser.error('--seconds must be > 0')
    try:
        policy, rows = evaluate(args.policy, args.episodes, args.seconds, args.seed,
                                args.workers, not args.no_randomisation)
    except GurdyError as exc:
        print('error: %s' % exc, file=sys.stderr)
        return 1
    print('%s (%s), %d episodes of %g s, seed %d, randomisation %s' % (
        args.policy, policy.variant, args.episodes, args.seconds, args.seed,
        'off' if args.no_randomisation else 'as trained'))
    overall = report(policy, rows)
    return 1 if args.check and not overall['passed'] else 0


if __name__ == '__main__':
    sys.exit(main())
