"""Recordings and their numbers (ROS-free): adding samples, commanded values, move boundaries,
upright share / upside down / distance / real-time factor, the summary lines and goals."""
import math

import pytest

from my_gurdy_description.record.recording import MoveRecord, Recording
from my_gurdy_description.record.stats import run_stats
from my_gurdy_description.sim_math import quaternion_from_rpy

JOINTS = ['hip', 'knee']


def recording(tilts_deg, dt=0.02, xy_speed=(0.1, 0.0), session=True):
    """A Recording with one base pose per tilt (roll), moving at xy_speed m/s, joints alongside."""
    rec = Recording(list(JOINTS), {'hip': (-1.55, 0.0), 'knee': (-2.9, 1.5708)})
    for i, tilt in enumerate(tilts_deg):
        t = 10.0 + i * dt
        rec.add_base(t, (xy_speed[0] * i * dt, xy_speed[1] * i * dt, 0.1),
                     quaternion_from_rpy(math.radians(tilt), 0.0, 0.0))
        rec.add_joints(t, {'hip': -1.0, 'knee': -2.0})
    if session:
        rec.session = (rec.base_t[0], rec.base_t[-1])
        rec.wall = (100.0, 100.0 + (rec.base_t[-1] - rec.base_t[0]) / 4.0)
    return rec


def test_samples_and_missing_joints_are_nan():
    rec = Recording(list(JOINTS))
    rec.add_joints(1.0, {'hip': 0.5})
    t, q = rec.joints_array()
    assert t.tolist() == [1.0] and q[0, 0] == 0.5 and math.isnan(q[0, 1])


def test_commanded_is_clamped_to_the_limits_and_move_starts_are_target_changes():
    rec = Recording(list(JOINTS), {'knee': (-2.9, 1.5708)})
    for t, knee in ((1.0, -1.55), (1.2, -1.55), (1.5, -3.0), (1.7, -3.0), (2.0, -0.1)):
        rec.add_command(t, {'hip': -1.55, 'knee': knee})
    t, v = rec.commanded('knee')
    assert t.tolist() == [1.0, 1.2, 1.5, 1.7, 2.0]
    assert v.tolist() == [-1.55, -1.55, -2.9, -2.9, -0.1]       # -3.0 clamped as the controller does
    assert rec.move_starts() == [1.0, 1.5, 2.0]                 # resends are not new moves
    rec.moves = [MoveRecord('a', 1.0, 0.3, True), MoveRecord('b', 1.5, 0.2, True)]
    assert rec.move_at(0.5) is None and rec.move_at(1.6).name == 'b'


def test_upright_share_end_tilt_distance_and_real_time_factor():
    rec = recording([0, 10, 20, 40, 50, 10, 5, 0])             # 2 of 8 samples at 30 deg or more
    rec.moves = [MoveRecord('a', 10.0, 0.3, True), MoveRecord('b', 10.3, 0.1, True)]
    s = run_stats(rec)
    assert s.upright_share == pytest.approx(6 / 8)
    assert s.max_tilt_deg == pytest.approx(50.0)
    assert s.final_tilt_deg == pytest.approx(0.0, abs=1e-6) and not s.upside_down
    assert s.distance_xy == pytest.approx(0.1 * 7 * 0.02)
    assert s.path_xy == pytest.approx(s.distance_xy)
    assert s.real_time_factor == pytest.approx(4.0)
    assert s.sample_rate == pytest.approx(50.0)
    assert (s.move_mean, s.move_max) == (pytest.approx(0.2), pytest.approx(0.3))
    checks = dict(s.checks())
    assert checks['every move arrived'] and checks['every move <= 0.5 s sim']
    assert not checks['upright >= 95 % of the time'] and checks['not upside down at the end']
    text = '\n'.join(s.lines())
    assert 'moves: 2 done, 2 arrived, 0 not arrived' in text
    assert 'upright (tilt < 30 deg): 75.0 % of 8 poses sampled at 50 Hz sim' in text
    assert 'real-time factor 4.00' in text


def test_upside_down_and_moves_not_arrived():
    rec = recording([0, 60, 120, 175])
    rec.moves = [MoveRecord('a', 10.0, 5.0, False)]
    s = run_stats(rec)
    assert s.upside_down and s.final_tilt_deg == pytest.approx(175.0)
    assert not s.all_arrived and s.move_mean is None
    assert 'UPSIDE DOWN' in '\n'.join(s.lines())
    assert not any(ok for _, ok in s.checks())


def test_only_poses_inside_the_session_count():
    rec = recording([80, 80, 0, 0, 0, 80])
    rec.session = (rec.base_t[2], rec.base_t[4])
    s = run_stats(rec)
    assert s.samples == 3 and s.upright_share == 1.0


def test_an_empty_recording_says_n_a():
    s = run_stats(Recording(list(JOINTS)))
    assert s.samples == 0 and s.upright_share is None and not s.all_arrived
    assert 'n/a' in '\n'.join(s.lines())
