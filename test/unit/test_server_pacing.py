"""How the simulation server's loop spends its CPU: the real-time pacer sleeps once per few steps,
/clock goes out once per such burst, and fast mode steps at a lower CPU priority."""
import subprocess
import sys
import textwrap

import pytest

from my_gurdy_description.gazebo import pacing
from my_gurdy_description.gazebo.pacing import Pacer

from fake_wall_clock import FakeClock


def test_real_time_sleeps_once_per_slack_and_never_runs_further_ahead():
    clk = FakeClock()
    pacer = Pacer(0.001, 1.0, clock=clk, sleep=clk.sleep)
    ahead = []
    for k in range(1, 2001):
        clk.t += 0.00005                     # a step costs 50 us of wall time
        pacer.wait()
        ahead.append(k * 0.001 - clk.t)
    assert clk.t == pytest.approx(2.0, abs=pacing.SLACK)
    # one sleep per burst of a little more than SLACK of sim time (5 steps here)
    assert 2.0 / (pacing.SLACK + 0.0015) <= len(clk.slept) <= 2.0 / pacing.SLACK
    assert max(ahead) <= pacing.SLACK + 1e-9


def test_the_clock_goes_out_once_per_burst_at_real_time():
    from my_gurdy_description.gazebo import server
    assert server.CLOCK_WALL_PERIOD['real_time'] == pacing.SLACK
    assert server.CLOCK_WALL_PERIOD['fast'] <= server.CLOCK_WALL_PERIOD['real_time']


def test_fast_mode_lowers_the_loop_threads_priority_and_real_time_restores_it():
    code = textwrap.dedent('''
        import os, threading
        from my_gurdy_description.gazebo import server
        me = threading.main_thread().native_id
        base = os.getpriority(os.PRIO_PROCESS, me)
        server.set_priority(server.FAST_NICE)
        fast = os.getpriority(os.PRIO_PROCESS, me)
        server.set_priority(0)
        print(base, fast, os.getpriority(os.PRIO_PROCESS, me))
    ''')
    out = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    base, fast, back = (int(v) for v in out.stdout.split())
    from my_gurdy_description.gazebo import server
    assert fast == min(19, base + server.FAST_NICE)
    assert back in (base, fast)          # lowering the niceness again may need privileges
