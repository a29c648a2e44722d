"""Train a linear walking policy for GurdyWalk-v0 with CMA-ES (rl/cmaes.py, the default) or
Augmented Random Search (rl/ars.py), its rollouts spread over Ray actors, each holding its own
simulated world (rl/workers.py).

    python3 -m my_gurdy_description.rl.train [--variant base|yaw_joints] [--iterations N]
        [--method cma|ars] [--workers 2] [--address auto|HOST:PORT] [--out FILE.npz] [--resume]
        [--seed 0] ...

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
from .cmaes import CmaSearch
from .config import VARIANTS, load_env_config
from .metrics import direction_name
from .policy import LinearPolicy
from .workers import LocalPool, RayPool, start_ray, stop_ray

METHODS = {'cma': 'CMA-ES', 'ars': 'ARS V2-t'}
# The observations each method searches by default (the others' weights stay 0). CMA-ES: a
# gait of its own per commanded direction (bias, clock, the command's parts times the clock) and
# that direction's heading correction (heading_parts; config/rl/walk.yaml observation); ARS: the
# former recipe, the gait as a linear function of the command.
# The default recipe (make train), within 30 min wall on 2 cores: CMA-ES searches each goal
# direction's gait and its heading correction on their own (DIRECTION_ITERATIONS generations
# each, that direction's command held), and stops there: the turns on the spot and a last stage
# of all weights together (--turn-iterations, --iterations beyond the directions) did worse. The
# runs behind the choice are in docs/learning.md. On the base model sideways gets more generations
# than forward and backward (its stages were still improving after 40); the yaw variant (54
# weights a direction) gets 55 in every direction (after 40, its forward and backward gaits were
# 13-21 % off with 9-14 deg of drift, after 55 13 % and 7-11 deg). Every episode is 12 s: over
# 6 s a gait could spin slowly off course unseen (evaluated over 20 s, its heading drifted
# 20-72 deg against 4-7 deg after 12-s training; `python3 -m my_gurdy_description.rl.evaluate
# --policy FILE`).
DIRECTION_ITERATIONS = {'base': (40, 40, 55, 55),           # forward, backward, left, right
                        'yaw_joints': (55, 55, 55, 55)}
ARS_ITERATIONS = 190
TURN_ITERATIONS = 0
EPISODE_SECONDS = {'cma': 12.0, 'ars': None}  # None: the env config's
# CMA-ES's initial step size on a direction's weights, per variant. On the yaw variant (54
# weights a direction) 0.2 toppled nearly every candidate (the first generation's mean return
# -906; after 190 generations every evaluation episode fell); from 0.05 it walks without a fall.
SIGMA = {'base': 0.2, 'yaw_joints': 0.05}
DEFAULT_INPUTS = {'cma': 'bias,clock,command_parts,heading_parts',
                  'ars': 'clock,command,clock_command'}
# A hyperparameter a policy file does not name had this value then.
MISSING_HYPER = {'inputs': 'all', 'turn_iterations': 0}
HYPER = {'cma': ('sigma', 'refine_sigma', 'direction_iterations', 'turn_iterations', 'popsize',
                 'episodes', 'episode_seconds',
                 'eval_episodes', 'seed', 'inputs'),
         'ars': ('directions', 'top', 'step_size', 'noise', 'eval_episodes', 'seed', 'inputs')}


def direction_iterations(text):
    """--direction-iterations: 'N' or 'N,N,...' -> [N, ...]."""
    try:
        counts = [int(v) for v in text.split(',')]
    except ValueError:
        raise argparse.ArgumentTypeError('not a number or comma-separated numbers: %r' % text)
    if any(c < 0 for c in counts):
        raise argparse.ArgumentTypeError('negative: %r' % text)
    return counts


def build_parser():
    ap = argparse.ArgumentParser(
        prog='python3 -m my_gurdy_description.rl.train',
        description='Train a linear policy for GurdyWalk-v0 with CMA-ES or Augmented Random '
                    'Search, rollouts on Ray workers. The policy file is written after every '
                    'iteration; --resume continues from it.')
    ap.add_argument('--variant', choices=VARIANTS, default='base',
                    help='the course model (base) or the yaw_joints variant (default: base).')
    ap.add_argument('--method', choices=sorted(METHODS), default='cma',
                    help='cma: CMA-ES (rl/cmaes.py); ars: Augmented Random Search (rl/ars.py) '
                         '(default: cma).')
    ap.add_argument('--iterations', type=int, default=None,
                    help='iterations (CMA-ES generations) in all, a resumed run included '
                         '(default: CMA-ES, the end of the direction and turning stages: %s; '
                         'ARS, %d).' % (', '.join('%d on %s' % (sum(v), k)
                                                  for k, v in DIRECTION_ITERATIONS.items()),
                                        ARS_ITERATIONS))
    ap.add_argument('--direction-iterations', type=direction_iterations,
                    default=None,
                    help='CMA-ES: generations searching each goal direction\'s gait alone, '
                         'before all weights together: one number for every direction, or one '
                         'per direction of the variant\'s command section, comma-separated (0: '
                         'all together from the start; default: %s).'
                         % ', '.join('%s on %s' % (','.join(map(str, v)), k)
                                     for k, v in DIRECTION_ITERATIONS.items()))
    ap.add_argument('--turn-iterations', type=int, default=TURN_ITERATIONS,
                    help='CMA-ES: generations searching each way of turning on the spot alone, '
                         'after the directions (0: none; default: %d).' % TURN_ITERATIONS)
    ap.add_argument('--sigma', type=float, default=None,
                    help='CMA-ES: the initial step size on a direction\'s weights (default: %s).'
                         % ', '.join('%g on %s' % (v, k) for k, v in SIGMA.items()))
    ap.add_argument('--refine-sigma', type=float, default=0.05,
                    help='CMA-ES: the initial step size on all weights together (default: 0.05).')
    ap.add_argument('--popsize', type=int, default=0,
                    help="CMA-ES: candidates per generation (default 0: cma's 4 + 3 ln n).")
    ap.add_argument('--episodes', type=int, default=1,
                    help='CMA-ES: episodes scoring each candidate (default: 1; a direction stage '
                         'holds its command, the last stage asks for every goal direction in '
                         'turn).')
    ap.add_argument('--directions', type=int, default=8,
                    help='ARS: random directions per iteration, two rollouts each (default: 8).')
    ap.add_argument('--top', type=int, default=4,
                    help='ARS: best directions that make the step (default: 4).')
    ap.add_argument('--step-size', type=float, default=0.03,
                    help='ARS step size (default: 0.03).')
    ap.add_argument('--noise', type=float, default=0.05,
                    help='ARS: exploration noise on the weights (default: 0.05).')
    ap.add_argument('--eval-episodes', type=int, default=1,
                    help='episodes of the current policy per iteration, for the learning curve '
                         '(default: 1: each episode asks for every goal direction).')
    ap.add_argument('--inputs', default=None,
                    help='the observations the policy uses: all, or a comma-separated list of '
                         'their name prefixes (rl/policy_io.py observation_names(), e.g. '
                         'clock,command,clock_command: an open-loop gait set by the command); the '
                         'weights of the others stay 0 (default: %s with cma, %s with ars).'
                         % (DEFAULT_INPUTS['cma'], DEFAULT_INPUTS['ars']))
    ap.add_argument('--episode-seconds', type=float, default=None,
                    help='episode length in s of sim (default: %g with cma, the env config\'s '
                         'with ars).' % EPISODE_SECONDS['cma'])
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
    """The learning curve (evaluation return and the rollouts' mean against env steps) as PNG;
    CMA-ES stages are marked where they begin."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 3.6), dpi=100)
    steps = [c['env_steps'] for c in curve]
    ax.plot(steps, [c['eval_return'] for c in curve], label='current policy (evaluation)')
    ax.plot(steps, [c['mean_return'] for c in curve], alpha=0.6,
            label='CMA-ES candidates (mean)' if 'stage' in curve[-1] else 'perturbed rollouts (mean)')
    for k, c in enumerate(curve):
        if 'stage' in c and (k == 0 or curve[k - 1].get('stage') != c['stage']):
            ax.axvline(c['env_steps'], color='grey', lw=0.5)
            ax.annotate(c['stage'], (c['env_steps'], 0), xycoords=('data', 'axes fraction'),
                        rotation=90, fontsize=6, va='bottom', ha='right', color='grey')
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


def search_path(policy_path):
    """Where CMA-ES keeps its search state beside the policy file (rl/cmaes.py)."""
    return policy_path[:-len('.npz')] + '.cma.pickle'


def _state(args, config, policy_path):
    """(PolicyIO, search, training dict, env config) to start from: fresh, or the file's with
    --resume. The search is a CmaSearch, or ARS's (weights, ObsStats)."""
    from .env import model_xml
    from ..gait.legs import LegMap
    from .policy_io import PolicyIO
    method = METHODS[args.method]
    if args.resume:
        if not os.path.exists(policy_path):
            raise GurdyError('--resume: no policy file %s' % policy_path)
        policy = LinearPolicy.load(policy_path)
        t = policy.training
        if t.get('method') != method or policy.variant != args.variant:
            raise GurdyError('--resume: %s is not a %s run of variant %s'
                             % (policy_path, method, args.variant))
        for key in HYPER[args.method]:
            before = t['hyper'].get(key, MISSING_HYPER.get(key))
            if key == 'episode_seconds' and before is None:
                before = policy.env_config['episode_seconds']
            if key == 'direction_iterations' and isinstance(before, int):
                before = [before]          # a file of when one number was all it could be
            if before != getattr(args, key):
                raise GurdyError('--resume: %s was trained with --%s %s'
                                 % (policy_path, key.replace('_', '-'), before))
        io = PolicyIO(LegMap.from_urdf(model_xml(args.variant)), policy.env_config)
        if args.method == 'cma':
            path = search_path(policy_path)
            if not os.path.exists(path):
                raise GurdyError('--resume: no search state %s beside the policy' % path)
            search = CmaSearch.load(path)
            if search.iteration != t['iteration']:
                raise GurdyError('--resume: %s is of iteration %d, the policy of %d'
                                 % (path, search.iteration, t['iteration']))
        else:
            search = (policy.weights,
                      ars.ObsStats(io.obs_size, t['obs_count'], t['obs_sum'], t['obs_sumsq']))
        return io, search, t, policy.env_config
    io = PolicyIO(LegMap.from_urdf(model_xml(args.variant)), config)
    training = {'method': method, 'hyper': {k: getattr(args, k) for k in HYPER[args.method]},
                'iteration': 0, 'env_steps': 0, 'curve': [], 'wall_seconds': 0.0}
    if args.method == 'cma':
        search = None                   # made by the first iteration's stage
    else:
        search = (np.zeros((io.n, io.obs_size)), ars.ObsStats(io.obs_size))
    return io, search, training, config


def _ars_iteration(args, search, mask, it, pool):
    """One ARS iteration: (search, policy weights, mean, std, results, evaluation results, the
    rollouts' mean return)."""
    weights, stats = search
    deltas, jobs = ars.iteration_jobs(weights, stats, args.seed, it, args.directions, args.noise,
                                      args.eval_episodes, mask)
    results = pool.run(jobs)
    pairs = results[:2 * args.directions]
    rp = [r.total for r in pairs[0::2]]
    rm = [r.total for r in pairs[1::2]]
    weights = ars.update(weights, deltas, rp, rm, args.top, args.step_size)
    for r in results:
        stats.add(r.steps, r.obs_sum, r.obs_sumsq)
    return ((weights, stats), weights, stats.mean, stats.std, results,
            results[2 * args.directions:], float(np.mean(rp + rm)))


def cma_stages(args, config, names):
    """The CMA-ES schedule: [(stage name, first iteration, mask, sigma, command)]:
      1. each goal direction of the variant's command section alone (its command_parts entries
         searched, its command held: a speed drawn from the goal range times the direction),
      2. then turning each way on the spot (the wz parts, wz held at observation.command_scale's:
         the turns the heading hold calls for),
      3. then all of --inputs together up to --iterations, on the env's own episodes (every
         goal direction in turn).
    command: ('held', (vx, vy, wz)), ('speed', direction) or None (the env's own draw)."""
    spec = config['command'][args.variant]
    stages = []
    first = 0

    def add(name, count, parts, sigma, command):
        nonlocal first
        mask = np.array([float(any(n.startswith(p) for p in parts)) for n in names])
        if not mask.any():
            raise GurdyError('--direction-iterations and --turn-iterations need '
                             'observation.command_parts')
        stages.append((name, first, mask, sigma, command))
        first += count
    counts = args.direction_iterations
    if any(counts) and 'directions' in spec:
        if len(counts) not in (1, len(spec['directions'])):
            raise GurdyError('--direction-iterations: %d numbers for %d directions'
                             % (len(counts), len(spec['directions'])))
        for i, d in enumerate(spec['directions']):
            parts = ['%s/%s%s' % (kind, axis, '+' if v > 0 else '-')
                     for axis, v in zip(('vx', 'vy', 'wz'), d) if v
                     for kind in ('command_parts', 'heading_parts')]
            add('%s alone' % direction_name(d), counts[i % len(counts)], parts, args.sigma,
                ('speed', tuple(d)))
    if args.turn_iterations:
        rate = config['observation']['command_scale'][2]
        for sign, name in ((1, 'turning left'), (-1, 'turning right')):
            add(name, args.turn_iterations, ['command_parts/wz' + '+-'[sign < 0]], args.sigma,
                ('held', (0.0, 0.0, sign * rate)))
    stages.append(('all together', first, input_mask(names, args.inputs), args.refine_sigma,
                   None))
    return stages


def stage_defaults(args, config):
    """Set --direction-iterations and --iterations where they were not given: the variant's
    DIRECTION_ITERATIONS, and for CMA-ES the end of the direction and turning stages."""
    if args.direction_iterations is None:
        args.direction_iterations = list(DIRECTION_ITERATIONS[args.variant])
    if args.iterations is not None:
        return
    if args.method != 'cma':
        args.iterations = ARS_ITERATIONS
        return
    spec = config['command'][args.variant]
    counts = args.direction_iterations
    directions = len(spec.get('directions', ())) if any(counts) else 0
    end = sum(counts[i % len(counts)] for i in range(directions)) + 2 * args.turn_iterations
    if end < 1:
        raise GurdyError('no direction or turning stages: give --iterations')
    args.iterations = end


def _cma_iteration(args, search, it, pool, stages, speeds):
    k = max(i for i, stage in enumerate(stages) if stage[1] <= it)
    name, _, mask, sigma, command = stages[k]
    if search is None or search.stage != name:
        base = None if search is None else search.weights()
        search = CmaSearch(args.shape, mask, sigma, args.seed + 1000 * k, args.popsize, base, name)
    commands = None
    if command is not None:
        kind, value = command
        commands = []
        for e in range(args.episodes):
            rng = np.random.default_rng(ars.episode_seed(args.seed, it, e))
            speed = float(rng.uniform(*speeds)) if kind == 'speed' else 1.0
            commands.append(tuple(speed * v for v in value))
    jobs = search.iteration_jobs(args.seed, it, args.episodes, args.eval_episodes, commands)
    results = pool.run(jobs)
    scored = search.popsize * args.episodes
    returns = search.update([r.total for r in results[:scored]])
    n = search.shape[1]
    return (search, search.weights(), np.zeros(n), np.ones(n), results, results[scored:],
            float(np.mean(returns)))


def train(args, say=print):
    """Run the training args describe; returns the LinearPolicy written to the output file."""
    if args.inputs is None:
        args.inputs = DEFAULT_INPUTS[args.method]
    if args.episode_seconds is None:
        args.episode_seconds = EPISODE_SECONDS[args.method]
    if args.sigma is None:
        args.sigma = SIGMA[args.variant]
    overrides = {} if args.episode_seconds is None else {'episode_seconds': args.episode_seconds}
    config = load_env_config(args.config, **overrides)
    stage_defaults(args, config)
    out = args.out or artifacts_dir('rl', 'gurdy_walk_%s.npz' % args.variant)
    if not out.endswith('.npz'):
        out += '.npz'
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    io, search, training, config = _state(args, config, out)
    start = training['iteration']
    mask = input_mask(io.observation_names(), args.inputs)
    method = METHODS[args.method]
    if args.method == 'cma':
        args.shape = (io.n, io.obs_size)
        stages = cma_stages(args, config, io.observation_names())
        speeds = config['command'][args.variant].get('speed')
    started_ray = False
    if args.workers > 0:
        start_ray(args.address, args.workers)
        started_ray = args.address is None
        pool = RayPool(args.variant, config, args.workers)
    else:
        pool = LocalPool(args.variant, config)
    say('training %s, variant %s with %s: iterations %d..%d, %s' % (
        ENV_ID, args.variant, method, start + 1, args.iterations,
        'in this process' if args.workers == 0 else '%d Ray workers%s' % (
            args.workers, ' on ' + args.address if args.address else '')))
    bar = Bar(args.iterations, start, args.quiet)
    policy = None
    try:
        for it in range(start, args.iterations):
            t0 = time.monotonic()
            if args.method == 'cma':
                step = _cma_iteration(args, search, it, pool, stages, speeds)
            else:
                step = _ars_iteration(args, search, mask, it, pool)
            search, weights, mean, std, results, evals, mean_return = step
            training['iteration'] = it + 1
            training['env_steps'] += sum(r.steps for r in results)
            training['wall_seconds'] += time.monotonic() - t0
            point = {'iteration': it + 1, 'env_steps': training['env_steps'],
                     'eval_return': float(np.mean([r.total for r in evals])) if evals else
                     float('nan'),
                     'eval_steps': float(np.mean([r.steps for r in evals])) if evals else 0.0,
                     'mean_return': mean_return, 'wall_seconds': training['wall_seconds']}
            if args.method == 'cma':
                point['stage'] = search.stage
            training['curve'].append(point)
            count = 0.0                 # CMA-ES: no statistics (rl/cmaes.py)
            if args.method == 'ars':
                stats = search[1]
                count = stats.count
                training.update(obs_count=stats.count, obs_sum=stats.total.tolist(),
                                obs_sumsq=stats.total_sq.tolist())
            policy = LinearPolicy(weights, mean, std, count,
                                  io.observation_names(), io.joints, ENV_ID, args.variant, config,
                                  training)
            if args.method == 'cma':
                search.iteration = it + 1
                search.save(search_path(out))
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
            plot_curve(training['curve'], png, '%s %s, %s' % (ENV_ID, args.variant, method))
            say('policy: %s\nlearning curve: %s' % (out, png))
    return policy or LinearPolicy.load(out)


def main(argv=None):
    parser = build_parser()
    args = parser.parse_args(argv)
    for key in ('iterations', 'directions', 'top', 'episodes'):
        if getattr(args, key) is not None and getattr(args, key) < 1:
            parser.error('--%s must be >= 1' % key)
    if args.eval_episodes < 0 or args.workers < 0 or args.popsize < 0:
        parser.error('--eval-episodes, --workers and --popsize must be >= 0')
    if args.popsize == 1:
        parser.error('--popsize must be 0 (the default) or >= 2')
    numbers = [v for v in (args.step_size, args.noise, args.sigma) if v is not None]
    if not all(v > 0 and math.isfinite(v) for v in numbers):     # --sigma None: the variant's
        parser.error('--step-size, --noise and --sigma must be > 0')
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
