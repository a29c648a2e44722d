"""Tolerance maths of the joint mover: angles compared modulo 2 pi, near +-pi, across 2 pi, at 0."""
import math

import pytest

from my_gurdy_description.angles import angle_error, within_tolerance

PI = math.pi


@pytest.mark.parametrize('reading, target, expected', [
    (0.0, 0.0, 0.0),
    (-0.0, 0.0, 0.0),
    (0.0, -0.0, 0.0),
    (-0.0, 0.05, 0.05),
    (0.0, 2 * PI, 0.0),                # a whole turn apart
    (-2 * PI, 0.0, 0.0),
    (4 * PI + 0.03, 0.0, 0.03),
    (PI, -PI, 0.0),                    # the same angle written both ways
    (PI - 0.02, -PI + 0.03, 0.05),     # near +-pi: the short way round, through pi
    (-PI + 0.01, PI - 0.01, 0.02),
    (2 * PI - 0.05, 0.05, 0.1),        # across the 2 pi wrap
    (0.05, 2 * PI - 0.05, 0.1),
    (-1.55, -1.45, 0.1),
    (0.0, PI, PI),                     # the largest possible error
    (1.0, 1.0 + PI, PI),
])
def test_angle_error(reading, target, expected):
    assert angle_error(reading, target) == pytest.approx(expected, abs=1e-12)
    assert angle_error(target, reading) == pytest.approx(expected, abs=1e-12)


@pytest.mark.parametrize('reading', [float('nan'), float('inf'), -float('inf'), None])
def test_no_finite_reading_is_never_within(reading):
    assert angle_error(reading, 0.0) == math.inf
    assert not within_tolerance(reading, 0.0, 0.1)
    assert not within_tolerance(reading, 0.0, 10.0)


def test_within_tolerance_edges():
    assert within_tolerance(0.0, 0.0, 0.1)          # a reading of exactly 0.0 is a reading
    assert within_tolerance(-0.0, 0.09, 0.1)
    assert not within_tolerance(0.0, 0.11, 0.1)
    assert within_tolerance(PI - 0.04, -PI + 0.05, 0.1)
    assert not within_tolerance(PI - 0.06, -PI + 0.05, 0.1)
    assert within_tolerance(2 * PI - 0.04, 0.05, 0.1)
    assert not within_tolerance(-1.55, -1.55 - 0.1001, 0.1)


def test_error_stays_in_zero_to_pi_over_many_turns():
    for k in range(-2000, 2000):
        a = k * 0.0137
        for b in (-PI, -1.55, 0.0, 1.5708, PI):
            err = angle_error(a, b)
            assert 0.0 <= err <= PI
            assert math.cos(err) == pytest.approx(math.cos(a - b), abs=1e-9)
