"""The trainer (rl/train.py with rl/ars.py or rl/cmaes.py) for real: one short iteration on a
private Ray instance with 2 workers (every Ray server on loopback, nothing left running
afterwards), then --resume in this process, which goes on from the saved iteration exactly as an
uninterrupted run."""
import numpy as np
import psutil
import pytest

from my_gurdy_description.rl import train, workers
from my_gurdy_description.rl.policy import LinearPolicy

TINY = ['--iterations', '1', '--method', 'ars', '--directions', '1', '--top', '1',
        '--eval-episodes', '1', '--episode-seconds', '0.2', '--quiet']
TINY_CMA = ['--method', 'cma', '--popsize', '3', '--eval-episodes', '1', '--episode-seconds', '0.2',
            '--quiet', '--workers', '0']


def ray_processes():
    return [c for c in psutil.Process().children(recursive=True)
            if c.is_running() and c.status() != psutil.STATUS_ZOMBIE]


def test_one_iteration_on_two_ray_workers_then_resume(tmp_path):
    out = str(tmp_path / 'walk.npz')
    ray = workers.start_ray(None, 2)
    try:
        listening = [c.laddr.ip.replace('::ffff:', '') for proc in ray_processes() for c in proc.net_connections('tcp')
                     if c.status == psutil.CONN_LISTEN]
        assert listening and set(listening) <= {'127.0.0.1', '::1'}, listening
        args = train.build_parser().parse_args(TINY + ['--workers', '2', '--out', out])
        policy = train.train(args, say=lambda text: None)
    finally:
        workers.stop_ray()
    assert not ray.is_initialized()
    psutil.wait_procs(ray_processes(), timeout=10)
    assert ray_processes() == []
    assert policy.training['iteration'] == 1 and policy.training['env_steps'] == 3 * 10
    assert policy.weights.any() and (tmp_path / 'walk.png').stat().st_size > 1000
    args = train.build_parser().parse_args(TINY[:1] + ['2'] + TINY[2:] +
                                           ['--workers', '0', '--out', out, '--resume'])
    resumed = train.train(args, say=lambda text: None)
    saved = LinearPolicy.load(out)
    assert saved.training['iteration'] == resumed.training['iteration'] == 2
    assert [c['iteration'] for c in saved.training['curve']] == [1, 2]
    assert saved.env_config['episode_seconds'] == pytest.approx(0.2)
    bad = train.build_parser().parse_args(TINY + ['--workers', '0', '--out', out, '--resume',
                                                 '--noise', '0.5'])
    with pytest.raises(Exception, match='--noise'):
        train.train(bad, say=lambda text: None)


def test_resumed_run_repeats_the_uninterrupted_one(tmp_path):
    def run(out, iterations, resume=False):
        args = train.build_parser().parse_args(
            ['--iterations', str(iterations)] + TINY[2:] + ['--directions', '2', '--workers', '0',
                                                            '--out', out]
            + (['--resume'] if resume else []))
        return train.train(args, say=lambda text: None)
    straight = run(str(tmp_path / 'a.npz'), 2)
    run(str(tmp_path / 'b.npz'), 1)
    resumed = run(str(tmp_path / 'b.npz'), 2, resume=True)
    assert straight.weights.any()
    assert straight.weights.tobytes() == resumed.weights.tobytes()
    assert straight.obs_mean.tobytes() == resumed.obs_mean.tobytes()


def test_inputs_pick_the_searched_weights():
    from my_gurdy_description.rl import ars
    names = ['j1/position', 'j1/velocity', 'clock/sin', 'clock/cos', 'clock_command/vx_sin']
    assert train.input_mask(names, 'all') is None
    mask = train.input_mask(names, 'clock, clock_command')
    assert mask.tolist() == [0, 0, 1, 1, 1]
    with pytest.raises(Exception, match='no observation named imu'):
        train.input_mask(names, 'clock,imu')
    stats = ars.ObsStats(len(names))
    weights = np.ones((2, len(names)))
    deltas, jobs = ars.iteration_jobs(weights, stats, 0, 0, 3, 0.1, 0, mask)
    assert not deltas[:, :, :2].any() and deltas[:, :, 2:].all()
    assert all((w[:, :2] == 1).all() for w, *_ in jobs)


