"""control_toolbox::Pid semantics, against sequences computed by hand from pid.cpp, and the
angles package helpers."""
import math

import pytest

from my_gurdy_description.angles import (
    normalize_angle, normalize_angle_positive, shortest_angular_distance,
    shortest_angular_distance_with_large_limits, two_pi_complement)
from my_gurdy_description.control.pid import Pid, gains_from_params, pid_from_params
from my_gurdy_description.errors import GurdyError

approx = pytest.approx
DT = 0.001


def test_p_only():
    pid = Pid(p=3.0)
    assert pid.compute_command(0.5, DT) == approx(1.5)
    assert pid.compute_command(-0.2, DT) == approx(-0.6)


def test_integral_is_zero_without_i_clamp():
    # the course's pid {p: 3, i: 1, d: 0}: i_clamp defaults to 0, so no integral at all
    pid = pid_from_params({'p': 3.0, 'i': 1.0, 'd': 0.0}, '/gurdy/c/pid')
    for _ in range(1000):
        cmd = pid.compute_command(0.5, DT)
    assert cmd == approx(1.5)
    assert pid.i_error == approx(0.5)   # the error integral still accumulates


def test_integral_clamped_at_i_term():
    pid = Pid(p=0.0, i=2.0, i_max=0.3, i_min=-0.3)
    # i_error = 0.1, 0.2, 0.3 -> i_term = 0.2, 0.3 (clamped), 0.3
    assert pid.compute_command(1.0, 0.1) == approx(0.2)
    assert pid.compute_command(1.0, 0.1) == approx(0.3)
    assert pid.compute_command(1.0, 0.1) == approx(0.3)
    assert pid.i_error == approx(0.3)      # no antiwindup: i_error winds up past the clamp
    # unwinding from i_error 0.3 needs the whole wound-up error: 0.3 - 0.1 = 0.2 -> 0.4 clamped
    assert pid.compute_command(-1.0, 0.1) == approx(0.3)


def test_antiwindup_clamps_i_error():
    pid = Pid(p=0.0, i=2.0, i_max=0.3, i_min=-0.3, antiwindup=True)
    for _ in range(3):
        cmd = pid.compute_command(1.0, 0.1)
    assert pid.i_error == approx(0.15)     # i_max / i
    assert cmd == approx(0.3)
    assert pid.compute_command(-1.0, 0.1) == approx(2.0 * 0.05)   # unwinds at once


def test_antiwindup_negative_i_gain_sorts_bounds():
    pid = Pid(p=0.0, i=-2.0, i_max=0.3, i_min=-0.3, antiwindup=True)
    for _ in range(5):
        cmd = pid.compute_command(1.0, 0.1)
    assert pid.i_error == approx(0.15)
    assert cmd == approx(-0.3)


def test_derivative_by_finite_difference_from_zero():
    pid = Pid(p=0.0, d=0.5)
    # first call differentiates against p_error_last = 0 (upstream: no special first step)
    assert pid.compute_command(0.1, 0.01) == approx(0.5 * 10.0)
    assert pid.compute_command(0.15, 0.01) == approx(0.5 * 5.0)
    assert pid.compute_command(0.15, 0.01) == approx(0.0)


def test_negative_dt_reuses_last_derivative():
    pid = Pid(p=0.0, d=1.0)
    pid.compute_command(0.1, 0.01)              # d_error = 10
    assert pid.compute_command(0.5, -0.01) == approx(10.0)


def test_error_dot_given():
    pid = Pid(p=1.0, d=2.0)
    assert pid.compute_command_with_rate(0.5, -0.25, DT) == approx(0.5 - 0.5)


@pytest.mark.parametrize('bad', [math.nan, math.inf, -math.inf])
def test_non_finite_error_returns_zero_and_keeps_state(bad):
    pid = Pid(p=1.0, i=1.0, i_max=10, i_min=-10)
    pid.compute_command(0.5, 0.1)
    before = (pid.i_error, pid.p_error_last, pid.cmd)
    assert pid.compute_command(bad, 0.1) == 0.0
    assert (pid.i_error, pid.p_error_last, pid.cmd) == before
    assert pid.compute_command_with_rate(0.5, bad, 0.1) == 0.0
    assert pid.i_error == before[0]


