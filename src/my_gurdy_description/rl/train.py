"""Train a linear walking policy for GurdyWalk-v0 with Augmented Random Search (rl/ars.py), its
rollouts spread over Ray actors, each holding its own simulated world (rl/workers.py).

    python3 -m my_gurdy_description.rl.train [--variant base|yaw_joints] [--iterations N]
        [--workers 2] [--address auto|HOST:PORT] [--out FILE.npz] [--resume] [--seed 0] ...

Without --address a private Ray instance starts in this process, every server on 127.0.0.1, and
stops at the end; --address joins a running Ray cluster (one actor per --workers). --workers 0
runs every rollout in this process, without Ray. The policy file (rl/policy.py's format) is
written after every iteration, with the trainer's state: --resume continues from it, exactly as
the uninterrupted run would have gone on. The learning curve is drawn beside it (FILE.png).
"""
import argparse
import math
import os
import sys
import time

import numpy as np

from ..errors import GurdyError
from ..resources import artifacts_dir
from . import ENV_ID, ars
from .config import VARIANTS, load_env_config
from .policy import LinearPolicy
from .workers import LocalPool, RayPool, start_ray, stop_ray

METHOD = 'ARS V2-t'
HYPER = ('directions', 'top', 'step_size', 'noise', 'eval_episodes', 'seed', 'inputs')


def build_parser():
    ap = argparse.ArgumentParser(
        prog='python3 -m my_gurdy_description.rl.train',
        description='Train a linear policy for GurdyWalk-v0 with Augmented Random Search, '
                    'rollouts on Ray workers. The policy file is written after every iteration; '
                    '--resume continues from it.')
    ap.add_argument('--variant', choices=VARIANTS, default='base',
                    help='the course model (base) or the yaw_joints variant (default: base).')
    ap.add_argument('--iterations', type=int, default=60,
                    help='iterations in all, a resumed run included (default: 60).')
    ap.add_argument('--directions', type=int, default=8,
                    help='random directions per iteration, two rollouts each (default: 8).')
    ap.add_argument('--top', type=int, default=4,
                    help='best directions that make the step (default: 4).')
    ap.add_argument('--step-size', type=float, default=0.02, help='ARS step size (default: 0.02).')
    ap.add_argument('--noise', type=float, default=0.03,
                    help='exploration noise on the weights (default: 0.03).')
    ap.add_argument('--eval-episodes', type=int, default=2,
                    help='episodes of the current policy per iteration, for the learning curve '
                         '(default: 2).')
    ap.add_argument('--inputs', default='all',
                    help='the observations the policy uses: all, or a comma-separated list of '
                         'their name prefixes (rl/policy_io.py observation_names(), e.g. '
                         'clock,command,clock_command: an open-loop gait set by the command); the '
                         'weights of the others stay 0 (default: all).')
    ap.add_argument('--episode-seconds', type=float, default=None,
                    help='episode length in s of sim (default: the env config\'s).')
    ap.add_argument('--config', default=None,
                    help='environment config YAML (default: config/rl/walk.yaml).')
    ap.add_argument('--seed', type=int, default=0, help='the run\'s seed (default: 0).')
    ap.add_argument('--workers', type=int, default=2,
                    help='Ray actors, each with its own world; 0 runs in this process without '
                         'Ray (default: 2).')
    ap.add_argument('--address', default=None,
                    help='join this Ray cluster (auto, or HOST:PORT of its head) instead of '
                         'starting a private one.')
    ap.add_argument('--out', default=None,
                    help='policy file (default: build/artifacts/rl/gurdy_walk_VARIANT.npz).')
    ap.add_argument('--resume', action='store_true',
                    help='continue the training saved in --out.')
    ap.add_argument('--quiet', action='store_true', help='no progress bar.')
    return ap


