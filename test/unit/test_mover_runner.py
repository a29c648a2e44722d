"""The move runner with a fake clock: arrival, resending, timeouts naming the joints that missed."""
import math

import pytest

from mover_helpers import FakeClock, FakeJoints, gurdy_planner

from my_gurdy_description.errors import GurdyError
from my_gurdy_description.gait.mover import Move
from my_gurdy_description.gait.runner import SessionSummary, run_move

STAND = {'head_upperlegM1_joint': -1.55, 'head_upperlegM2_joint': -1.55, 'head_upperlegM3_joint': -1.55,
         'upperlegM1_lowerlegM1_joint': -1.55, 'upperlegM2_lowerlegM2_joint': -1.55,
         'upperlegM3_lowerlegM3_joint': -1.55}


def run(move, joints, clock, **kw):
    kw.setdefault('timeout', 5.0)
    return run_move(move, joints.read, joints.send, clock.now, clock.sleep, **kw)


def test_move_arrives_and_takes_the_time_the_joints_need():
    clock = FakeClock()
    joints = FakeJoints(clock, {n: 0.0 for n in STAND}, speed=2.0)
    result = run(Move('stand', STAND), joints, clock)
    assert result.arrived
    # 1.55 rad at 2 rad/s, within 0.1: 0.725 s; checked every 0.02 s
    assert result.duration == pytest.approx(0.74, abs=0.021)
    assert result.max_error <= 0.1 and result.missed == []
    assert result.describe().startswith('stand: arrived in 0.7')
    # resent every 0.2 s, the first at once
    times = [t - 100.0 for t, _ in joints.sent]
    assert times[0] == 0.0 and len(times) == result.sends == 4
    assert all(b - a == pytest.approx(0.2, abs=1e-9) for a, b in zip(times, times[1:]))
    assert all(targets == STAND for _, targets in joints.sent)


def test_already_there_arrives_at_once_with_one_send():
    clock = FakeClock()
    joints = FakeJoints(clock, STAND)
    result = run(Move('stand', STAND), joints, clock)
    assert result.arrived and result.duration == 0.0 and result.sends == 1


def test_readings_of_zero_count():
    clock = FakeClock()
    targets = {n: 0.0 for n in STAND}
    joints = FakeJoints(clock, {n: (-0.0 if i % 2 else 0.0) for i, n in enumerate(STAND)})
    assert run(Move('zero', targets), joints, clock).arrived


def test_wrapped_readings_count():
    clock = FakeClock()
    joints = FakeJoints(clock, {'a': -math.pi + 0.01, 'b': 2 * math.pi - 0.02})
    result = run(Move('wrap', {'a': math.pi, 'b': 0.03}), joints, clock)
    assert result.arrived and result.duration == 0.0


def test_timeout_reports_which_joint_did_not_arrive_and_by_how_much():
    clock = FakeClock()
    joints = FakeJoints(clock, {n: 0.0 for n in STAND}, stuck=['upperlegM2_lowerlegM2_joint'])
    result = run(Move('init_lower', STAND), joints, clock, timeout=2.0)
    assert not result.arrived
    assert result.duration == pytest.approx(2.0, abs=1e-9)
    assert [e.joint for e in result.missed] == ['upperlegM2_lowerlegM2_joint']
    assert result.missed[0].error == pytest.approx(1.55)
    assert result.missed[0].reading == 0.0
    assert result.describe() == ('init_lower: NOT ARRIVED after 2.000 s (tolerance 0.100 rad): '
                                 'upperlegM2_lowerlegM2_joint off by 1.550 rad (reading 0.000, target -1.550)')
    assert result.sends == 11                       # 0, 0.2, ..., 2.0


def test_timeout_lists_every_missed_joint_worst_first_and_missing_readings():
    clock = FakeClock()
    joints = FakeJoints(clock, {n: -1.0 for n in STAND}, stuck=['head_upperlegM1_joint', 'upperlegM3_lowerlegM3_joint'],
                        missing=['head_upperlegM3_joint'])
    targets = dict(STAND, upperlegM3_lowerlegM3_joint=-2.5)
    result = run(Move('m', targets), joints, clock, timeout=1.0)
    assert [e.joint for e in result.missed] == ['head_upperlegM3_joint', 'upperlegM3_lowerlegM3_joint',
                                                'head_upperlegM1_joint']
    text = result.describe()
    assert 'head_upperlegM3_joint: no reading (target -1.550)' in text
    assert 'upperlegM3_lowerlegM3_joint off by 1.500 rad' in text
    assert 'head_upperlegM1_joint off by 0.550 rad' in text


