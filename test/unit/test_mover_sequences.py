"""Move sequences from the gait YAML: init, hop (seeded or given c), random (seeded), poses."""
import random

import pytest
import yaml

from mover_helpers import ROOT, gurdy_planner, gurdy_table

from my_gurdy_description.errors import GurdyError
from my_gurdy_description.gait.config import (load_gait_config, load_poses, parse_gait_config,
                                              parse_poses, read_yaml)
from my_gurdy_description.gait.mover import MovePlanner

HOP_YAML = ROOT / 'config' / 'gait' / 'hop.yaml'


def gait_data():
    return read_yaml(HOP_YAML)


def test_repository_yaml_files_load_and_fit_gurdy():
    gait = load_gait_config()
    assert gait.hop.basic_angle == -1.55 and gait.hop.angle_change_range == (0.2, 0.7)
    assert gait.hop.hops == 15 and gait.run.tolerance == 0.1
    planner = gurdy_planner()            # validates init steps and every pose against the limits
    assert {'stand', 'init', 'zero'} <= set(planner.poses)


def test_plan_hop_runs_the_init_first_like_the_course_loop():
    moves, c = gurdy_planner().plan('hop', hops=3, angle_change=0.5)
    assert c == 0.5
    assert [m.name for m in moves] == ['init_upper', 'init_lower', 'hop_1', 'hop_2', 'hop_3']
    moves, _ = gurdy_planner().plan('hop', hops=3, angle_change=0.5, init=False)
    assert [m.name for m in moves] == ['hop_1', 'hop_2', 'hop_3']
    moves, _ = gurdy_planner().plan('hop', angle_change=0.5, init=False)
    assert len(moves) == 15                                      # hop.yaml's hops


def test_plan_init():
    moves, c = gurdy_planner().plan('init')
    assert [m.name for m in moves] == ['init_upper', 'init_lower'] and c is None


def test_hop_angle_change_is_seeded_and_within_range():
    planner = gurdy_planner()
    drawn = [planner.plan('hop', rng=random.Random(seed))[1] for seed in range(40)]
    assert all(0.2 <= c <= 0.7 for c in drawn)
    assert len(set(drawn)) == 40
    again = planner.plan('hop', rng=random.Random(7))
    first = planner.plan('hop', rng=random.Random(7))
    assert again == first


@pytest.mark.parametrize('c', [0.1, 0.71, float('nan'), -0.5])
def test_hop_angle_change_out_of_range_is_an_error(c):
    with pytest.raises(GurdyError, match='angle change .* is outside 0.2..0.7'):
        gurdy_planner().plan('hop', angle_change=c)


def test_hop_zero_hops_is_just_the_init():
    moves, _ = gurdy_planner().plan('hop', hops=0, angle_change=0.3)
    assert [m.name for m in moves] == ['init_upper', 'init_lower']
    with pytest.raises(GurdyError, match='hops must be >= 0'):
        gurdy_planner().hop(-1, 0.3)


def test_random_is_seeded_and_within_limits():
    planner = gurdy_planner()
    table = gurdy_table()
    a, _ = planner.plan('random', moves=20, rng=random.Random(1))
    b, _ = planner.plan('random', moves=20, rng=random.Random(1))
    c, _ = planner.plan('random', moves=20, rng=random.Random(2))
    assert a == b and a != c
    assert len(a) == 20 and [m.name for m in a[:2]] == ['random_1', 'random_2']
    for move in a:
        assert set(move.targets) == set(table.names)
        table.validate(move.targets)
    assert len(planner.plan('random', rng=random.Random(0))[0]) == 5      # hop.yaml random.moves


def test_pose_roles_expand_and_joint_names_win():
    move = gurdy_planner().pose('lift_m1')
    assert move.name == 'pose_lift_m1'
    assert move.targets['head_upperlegM1_joint'] == -0.6
    assert move.targets['upperlegM1_lowerlegM1_joint'] == -0.3
    assert move.targets['head_upperlegM2_joint'] == -1.55
    assert move.targets['upperlegM3_lowerlegM3_joint'] == -1.55
    assert len(move.targets) == 6