def test_dt_zero_returns_zero():
    pid = Pid(p=1.0, i=1.0, i_max=10, i_min=-10)
    assert pid.compute_command(0.5, 0.0) == 0.0
    assert pid.i_error == 0.0 and pid.p_error_last == 0.0


def test_reset():
    pid = Pid(p=1.0, i=1.0, d=1.0, i_max=10, i_min=-10)
    pid.compute_command(0.5, 0.1)
    pid.reset()
    assert (pid.p_error_last, pid.p_error, pid.i_error, pid.d_error, pid.cmd) == (0, 0, 0, 0, 0)
    assert pid.gains.p == 1.0


def test_params_i_clamp_and_overrides():
    g = gains_from_params({'p': 2, 'i_clamp': -0.5}, 'ns')
    assert (g.p, g.i, g.d, g.i_max, g.i_min, g.antiwindup) == (2.0, 0.0, 0.0, 0.5, -0.5, False)
    g = gains_from_params({'p': 1.0, 'i_clamp': 0.5, 'i_clamp_min': 0.2, 'i_clamp_max': -0.7,
                           'antiwindup': True}, 'ns')
    assert (g.i_max, g.i_min, g.antiwindup) == (0.7, -0.2, True)


def test_params_errors():
    with pytest.raises(GurdyError, match=r'^No p gain specified for pid.  Namespace: /g/c/pid$'):
        gains_from_params({'i': 1.0}, '/g/c/pid')
    with pytest.raises(GurdyError, match='No p gain specified'):
        gains_from_params(None, '/g/c/pid')
    with pytest.raises(GurdyError, match="'i' must be a number"):
        gains_from_params({'p': 1.0, 'i': 'x'}, 'ns')
    with pytest.raises(GurdyError, match="'antiwindup' must be true or false"):
        gains_from_params({'p': 1.0, 'antiwindup': 1}, 'ns')


# -- angles ----------------------------------------------------------------------------------
def test_normalize():
    assert normalize_angle(math.pi) == approx(math.pi)
    assert normalize_angle(-math.pi) == approx(math.pi)
    assert normalize_angle(3 * math.pi / 2) == approx(-math.pi / 2)
    assert normalize_angle_positive(-math.pi / 2) == approx(3 * math.pi / 2)
    assert two_pi_complement(-math.pi / 4) == approx(7 * math.pi / 4)
    assert two_pi_complement(0.0) == approx(2 * math.pi)


def test_shortest_wraps_near_pi():
    assert shortest_angular_distance(math.pi - 0.1, -math.pi + 0.1) == approx(0.2)
    assert shortest_angular_distance(-math.pi + 0.1, math.pi - 0.1) == approx(-0.2)


def test_large_limits_upstream_examples():
    pi = math.pi
    assert shortest_angular_distance_with_large_limits(0, 10.5 * pi, -2 * pi, 2 * pi) == \
        (True, approx(0.5 * pi))
    assert shortest_angular_distance_with_large_limits(0, 10.5 * pi, -2 * pi, 0.1 * pi) == \
        (True, approx(-1.5 * pi))
    ok, _ = shortest_angular_distance_with_large_limits(10.5 * pi, 0, -2 * pi, 2 * pi)
    assert not ok
    ok, delta = shortest_angular_distance_with_large_limits(0.0, 0.5, 0.25, -0.25)
    assert not ok and delta == approx(0.5)


def test_large_limits_goes_the_long_way_round_a_stop():
    # limits [-3, 3] around 0, from 2.9 to -2.9: the short way (+0.48) crosses pi, outside
    ok, delta = shortest_angular_distance_with_large_limits(2.9, -2.9, -3.0, 3.0)
    assert ok and delta == approx(-5.8)


def test_large_limits_from_outside_still_gives_a_delta():
    ok, delta = shortest_angular_distance_with_large_limits(0.01, -0.5, -1.55, 0.0)
    assert not ok and delta == approx(-0.51)
