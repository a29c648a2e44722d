"""Our move sequences and tolerance maths against the course's own example script
(../shared/course/course_joint_mover.py beside the checkout, run unchanged): its methods run
without ROS on an object that skips __init__, with gurdy_movement_look recording the targets it
is given. Skipped where that folder is absent."""
import importlib.util
import math
import os
import random

import pytest

from mover_helpers import gurdy_planner, gurdy_table
from repo_paths import COURSE_SCRIPT, COURSE_SCRIPT_MISSING

from my_gurdy_description.angles import angle_error, within_tolerance

pytestmark = pytest.mark.skipif(not os.path.exists(COURSE_SCRIPT), reason=COURSE_SCRIPT_MISSING)

HIPS = ('head_upperlegM1_joint', 'head_upperlegM2_joint', 'head_upperlegM3_joint')
KNEES = ('upperlegM1_lowerlegM1_joint', 'upperlegM2_lowerlegM2_joint', 'upperlegM3_lowerlegM3_joint')
ORDER = HIPS + KNEES          # the argument order of the course's gurdy_movement_look


def course_module():
    spec = importlib.util.spec_from_file_location('course_joint_mover', COURSE_SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


COURSE = course_module() if os.path.exists(COURSE_SCRIPT) else None


def course_mover(joints=None):
    mover = object.__new__(COURSE.gurdyJointMover)
    mover.calls = []
    mover.gurdy_movement_look = lambda *targets: mover.calls.append(dict(zip(ORDER, targets)))
    mover.gurdy_joint_dictionary = dict(joints or {})
    return mover


def test_init_is_the_courses_two_moves():
    course = course_mover()
    course.gurdy_init_pos_sequence()
    moves = gurdy_planner().init()
    assert [m.targets for m in moves] == course.calls
    assert len(moves) == 2
    assert all(moves[0].targets[j] == -1.55 for j in HIPS)
    assert all(moves[0].targets[j] == 0.0 for j in KNEES)
    assert all(v == -1.55 for v in moves[1].targets.values())


@pytest.mark.parametrize('c', [0.2, 0.3333, 0.45, 0.67])
@pytest.mark.parametrize('hops', [1, 2, 5, 15])
def test_hop_is_exactly_the_courses_formula(monkeypatch, c, hops):
    course = course_mover()
    monkeypatch.setattr(COURSE.random, 'uniform', lambda low, high: c)
    course.gurdy_hop(num_hops=hops)
    moves = gurdy_planner().hop(hops, c)
    assert [m.targets for m in moves] == course.calls      # bit for bit
    assert all(not m.clamped for m in moves)
    assert len(moves) == hops


def test_hop_alternates_between_the_two_course_phases():
    c, b = 0.4, -1.55
    moves = gurdy_planner().hop(6, c)
    for i, move in enumerate(moves):
        upper = {move.targets[j] for j in HIPS}
        lower = {move.targets[j] for j in KNEES}
        if i % 2 == 0:
            assert upper == {b} and lower == {b - 2 * c}
        else:
            assert upper == {b + c} and lower == {b + 2 * c}
    assert [m.name for m in moves] == ['hop_%d' % i for i in range(1, 7)]


def test_hop_beyond_the_knee_limit_is_clamped_where_the_course_sends_it_raw(monkeypatch):
    c = 0.7                                   # b - 2c = -2.95 < -2.9
    course = course_mover()
    monkeypatch.setattr(COURSE.random, 'uniform', lambda low, high: c)
    course.gurdy_hop(num_hops=3)
    moves = gurdy_planner().hop(3, c)
    table = gurdy_table()
    for move, raw in zip(moves, course.calls):
        assert move.targets == {j: table[j].clamp(v) for j, v in raw.items()}
    assert moves[0].clamped == KNEES and moves[0].targets[KNEES[0]] == -2.9
    assert moves[1].clamped == ()


def test_random_moves_stay_within_the_courses_ranges():
    moves = gurdy_planner().random(50, random.Random(3))
    for move in moves:
        assert all(-1.55 <= move.targets[j] <= 0.0 for j in HIPS)
        assert all(-2.9 <= move.targets[j] <= 1.5708 for j in KNEES)


@pytest.mark.parametrize('reading, target', [
    (-1.55, -1.5), (-1.55, -1.7), (-2.9, -2.95), (0.3, -0.3), (3.0, -3.1), (-3.1, 3.1),
    (6.2, 0.05), (-6.2, -0.05), (-1.0, 1.0), (0.04, -0.04)])
def test_tolerance_agrees_with_the_courses_check(reading, target):
    course = course_mover({'j': reading})
    assert course.gurdy_check_continuous_joint_value('j', target) == within_tolerance(reading, target, 0.1)


def test_course_check_with_a_reading_of_exactly_zero_prints_but_still_compares(capsys):
    # `if not joint_reading:` is true for 0.0 (and -0.0): the course prints the whole dictionary
    # and the joint name on every check (5 Hz per joint); its `assert "..."` asserts a non-empty
    # string, so it never fails, and the comparison then goes on with 0.0.
    course = course_mover({'j': 0.0})
    assert course.gurdy_check_continuous_joint_value('j', 0.05) is True
    assert course.gurdy_check_continuous_joint_value('j', 0.3) is False
    out = capsys.readouterr().out
    assert out.count('joint_name===>j') == 2
    assert within_tolerance(0.0, 0.05, 0.1) and not within_tolerance(0.0, 0.3, 0.1)


def test_course_check_with_a_missing_joint_crashes():
    # A joint absent from joint_states reaches convert_angle_to_unitary(None): TypeError, which
    # ends the course's script. Ours reports the joint as "no reading" instead (test_mover_runner).
    course = course_mover({'other': 1.0})
    with pytest.raises(TypeError):
        course.gurdy_check_continuous_joint_value('j', 0.0)


def test_course_angle_maths_agree_with_ours_away_from_zero():
    course = course_mover()
    for k in range(-300, 300):
        x = k * 0.0731
        for y in (-2.9, -1.55, 0.0, 1.5708, math.pi):
            theirs = course.assertAlmostEqualAngles(course.convert_angle_to_unitary(x),
                                                    course.convert_angle_to_unitary(y))
            ours = angle_error(x, y)
            assert theirs == pytest.approx(ours, abs=1e-6)
