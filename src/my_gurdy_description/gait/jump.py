"""Jumping, ROS-free (time injected): config/gait/jump.yaml.

JumpSequence: the phases of one jump (crouch, extend fast, tuck in the air, land), each a set of
hip / knee targets for every leg held for its duration, then `rest` s standing; `at(time)` gives
(jump index, phase name, joint targets) at a time since the start of the first jump.
"""
from dataclasses import dataclass
from typing import Dict, Tuple

from my_gurdy_description.errors import GurdyError
from my_gurdy_description.gait.config import CONFIG_DIR, _Reader, read_yaml

JUMP_YAML = CONFIG_DIR / 'jump.yaml'
REST = 'rest'


@dataclass(frozen=True)
class JumpPhase:
    name: str
    duration: float
    upper: float
    lower: float


@dataclass(frozen=True)
class JumpConfig:
    phases: Tuple[JumpPhase, ...]
    rest: float
    source: str = '<dict>'

    def jump_duration(self):
        return sum(p.duration for p in self.phases)

    def cycle(self):
        return self.jump_duration() + self.rest


def parse_jump_config(data, source='<dict>'):
    top = _Reader(data, source)
    phases = []
    for k, item in enumerate(top.list('phases')):
        ph = _Reader(item, '%s.phases[%d]' % (source, k))
        name = str(ph.get('name'))
        if name == REST:
            raise GurdyError('%s.phases[%d]: %r is reserved' % (source, k, REST))
        phases.append(JumpPhase(name, ph.number('duration', positive=True),
                                ph.number('upper'), ph.number('lower')))
    if len(phases) < 2:
        raise GurdyError('%s.phases: expected at least two phases (crouch, extend)' % source)
    rest = top.number('rest')
    if rest < 0:
        raise GurdyError('%s.rest: must be >= 0, got %r' % (source, rest))
    return JumpConfig(tuple(phases), rest, source)


def load_jump_config(path=JUMP_YAML):
    return parse_jump_config(read_yaml(path), str(path))


class JumpSequence:
    """Joint targets of repeated jumps at a time since the first jump's start; every leg of the
    leg map (gait/legs.py) gets the phase's hip (`upper`) and knee (`lower`) targets."""

    def __init__(self, config: JumpConfig, legs):
        self.config = config
        self.legs = legs

    def joints(self):
        return self.legs.joints('upper', 'lower')

    def pose(self, upper, lower) -> Dict[str, float]:
        out = {}
        for leg in self.legs:
            out[leg.hip.name] = upper
            out[leg.knee.name] = lower
        return out

    def phase_start(self, name):
        """s from a jump's start to the start of its phase `name`."""
        t = 0.0
        for p in self.config.phases:
            if p.name == name:
                return t
            t += p.duration
        raise GurdyError('no jump phase %r in %s' % (name, self.config.source))

    def at(self, time):
        """(jump index, phase name, targets) at `time` s (>= 0) after the first jump's start;
        during `rest` the targets are the last phase's."""
        if time < 0:
            raise GurdyError('jump time must be >= 0, got %r' % time)
        c = self.config
        index, t = divmod(time, c.cycle())
        for p in c.phases:
            if t < p.duration:
                return int(index), p.name, self.pose(p.upper, p.lower)
            t -= p.duration
        last = c.phases[-1]
        return int(index), REST, self.pose(last.upper, last.lower)
