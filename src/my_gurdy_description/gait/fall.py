"""Fall detection and recovery, ROS-free (time injected): config/gait/fall.yaml.

FallClassifier: orientation quaternion (x, y, z, w) -> upright / tilted / on_side / upside_down
from the tilt of the body's Z axis, with hysteresis (a bound must be crossed by a margin to leave
the current state) and a hold time (a new state must persist before it is reported).

RecoveryMachine: idle -> recovering (attempts of timed joint-target steps, the odd leg rotating
between attempts; the first one picked by `odd_leg` from the body's orientation when the
recovery starts) -> idle once upright after an attempt, or -> cooldown after max_attempts. The
steps drive the hips and knees; a leg's yaw joint (the yaw_joints model) is held at 0 throughout,
so each leg swings in its own plane as the steps assume (a leg turned by the gait or by
set_model_configuration otherwise pushes askew: bench_fall's 200 trials, 39 of the first 50
up at the first attempt with the yaw joints at 0, 35 without).
`update(time, state)` returns the joint targets to command at that time (None = nothing new).
The legs and their hip (`upper`) and knee (`lower`) joints come from the leg map (gait/legs.py).
"""
import math
from dataclasses import dataclass
from typing import Dict, Optional, Tuple

from my_gurdy_description import sim_math
from my_gurdy_description.errors import GurdyError
from my_gurdy_description.gait.config import CONFIG_DIR, _Reader, number, read_yaml

FALL_YAML = CONFIG_DIR / 'fall.yaml'
STATES = ('upright', 'tilted', 'on_side', 'upside_down')
ODD_LEG_CHOICES = ('in_turn', 'lowest', 'highest')


# ------------------------------------------------------------------------------ configuration
@dataclass(frozen=True)
class ClassifierConfig:
    bounds_deg: Tuple[float, float, float]     # tilted, on_side, upside_down
    hysteresis_deg: float
    hold_time: float


@dataclass(frozen=True)
class RecoveryStep:
    name: str
    duration: float
    odd: Tuple[float, float]                   # (upper, lower) of the odd leg
    pushers: Tuple[float, float]               # (upper, lower) of the other legs


@dataclass(frozen=True)
class RecoveryConfig:
    fallen_states: Tuple[str, ...]
    steps: Tuple[RecoveryStep, ...]
    max_attempts: int
    cooldown: float
    odd_leg: str = 'in_turn'

    def attempt_duration(self):
        return sum(s.duration for s in self.steps)


@dataclass(frozen=True)
class FallConfig:
    classifier: ClassifierConfig
    recovery: RecoveryConfig
    source: str = '<dict>'


def _leg_pose(reader, key):
    leg = reader.sub(key)
    return leg.number('upper'), leg.number('lower')


def parse_fall_config(data, source='<dict>'):
    top = _Reader(data, source)
    cls = top.sub('classifier')
    bounds = cls.sub('bounds_deg')
    b = tuple(bounds.number(k) for k in ('tilted', 'on_side', 'upside_down'))
    if not 0 < b[0] < b[1] < b[2] < 180:
        raise GurdyError('%s: expected 0 < tilted < on_side < upside_down < 180, got %r'
                         % (bounds.where, b))
    hyst = cls.number('hysteresis_deg')
    if not 0 <= hyst < min(b[0], b[1] - b[0], b[2] - b[1], 180 - b[2]) / 2:
        raise GurdyError('%s.hysteresis_deg: must be >= 0 and less than half the narrowest '
                         'band, got %r' % (cls.where, hyst))
    hold = cls.number('hold_time')
    if hold < 0:
        raise GurdyError('%s.hold_time: must be >= 0, got %r' % (cls.where, hold))
    rec = top.sub('recovery')
    fallen = tuple(str(s) for s in rec.list('fallen_states'))
    for s in fallen:
        if s not in STATES[1:]:
            raise GurdyError('%s.fallen_states: %r is not one of %s' % (rec.where, s, STATES[1:]))
    steps = []
    for i, entry in enumerate(rec.list('steps')):
        step = _Reader(entry, '%s.steps[%d]' % (rec.where, i))
        steps.append(RecoveryStep(str(step.get('name')), step.number('duration', positive=True),
                                  _leg_pose(step, 'odd'), _leg_pose(step, 'pushers')))
    attempts = rec.count('max_attempts')
    if attempts < 1:
        raise GurdyError('%s.max_attempts: must be >= 1' % rec.where)
    cooldown = rec.number('cooldown')
    if cooldown < 0:
        raise GurdyError('%s.cooldown: must be >= 0, got %r' % (rec.where, cooldown))
    odd_leg = str(rec.get('odd_leg', 'in_turn'))
    if odd_leg not in ODD_LEG_CHOICES:
        raise GurdyError('%s.odd_leg: %r is not one of %s' % (rec.where, odd_leg, ODD_LEG_CHOICES))
    return FallConfig(ClassifierConfig(b, hyst, hold),
                      RecoveryConfig(fallen, tuple(steps), attempts, cooldown, odd_leg), source)


def load_fall_config(path=FALL_YAML):
    return parse_fall_config(read_yaml(path), str(path))


# ------------------------------------------------------------------------------ classifier
def tilt_deg(q):
    """Tilt (deg) of the body's Z axis from the world's Z axis; q = (x, y, z, w), any norm > 0."""
    x, y, z, w = (number(v, 'orientation') for v in q)
    norm2 = x * x + y * y + z * z + w * w
    if norm2 < 1e-12:
        raise GurdyError('orientation quaternion has zero length')
    cos_tilt = 1 - 2 * (x * x + y * y) / norm2
    return math.degrees(math.acos(max(-1.0, min(1.0, cos_tilt))))