def test_clock_going_backwards_restarts_the_move():
    clock = FakeClock()
    joints = FakeJoints(clock, {'a': 0.0}, stuck=['a'])
    jumped = []

    def reset(dt):
        if clock.t > 100.5 and not jumped:
            jumped.append(clock.t)
            clock.t = 0.0
    clock.hooks.append(reset)
    result = run(Move('m', {'a': 1.0}), joints, clock, timeout=1.0)
    assert not result.arrived and clock.t == pytest.approx(1.0, abs=1e-9)


@pytest.mark.parametrize('kw', [{'timeout': 0}, {'tolerance': -0.1}, {'check_period': float('nan')},
                                {'resend_period': 0}])
def test_bad_run_parameters(kw):
    clock = FakeClock()
    joints = FakeJoints(clock, {'a': 0.0})
    with pytest.raises(GurdyError, match='must be a positive number'):
        run(Move('m', {'a': 0.0}), joints, clock, **kw)


def test_session_of_init_and_hops_with_summary():
    clock = FakeClock()
    moves, _ = gurdy_planner().plan('hop', hops=4, angle_change=0.7)
    joints = FakeJoints(clock, {n: 0.0 for n in STAND}, speed=4.0)
    summary = SessionSummary()
    for move in moves:
        summary.add(run(move, joints, clock, timeout=3.0))
    assert summary.moves_done == 6 and summary.all_arrived and summary.timeouts == []
    assert summary.lines()[0] == 'moves: 6 done, 6 arrived, 0 timed out'
    assert summary.lines()[1].startswith('time per arrived move (s): mean ')
    # the clamped hop targets (-2.9 for b - 2c = -2.95) are reached
    assert joints.positions['upperlegM1_lowerlegM1_joint'] == pytest.approx(-0.15, abs=0.1)


def test_summary_with_a_timeout():
    clock = FakeClock()
    joints = FakeJoints(clock, {'a': 0.0, 'b': 0.0}, stuck=['b'])
    summary = SessionSummary()
    summary.add(run(Move('one', {'a': 0.5}), joints, clock, timeout=1.0))
    summary.add(run(Move('two', {'a': 0.0, 'b': 1.0}), joints, clock, timeout=1.0))
    assert not summary.all_arrived and [r.name for r in summary.timeouts] == ['two']
    lines = summary.lines()
    assert lines[0] == 'moves: 2 done, 1 arrived, 1 timed out'
    assert lines[-1].startswith('timed out: two: NOT ARRIVED after 1.000 s') and 'b off by 1.000 rad' in lines[-1]


def test_move_period_hands_over_on_the_next_tick_but_reports_the_arrival():
    from my_gurdy_description.gait.mover import Move
    from my_gurdy_description.gait.runner import run_move
    clock = {'t': 0.0}
    sent = []

    def sleep(dt):
        clock['t'] += dt

    def positions():                      # the joint gets there 0.13 s after the first send
        return {'j': -1.0 if clock['t'] >= 0.13 else 0.0}
    move = Move('m', {'j': -1.0})
    result = run_move(move, positions, sent.append, lambda: clock['t'], sleep, timeout=2.0,
                      check_period=0.01, move_period=0.2)
    assert result.arrived
    assert abs(result.duration - 0.13) < 0.011           # the real arrival time
    assert abs(clock['t'] - 0.2) < 1e-6                   # handed over on the 0.2 s tick
    assert all(s == {'j': -1.0} for s in sent)
    clock['t'] = 0.0
    run_move(move, positions, sent.append, lambda: clock['t'], sleep, timeout=2.0,
             check_period=0.01)
    assert abs(clock['t'] - 0.13) < 0.011                 # without it: at once
