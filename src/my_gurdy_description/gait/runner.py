"""Running a Move with an injected clock: send targets, wait until every joint is within tolerance.

`run_move` is ROS-free: it gets callables for the joint readings ({joint: rad}), for sending the
targets, for the time (s) and for sleeping, so the same code runs on ROS sim time and in unit tests
with a fake clock. It resends the targets at `resend_period`, checks at `check_period`, and returns
a MoveResult saying whether the move arrived, how long it took, and each joint's error.
"""
import math
from dataclasses import dataclass, field
from typing import Dict, List, Optional

from my_gurdy_description.errors import GurdyError
from my_gurdy_description.angles import angle_error
from my_gurdy_description.gait.mover import Move


@dataclass(frozen=True)
class JointError:
    joint: str
    target: float
    reading: Optional[float]      # None: no reading for this joint
    error: float                  # rad, modulo 2 pi; inf without a (finite) reading

    def describe(self):
        if self.reading is None:
            return '%s: no reading (target %.3f)' % (self.joint, self.target)
        return '%s off by %.3f rad (reading %.3f, target %.3f)' % (
            self.joint, self.error, self.reading, self.target)


@dataclass(frozen=True)
class MoveResult:
    move: Move
    arrived: bool
    duration: float               # s of the injected clock from first send to arrival (or timeout)
    errors: Dict[str, JointError]
    tolerance: float
    sends: int

    @property
    def name(self):
        return self.move.name

    @property
    def missed(self) -> List[JointError]:
        """The joints that were not within tolerance at the end, worst first."""
        bad = [e for e in self.errors.values() if not e.error <= self.tolerance]
        return sorted(bad, key=lambda e: -e.error)

    @property
    def max_error(self):
        return max((e.error for e in self.errors.values()), default=0.0)

    def describe(self):
        if self.arrived:
            return '%s: arrived in %.3f s (max error %.3f rad)' % (self.name, self.duration, self.max_error)
        return '%s: NOT ARRIVED after %.3f s (tolerance %.3f rad): %s' % (
            self.name, self.duration, self.tolerance, '; '.join(e.describe() for e in self.missed))


def joint_errors(targets, readings):
    out = {}
    for name, target in targets.items():
        reading = readings.get(name)
        out[name] = JointError(name, target, reading, angle_error(reading, target))
    return out


def run_move(move, read_positions, send, now, sleep, timeout, tolerance=0.1,
             check_period=0.02, resend_period=0.2, move_period=0.0):
    """Send `move`'s targets and wait until every joint reading is within `tolerance` (rad, modulo
    2 pi) of its target or `timeout` s have passed; targets are resent every `resend_period` s.
    With `move_period` > 0 an arrived move returns only at the first multiple of it after the
    arrival (the course's script checks every 0.2 s, so its robot settles that long before the
    next move); the result keeps the arrival time.

    read_positions() -> {joint: rad}; send(targets); now() -> s; sleep(s)."""
    if move_period < 0 or not math.isfinite(move_period):
        raise GurdyError('move_period must be >= 0, got %r' % (move_period,))
    result = _wait_arrival(move, read_positions, send, now, sleep, timeout, tolerance,
                           check_period, resend_period)
    if result.arrived and move_period > 0:
        ticks = math.floor(result.duration / move_period + 1e-9) + 1
        _hold(move, send, now, sleep, ticks * move_period - result.duration, resend_period)
    return result


def _hold(move, send, now, sleep, seconds, resend_period):
    """Keep sending the targets (every resend_period) for `seconds` more (a clock reset ends it)."""
    start = now()
    while True:
        t = now()
        if t - start >= seconds - 1e-9 or t < start:
            return
        send(dict(move.targets))
        sleep(min(resend_period, seconds - (t - start)))


def _wait_arrival(move, read_positions, send, now, sleep, timeout, tolerance, check_period,
                  resend_period):
    for label, value in (('timeout', timeout), ('tolerance', tolerance),
                         ('check_period', check_period), ('resend_period', resend_period)):
        if not (math.isfinite(value) and value > 0):
            raise GurdyError('%s must be a positive number, got %r' % (label, value))
    if not move.targets:
        raise GurdyError('move %s has no targets' % move.name)
    start = now()
    last_send, sends = None, 0
    while True:
        t = now()
        if t < start:                 # the clock went backwards (simulation reset): start again
            start, last_send = t, None
        if last_send is None or t - last_send >= resend_period - 1e-9:
            send(dict(move.targets))
            last_send, sends = t, sends + 1
        errors = joint_errors(move.targets, read_positions())
        arrived = all(e.error <= tolerance for e in errors.values())
        if arrived or t - start >= timeout:
            return MoveResult(move, arrived, t - start, errors, tolerance, sends)
        sleep(min(check_period, start + timeout - t))


@dataclass
class SessionSummary:
    """What a mover session did: every MoveResult, and the totals a person wants to read."""
    results: List[MoveResult] = field(default_factory=list)

    def add(self, result):
        self.results.append(result)
        return result

    @property
    def moves_done(self):
        return len(self.results)

    @property
    def timeouts(self) -> List[MoveResult]:
        return [r for r in self.results if not r.arrived]

    @property
    def all_arrived(self):
        return not self.timeouts

    def durations(self, arrived_only=True):
        return [r.duration for r in self.results if r.arrived or not arrived_only]

    def lines(self):
        times = self.durations()
        out = ['moves: %d done, %d arrived, %d timed out'
               % (self.moves_done, self.moves_done - len(self.timeouts), len(self.timeouts))]
        if times:
            out.append('time per arrived move (s): mean %.3f, min %.3f, max %.3f; total %.3f'
                       % (sum(times) / len(times), min(times), max(times),
                          sum(self.durations(arrived_only=False))))
        out.extend('timed out: ' + r.describe() for r in self.timeouts)
        return out
