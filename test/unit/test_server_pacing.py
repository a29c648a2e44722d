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


def _run_paced(batched, steps=2000, step_cost=0.00005):
    """(wall time, sleeps, steps run before each sleep, batches) of a real-time loop of `steps`
    steps."""
    clk = FakeClock()
    pacer = Pacer(0.001, 1.0, clock=clk, sleep=clk.sleep)
    done, at_sleep, batches = 0, [], 0
    while done < steps:
        batches += 1
        n = pacer.burst(20) if batched else 1
        n = min(n, steps - done)
        clk.t += n * step_cost
        done += n
        before = len(clk.slept)
        pacer.wait(n)
        if len(clk.slept) > before:
            at_sleep.append(done)
    return clk.t, clk.slept, at_sleep, batches


def test_a_burst_runs_the_steps_a_wait_after_each_would_and_sleeps_alike():
    t_each, slept_each, at_each, batches_each = _run_paced(False)
    t_burst, slept_burst, at_burst, batches = _run_paced(True)
    assert at_burst == at_each and len(at_each) > 300
    assert batches_each == 2000 and batches <= len(at_each) + 1      # one batch per sleep
    assert slept_burst == pytest.approx(slept_each, abs=1e-9)
    assert t_burst == pytest.approx(t_each, abs=1e-9)


def test_a_burst_is_at_least_one_step_and_at_most_the_cap():
    clk = FakeClock()
    pacer = Pacer(0.001, 1.0, clock=clk, sleep=clk.sleep)
    assert pacer.burst(20) == int(pacing.SLACK / 0.001) + 1
    clk.t += 0.05                        # fell behind by 50 steps
    assert pacer.burst(20) == 20
    pacer.wait(20)
    clk.t = pacer.start + (pacer.steps - 10) * 0.001     # 10 steps ahead of the schedule
    assert pacer.burst(20) == 1
    assert Pacer(0.001, 0.0, clock=clk, sleep=clk.sleep).burst(20) == 20   # not paced