class Bar:
    """A one-line progress bar on stderr (a line per update when stderr is not a terminal)."""

    def __init__(self, total, start=0, quiet=False):
        self.total, self.done, self.quiet = total, start, quiet
        self.t0, self.start = time.monotonic(), start
        self.tty = sys.stderr.isatty()

    def update(self, text):
        self.done += 1
        if self.quiet:
            return
        width = 24
        filled = int(width * self.done / max(1, self.total))
        rate = (time.monotonic() - self.t0) / max(1, self.done - self.start)
        eta = rate * (self.total - self.done)
        line = '[%s%s] %d/%d  %s  eta %dm%02ds' % ('#' * filled, '.' * (width - filled), self.done,
                                                   self.total, text, eta // 60, eta % 60)
        sys.stderr.write(('\r' + line + ' ' * 4) if self.tty else line + '\n')
        sys.stderr.flush()

    def close(self):
        if self.tty and not self.quiet:
            sys.stderr.write('\n')


def plot_curve(curve, path, title):
    """The learning curve (evaluation return and the rollouts' mean against env steps) as PNG."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 3.6), dpi=100)
    steps = [c['env_steps'] for c in curve]
    ax.plot(steps, [c['eval_return'] for c in curve], label='current policy (evaluation)')
    ax.plot(steps, [c['mean_return'] for c in curve], alpha=0.6, label='perturbed rollouts (mean)')
    ax.set_xlabel('env steps')
    ax.set_ylabel('episode return')
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(loc='lower right', fontsize=8)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def input_mask(names, inputs):
    """0/1 per observation name for --inputs (None: all); GurdyError for a prefix matching none."""
    if inputs == 'all':
        return None
    prefixes = [p.strip() for p in inputs.split(',') if p.strip()]
    mask = np.zeros(len(names))
    for p in prefixes:
        hits = [i for i, n in enumerate(names) if n == p or n.startswith(p + '/')]
        if not hits:
            raise GurdyError('--inputs: no observation named %s/... (names: %s)'
                             % (p, ', '.join(sorted({n.split('/')[0] for n in names}))))
        mask[hits] = 1.0
    return mask


def _state(args, config, policy_path):
    """(weights, ObsStats, training dict) to start from: fresh, or the file's with --resume."""
    from .env import model_xml
    from ..gait.legs import LegMap
    from .policy_io import PolicyIO
    io = PolicyIO(LegMap.from_urdf(model_xml(args.variant)), config)
    if args.resume:
        if not os.path.exists(policy_path):
            raise GurdyError('--resume: no policy file %s' % policy_path)
        policy = LinearPolicy.load(policy_path)
        t = policy.training
        if t.get('method') != METHOD or policy.variant != args.variant:
            raise GurdyError('--resume: %s is not an %s run of variant %s'
                             % (policy_path, METHOD, args.variant))
        for key in HYPER:
            before = t['hyper'].get(key, 'all' if key == 'inputs' else None)
            if before != getattr(args, key):
                raise GurdyError('--resume: %s was trained with --%s %s'
                                 % (policy_path, key.replace('_', '-'), before))
        stats = ars.ObsStats(io.obs_size, t['obs_count'], t['obs_sum'], t['obs_sumsq'])
        return io, policy.weights, stats, t, policy.env_config
    training = {'method': METHOD, 'hyper': {k: getattr(args, k) for k in HYPER},
                'iteration': 0, 'env_steps': 0, 'curve': [], 'wall_seconds': 0.0}
    return io, np.zeros((io.n, io.obs_size)), ars.ObsStats(io.obs_size), training, config


def train(args, say=print):
    """Run the training args describe; returns the LinearPolicy written to the output file."""
    overrides = {} if args.episode_seconds is None else {'episode_seconds': args.episode_seconds}
    config = load_env_config(args.config, **overrides)
    out = args.out or artifacts_dir('rl', 'gurdy_walk_%s.npz' % args.variant)
    if not out.endswith('.npz'):
        out += '.npz'
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    io, weights, stats, training, config = _state(args, config, out)
    start = training['iteration']
    mask = input_mask(io.observation_names(), args.inputs)
    started_ray = False
    if args.workers > 0:
        start_ray(args.address, args.workers)
        started_ray = args.address is None
        pool = RayPool(args.variant, config, args.workers)
    else:
        pool = LocalPool(args.variant, config)
    say('training %s, variant %s: iterations %d..%d, %d directions, %s' % (
        ENV_ID, args.variant, start + 1, args.iterations, args.directions,
        'in this process' if args.workers == 0 else '%d Ray workers%s' % (
            args.workers, ' on ' + args.address if args.address else '')))
    bar = Bar(args.iterations, start, args.quiet)
    policy = None
    try:
        for it in range(start, args.iterations):
            t0 = time.monotonic()
            deltas, jobs = ars.iteration_jobs(weights, stats, args.seed, it, args.directions,
                                              args.noise, args.eval_episodes, mask)
            results = pool.run(jobs)
            pairs = results[:2 * args.directions]
            rp = [r.total for r in pairs[0::2]]
            rm = [r.total for r in pairs[1::2]]
            weights = ars.update(weights, deltas, rp, rm, args.top, args.step_size)
            for r in results:
                stats.add(r.steps, r.obs_sum, r.obs_sumsq)
            evals = results[2 * args.directions:]
            training['iteration'] = it + 1
            training['env_steps'] += sum(r.steps for r in results)
            training['wall_seconds'] += time.monotonic() - t0
            point = {'iteration': it + 1, 'env_steps': training['env_steps'],
                     'eval_return': float(np.mean([r.total for r in evals])) if evals else
                     float('nan'),
                     'eval_steps': float(np.mean([r.steps for r in evals])) if evals else 0.0,
                     'mean_return': float(np.mean(rp + rm)),
                     'wall_seconds': training['wall_seconds']}
            training['curve'].append(point)
            training.update(obs_count=stats.count, obs_sum=stats.total.tolist(),
                            obs_sumsq=stats.total_sq.tolist())
            policy = LinearPolicy(weights, stats.mean, stats.std, stats.count,
                                  io.observation_names(), io.joints, ENV_ID, args.variant, config,
                                  training)
            policy.save(out)
            bar.update('return %.1f (eval %.1f, %d steps)'
                       % (point['mean_return'], point['eval_return'], point['eval_steps']))
    finally:
        bar.close()
        pool.close()
        if started_ray:
            stop_ray()
        if training['curve']:
            png = out[:-len('.npz')] + '.png'
            plot_curve(training['curve'], png, '%s %s, %s' % (ENV_ID, args.variant, METHOD))
            say('policy: %s\nlearning curve: %s' % (out, png))
    return policy or LinearPolicy.load(out)


def main(argv=None):
    parser = build_parser()
    args = parser.parse_args(argv)
    for key in ('iterations', 'directions', 'top'):
        if getattr(args, key) < 1:
            parser.error('--%s must be >= 1' % key)
    if args.eval_episodes < 0 or args.workers < 0:
        parser.error('--eval-episodes and --workers must be >= 0')
    if not (args.step_size > 0 and args.noise > 0 and math.isfinite(args.step_size + args.noise)):
        parser.error('--step-size and --noise must be > 0')
    status = 0
    try:
        train(args)
    except KeyboardInterrupt:
        print('\ninterrupted: the last iteration is saved; --resume continues', file=sys.stderr)
        status = 130
    except GurdyError as exc:
        print('error: %s' % exc, file=sys.stderr)
        status = 1
    return status


if __name__ == '__main__':
    sys.exit(main())