def test_partial_pose_commands_only_its_joints():
    planner = MovePlanner(gurdy_table(), load_gait_config(), {'knees': {'lower': -1.0}})
    assert set(planner.pose('knees').targets) == {
        'upperlegM1_lowerlegM1_joint', 'upperlegM2_lowerlegM2_joint', 'upperlegM3_lowerlegM3_joint'}


def test_unknown_pose_and_missing_pose_name():
    with pytest.raises(GurdyError, match='unknown pose nope .known: crouch, init, lift_m1, stand, zero'):
        gurdy_planner().plan('pose', pose='nope')
    with pytest.raises(GurdyError, match='mode pose needs a pose name'):
        gurdy_planner().plan('pose')
    with pytest.raises(GurdyError, match='unknown mode walk'):
        gurdy_planner().plan('walk')


def test_out_of_limit_pose_in_yaml_is_a_clear_error(tmp_path):
    path = tmp_path / 'poses.yaml'
    path.write_text('poses:\n  ok: {upper: -1.0}\n  bad: {upper: -1.0, upperlegM2_lowerlegM2_joint: 2.0}\n')
    with pytest.raises(GurdyError) as err:
        MovePlanner(gurdy_table(), load_gait_config(), load_poses(path))
    assert str(err.value) == ('pose bad: upperlegM2_lowerlegM2_joint = 2 is outside its limits '
                              '[-2.9, 1.5708]')


@pytest.mark.parametrize('text, message', [
    ('poses: {a: {upper: high}}', r"poses.a.upper: expected a number, got 'high'"),
    ('poses: {a: {}}', 'poses.a: expected a non-empty mapping'),
    ('poses: []', 'expected a non-empty mapping under poses'),
    ('- 1', 'expected a mapping at the top level'),
    ('poses: {a: [1, 2', 'not valid YAML'),
])
def test_malformed_poses_yaml(tmp_path, text, message):
    path = tmp_path / 'poses.yaml'
    path.write_text(text)
    with pytest.raises(GurdyError, match=message):
        load_poses(path)


def test_pose_with_unknown_key():
    with pytest.raises(GurdyError, match='pose p: tail is neither a role .upper, lower. nor a commanded joint'):
        MovePlanner(gurdy_table(), load_gait_config(), parse_poses({'poses': {'p': {'tail': 0.0}}}))


def test_missing_file():
    with pytest.raises(GurdyError, match='cannot read /no/such.yaml'):
        load_poses('/no/such.yaml')


@pytest.mark.parametrize('edit, message', [
    (lambda d: d['hop'].pop('phases'), r'hop: missing key phases'),
    (lambda d: d['hop'].update(angle_change_range=[0.7, 0.2]), 'expected \\[low, high\\]'),
    (lambda d: d['hop'].update(hops=-2), 'hop.hops: expected a whole number >= 0'),
    (lambda d: d['run'].update(tolerance=0), 'run.tolerance: must be > 0'),
    (lambda d: d['init'][0].pop('name'), r'init\[0\]: missing key name'),
    (lambda d: d['init'][1]['targets'].update(upper='x'), r'init\[1\].targets.upper: expected a number'),
])
def test_malformed_gait_yaml(edit, message):
    data = gait_data()
    edit(data)
    with pytest.raises(GurdyError, match=message):
        parse_gait_config(data, 'hop.yaml')


def test_init_step_beyond_limits_is_an_error():
    data = gait_data()
    data['init'][0]['targets']['upper'] = 0.5
    with pytest.raises(GurdyError, match='init step init_upper: head_upperlegM1_joint = 0.5 is outside'):
        MovePlanner(gurdy_table(), parse_gait_config(data, 'hop.yaml'))


def test_hop_pattern_is_data():
    # Another variant (lower back to b on the high phase) is one YAML edit away.
    data = gait_data()
    data['hop']['phases'][1] = {'upper': 1.0, 'lower': 0.0}
    planner = MovePlanner(gurdy_table(), parse_gait_config(yaml.safe_load(yaml.safe_dump(data))))
    second = planner.hop(2, 0.3)[1]
    assert second.targets['head_upperlegM1_joint'] == -1.55 + 0.3
    assert second.targets['upperlegM1_lowerlegM1_joint'] == -1.55