def band(tilt, bounds):
    """The state whose tilt band holds `tilt` (no hysteresis)."""
    for state, bound in zip(STATES, bounds):
        if tilt < bound:
            return state
    return STATES[-1]


class FallClassifier:
    """Orientation -> state with hysteresis and hold time; see the module docstring."""

    def __init__(self, config: ClassifierConfig):
        self.config = config
        self.state = None          # reported state (None until the first reading)
        self.tilt = None
        self._candidate = None
        self._since = None

    def raw_state(self, tilt):
        """The band of `tilt` seen from the current state: bounds next to the current state's
        band move outwards by the hysteresis."""
        if self.state is None:
            return band(tilt, self.config.bounds_deg)
        h, i = self.config.hysteresis_deg, STATES.index(self.state)
        bounds = [b + h if k >= i else b - h for k, b in enumerate(self.config.bounds_deg)]
        return band(tilt, bounds)

    def update(self, q, time):
        """Feed one orientation at sim `time` (s); returns the reported state."""
        self.tilt = tilt_deg(q)
        raw = self.raw_state(self.tilt)
        if self.state is None:
            self.state = raw
        if raw == self.state:
            self._candidate = None
        elif raw != self._candidate:
            self._candidate, self._since = raw, time
        if self._candidate is not None and time - self._since >= self.config.hold_time - 1e-9:
            self.state, self._candidate = self._candidate, None
        return self.state

    def reset(self):
        self.state = self._candidate = self._since = self.tilt = None


# ------------------------------------------------------------------------------ recovery
class RecoveryMachine:
    """The recovery routine's state machine; see the module docstring.

    phase: 'idle' | 'recovering' | 'cooldown'; `recovering` is True in 'recovering'. `legs` is
    the robot's leg map: attempt k leaves out (as the odd leg) the (k-1)-th leg after the first
    attempt's, in name order."""

    def __init__(self, config: RecoveryConfig, legs):
        self.config = config
        self.legs = legs
        self.phase = 'idle'
        self.attempt = 0           # attempts made in this recovery (1-based while recovering)
        self.step = 0
        self.first_odd = 0         # index (name order) of the first attempt's odd leg
        self._step_end = None
        self._cooldown_end = None
        self.log = []              # (time, event) for reports and tests

    @property
    def recovering(self):
        return self.phase == 'recovering'

    def odd_leg(self, attempt=None):
        names = self.legs.names
        k = (self.attempt if attempt is None else attempt) - 1
        return names[(self.first_odd + k) % len(names)]

    def leg_heights(self, orientation):
        """{leg: world z of its outward horizontal direction (base_link frame) in the body
        turned by `orientation` (x, y, z, w)}: the lowest leg is on the side the body leans to."""
        return {leg.name: sim_math.rotate(orientation, (math.cos(leg.direction),
                                                        math.sin(leg.direction), 0.0))[2]
                for leg in self.legs}

    def choose_first_odd(self, orientation):
        """The first attempt's odd leg, by config.odd_leg: 'in_turn' the first in name order,
        'lowest' / 'highest' the leg on the low / high side of the body (needs `orientation`)."""
        choice, names = self.config.odd_leg, self.legs.names
        if choice == 'in_turn' or orientation is None:
            return 0
        heights = self.leg_heights(orientation)
        pick = min if choice == 'lowest' else max
        return names.index(pick(names, key=lambda n: heights[n]))

    def targets(self, step_index, attempt=None) -> Dict[str, float]:
        """Joint targets of step `step_index` in attempt `attempt` (default: the current one)."""
        step = self.config.steps[step_index]
        odd = self.odd_leg(attempt)
        out = {}
        for leg in self.legs:
            out[leg.hip.name], out[leg.knee.name] = step.odd if leg.name == odd else step.pushers
            if leg.yaw is not None:         # each leg in its plane, as the steps assume
                out[leg.yaw.name] = leg.yaw.clamp(0.0)
        return out

    def _start_step(self, time, index):
        self.step = index
        self._step_end = time + self.config.steps[index].duration
        self.log.append((time, 'attempt %d step %s (odd leg %s)'
                         % (self.attempt, self.config.steps[index].name, self.odd_leg())))
        return self.targets(index)

    def update(self, time, state, orientation=None) -> Optional[Dict[str, float]]:
        """Advance to sim `time` with the classifier's `state` (and the body's orientation,
        which picks the first odd leg); the targets to command now, if any."""
        if state is not None and state not in STATES:
            raise GurdyError('unknown fall state %r' % state)
        fallen = state in self.config.fallen_states
        if self.phase == 'cooldown':
            if time < self._cooldown_end:
                return None
            self.phase = 'idle'
        if self.phase == 'idle':
            if not fallen:
                return None
            self.phase, self.attempt = 'recovering', 1
            self.first_odd = self.choose_first_odd(orientation)
            self.log.append((time, 'fallen (%s): recovering' % state))
            return self._start_step(time, 0)
        if time < self._step_end:
            return None
        if self.step + 1 < len(self.config.steps):
            return self._start_step(time, self.step + 1)
        # an attempt ended: done when back on the feet, else retry or give up for a while
        if state == 'upright':
            self.phase = 'idle'
            self.log.append((time, 'upright after %d attempt(s)' % self.attempt))
            return None
        if self.attempt >= self.config.max_attempts:
            self.phase, self._cooldown_end = 'cooldown', time + self.config.cooldown
            self.log.append((time, 'still %s after %d attempts: cooldown %.1f s'
                             % (state, self.attempt, self.config.cooldown)))
            return None
        self.attempt += 1
        return self._start_step(time, 0)
