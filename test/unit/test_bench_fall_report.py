"""bench/fall.py's report: failed trials with their seed, and at real time each trial's
real-time factor with whether the loop kept real time (pure logic, no simulation)."""
import math

from my_gurdy_description.bench import fall as bench_fall

JOINTS = [('head_upperlegM1_joint', -1.55, 0.0)]


def _result(seed, recovered, pace=None):
    trial = bench_fall.fall_trial(seed, JOINTS, 0.04, 0.4)
    return bench_fall.FallResult(trial, 'upside_down', 0.3, recovered,
                                 3.0 if recovered else math.nan, None, 2.0 if recovered else 170.0,
                                 pace)


def test_stepped_run_reports_no_pace_and_names_the_failed_seed():
    lines = bench_fall.report([_result(1, True), _result(2, False)], 10.0)
    assert not any('real-time factor' in line for line in lines)
    assert lines[-1].endswith('N in 2')
    assert '1/2 upright within 10 s sim' in lines[-2]


def test_real_time_run_tells_trials_behind_real_time():
    results = [_result(1, True, 0.99), _result(2, False, 0.6), _result(3, True, 1.0)]
    lines = bench_fall.report(results, 10.0)
    failed = [line for line in lines if line.startswith('fall seed    2')]
    assert failed and 'real-time factor 0.60 (behind)' in failed[0]
    assert 'kept real time (factor >= 0.9) in 2/3 trials, lowest factor 0.60' in '\n'.join(lines)
    assert '(behind)' not in [line for line in lines if line.startswith('fall seed    1')][0]
