"""The stepping benchmark's own measurements (`make bench`) run and report every figure (their
values are the machine's: only their presence and sign are checked here)."""
import os

from my_gurdy_description.bench import stepping


def test_measure_reports_raw_replay_calls_and_loop():
    r = stepping.measure(steps=200, repeat=1, settle=0.1)
    for key in ('raw', 'replay', 'calls', 'loop', 'raw_cpu', 'calls_cpu', 'loop_cpu', 'guard_us'):
        assert r[key] > 0, key
    assert r['time_step'] == 0.001


def test_scale_reports_every_count_and_plots(tmp_path):
    rows = stepping.scale((1, 2), robot_steps=200, repeat=1)
    assert [r['robots'] for r in rows] == [1, 2]
    for r in rows:
        assert all(r[k] > 0 for k in ('loop', 'physics', 'calls', 'raw1'))
    path = stepping.plot_scale(rows, str(tmp_path / 'scale.png'))
    assert os.path.getsize(path) > 1000
