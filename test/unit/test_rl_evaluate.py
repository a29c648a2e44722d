"""The walking metrics (rl/metrics.py) on trajectories made up in closed form, and the evaluation
command (rl/evaluate.py) on a few short episodes of a policy file."""
import math

import numpy as np
import pytest

from my_gurdy_description.rl import evaluate
from my_gurdy_description.rl.metrics import direction_name, summarise, walk_metrics
from my_gurdy_description.rl.policy import LinearPolicy

T = np.linspace(0.0, 20.0, 1001)


def test_straight_walk_at_any_heading_is_measured_in_the_robots_frame():
    for heading in (0.0, 2.0, -3.0):             # walking left at 0.025 m/s, facing `heading`
        c, s = math.cos(heading), math.sin(heading)
        xy = np.stack([-s * 0.025 * T, c * 0.025 * T], axis=1) + (1.0, -2.0)
        m = walk_metrics(T, xy, np.full(len(T), heading), (0.0, 0.025, 0.0))
        assert m['velocity'] == pytest.approx((0.0, 0.025), abs=1e-12)
        assert m['speed_along'] == pytest.approx(0.025)
        assert m['speed_error'] == pytest.approx(0.0, abs=1e-9)
        assert m['heading_drift'] == 0.0 and m['duration'] == pytest.approx(20.0)


def test_slow_sideways_slip_and_drift_count():
    # forward command 0.03, achieved 0.024 forward and 0.018 to the right: error |(-0.006,
    # -0.018)| / 0.03; the heading wanders by 10 deg and comes back (the largest counts), wrapping
    # through +-pi on the way
    yaw = math.pi - 0.05 + math.radians(10) * np.sin(math.pi * T / 20.0)
    yaw = np.remainder(yaw + math.pi, 2 * math.pi) - math.pi
    h = np.unwrap(yaw)
    body = np.array([0.024, -0.018])
    step = np.diff(T)[:, None] * np.stack([np.cos(h[:-1]) * body[0] - np.sin(h[:-1]) * body[1],
                                           np.sin(h[:-1]) * body[0] + np.cos(h[:-1]) * body[1]],
                                          axis=1)
    xy = np.vstack([[0.0, 0.0], np.cumsum(step, axis=0)])
    m = walk_metrics(T, xy, yaw, (0.03, 0.0, 0.0))
    assert m['velocity'] == pytest.approx((0.024, -0.018), abs=1e-9)
    assert m['speed_along'] == pytest.approx(0.024)
    assert m['speed_error'] == pytest.approx(math.hypot(0.006, 0.018) / 0.03)
    assert math.degrees(m['heading_drift']) == pytest.approx(10.0, abs=1e-3)
    # a commanded turn is no drift: yaw = wz t exactly
    turn = walk_metrics(T, np.zeros((len(T), 2)), 0.3 * T, (0.0, 0.0, 0.3))
    assert turn['heading_drift'] == pytest.approx(0.0, abs=1e-9)
    assert turn['speed_error'] == 0.0 and direction_name((0, 0, 0.3)) == 'turn'
    with pytest.raises(ValueError):
        walk_metrics([0.0, 0.0], [(0, 0), (1, 1)], [0, 0], (0.02, 0, 0))


def test_summary_passes_and_fails_by_the_goal():
    goal = dict(evaluate.GOALS['base'])
    good = {'speed_along': 0.024, 'speed_error': 0.1, 'heading_drift': 0.1, 'fell': False}
    rows = [dict(good, command=list(c)) for c in
            ((0.025, 0, 0), (-0.025, 0, 0), (0, 0.025, 0), (0, -0.025, 0))] * 5
    table, overall = summarise(rows, goal)
    assert [e['direction'] for e in table] == ['forward', 'backward', 'left', 'right']
    assert overall['passed'] and overall['fall_fraction'] == 0.0
    rows[0] = dict(rows[0], fell=True)                     # 1 in 20 falls: 5 %, allowed
    rows[3] = dict(rows[3], speed_error=2.0)               # right: mean error 0.1 + 1.9 / 5
    table, overall = summarise(rows, goal)
    assert not overall['passed'] and overall['reasons'] == ['right: speed error 48 % > 20 %']
    assert table[0]['fall_fraction'] == pytest.approx(0.2)


def test_the_evaluation_command_on_short_episodes(tmp_path, capsys):
    from my_gurdy_description.rl.env import GurdyWalkEnv
    env = GurdyWalkEnv()
    try:
        policy = LinearPolicy.zeros(env.io, env_config=env.config)   # stands still
    finally:
        env.close()
    path = str(tmp_path / 'stand.npz')
    policy.save(path)
    plan = evaluate.episode_plan(4, 0, (0.02, 0.03))
    assert [direction_name(c) for _, c in plan] == ['forward', 'backward', 'left', 'right']
    assert plan == evaluate.episode_plan(4, 0, (0.02, 0.03)) != evaluate.episode_plan(4, 1, (
        0.02, 0.03))
    assert evaluate.main(['--policy', path, '--episodes', '4', '--seconds', '0.4', '--check']) == 1
    out = capsys.readouterr().out
    assert 'forward' in out and 'right' in out
    assert 'FAIL (forward: speed error' in out          # standing is 100 % off the command
    assert evaluate.main(['--policy', str(tmp_path / 'none.npz')]) == 1
    assert 'cannot read the policy file' in capsys.readouterr().err


def test_command_bounds_cover_what_the_env_draws():
    from my_gurdy_description.rl.config import command_bounds, load_env_config
    axes = load_env_config(command={'base': {'vx': [0.01, 0.03], 'vy': [-0.02, 0.02],
                                             'wz': [0.0, 0.0]},
                                    'yaw_joints': {'directions': [[1, 0, 0], [0, -1, 0]],
                                                   'speed': [0.02, 0.05]}})
    assert command_bounds(axes, 'base') == {'vx': (0.0, 0.03), 'vy': (-0.02, 0.02),
                                            'wz': (0.0, 0.0)}
    assert command_bounds(axes, 'yaw_joints') == {'vx': (0.0, 0.05), 'vy': (-0.05, 0.0),
                                                  'wz': (0.0, 0.0)}