def test_cma_searches_each_direction_then_all_and_resumes_exactly(tmp_path):
    def run(out, iterations, resume=False):
        args = train.build_parser().parse_args(
            ['--iterations', str(iterations), '--out', out, '--direction-iterations', '1',
             '--turn-iterations', '1']
            + TINY_CMA + (['--resume'] if resume else []))
        return train.train(args, say=lambda text: None)
    first = run(str(tmp_path / 'c.npz'), 1)
    names = first.obs_names
    searched = {names[i] for i in np.flatnonzero(first.weights.any(axis=0))}
    assert searched == {'command_parts/vx+', 'command_parts/vx+_sin', 'command_parts/vx+_cos',
                        'heading_parts/vx+', 'heading_parts/vx+_sin', 'heading_parts/vx+_cos'}
    straight = run(str(tmp_path / 'a.npz'), 8)
    run(str(tmp_path / 'b.npz'), 5)
    resumed = run(str(tmp_path / 'b.npz'), 8, resume=True)
    t = straight.training
    assert t['method'] == 'CMA-ES' and t['iteration'] == 8
    assert [c['stage'] for c in t['curve']] == ['forward alone', 'backward alone', 'left alone',
                                                'right alone', 'turning left', 'turning right',
                                                'all together', 'all together']
    assert t['env_steps'] == 8 * 4 * 10     # 3 candidates and one evaluation, 10 steps each
    assert not straight.obs_mean.any() and (straight.obs_std == 1).all()
    assert straight.weights.tobytes() == resumed.weights.tobytes()
    searched = {names[i].split('/')[0] for i in np.flatnonzero(straight.weights.any(axis=0))}
    assert searched == {'bias', 'clock', 'command_parts', 'heading_parts'}
    (tmp_path / 'b.cma.pickle').unlink()
    with pytest.raises(Exception, match='no search state'):
        run(str(tmp_path / 'b.npz'), 9, resume=True)


def test_the_command_line_with_the_default_step_size(tmp_path, capsys):
    """`python3 -m my_gurdy_description.rl.train` as typed (no --sigma): one generation of the
    first direction stage; bad numbers stop it with the usage line."""
    out = str(tmp_path / 'cli.npz')
    assert train.main(['--iterations', '1'] + TINY_CMA + ['--out', out]) == 0
    saved = LinearPolicy.load(out)
    assert saved.training['hyper']['sigma'] == train.SIGMA['base']
    assert saved.training['curve'][0]['stage'] == 'forward alone'
    for bad in (['--sigma', '0'], ['--sigma', 'nan'], ['--noise', '-1']):
        with pytest.raises(SystemExit) as stop:
            train.main(['--iterations', '1'] + TINY_CMA + ['--out', out] + bad)
        assert stop.value.code == 2
        assert 'must be > 0' in capsys.readouterr().err


def test_direction_iterations_per_direction_and_the_recipe_defaults():
    from my_gurdy_description.rl.config import load_env_config
    parse = train.build_parser().parse_args
    config = load_env_config()
    args = parse([])
    assert args.direction_iterations is None and args.iterations is None   # set by train()
    train.stage_defaults(args, config)
    assert args.direction_iterations == [40, 40, 55, 55] and args.iterations == 190
    args = parse(['--variant', 'yaw_joints'])
    train.stage_defaults(args, config)
    assert args.direction_iterations == [55, 55, 55, 55] and args.iterations == 220
    for given, end in ((['--direction-iterations', '3'], 12),
                       (['--direction-iterations', '3', '--turn-iterations', '2'], 16),
                       (['--direction-iterations', '3', '--iterations', '5'], 5),
                       (['--method', 'ars'], train.ARS_ITERATIONS)):
        args = parse(given)
        train.stage_defaults(args, config)
        assert args.iterations == end, given
    with pytest.raises(Exception, match='give --iterations'):
        train.stage_defaults(parse(['--direction-iterations', '0']), config)
    assert parse([]).episode_seconds is None          # 12 s with CMA-ES, set by train()
    assert train.EPISODE_SECONDS == {'cma': 12.0, 'ars': None}
    assert parse([]).sigma is None and train.SIGMA == {'base': 0.2, 'yaw_joints': 0.05}
    names = ['bias', 'command_parts/vx+', 'command_parts/vx-', 'command_parts/vy+',
             'command_parts/vy-', 'heading_parts/vx+']
    stages = train.cma_stages(parse(['--direction-iterations', '2,3,4,5', '--inputs', 'all',
                                     '--sigma', '0.2']), config, names)
    assert [(name, first) for name, first, *_ in stages] == [
        ('forward alone', 0), ('backward alone', 2), ('left alone', 5), ('right alone', 9),
        ('all together', 14)]
    assert stages[0][2].tolist() == [0, 1, 0, 0, 0, 1]      # forward: its parts only
    stages = train.cma_stages(parse(['--direction-iterations', '3', '--inputs', 'all']), config,
                              names)
    assert [first for _, first, *_ in stages] == [0, 3, 6, 9, 12]
    with pytest.raises(Exception, match='2 numbers for 4 directions'):
        train.cma_stages(parse(['--direction-iterations', '2,3', '--inputs', 'all']), config,
                         names)
    for bad in ('2,x', '-1'):
        with pytest.raises(SystemExit):
            parse(['--direction-iterations', bad])


def test_resume_refuses_other_episode_seconds(tmp_path):
    def run(extra, resume=False):
        args = train.build_parser().parse_args(
            ['--iterations', '1', '--out', str(tmp_path / 'e.npz'), '--direction-iterations', '1']
            + TINY_CMA + extra + (['--resume'] if resume else []))
        return train.train(args, say=lambda text: None)
    saved = run([])
    assert saved.training['hyper']['episode_seconds'] == 0.2
    assert saved.env_config['episode_seconds'] == 0.2
    with pytest.raises(Exception, match='trained with --episode-seconds 0.2'):
        run(['--episode-seconds', '0.4', '--iterations', '2'], resume=True)
