"""Gait parameters as data: config/gait/hop.yaml (init, hop, random, run) and poses.yaml.

Loading checks shapes and types (GurdyError with the file and key); limits are checked later,
against the robot's joint table (mover.MovePlanner).
"""
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Dict, Tuple

import yaml

from my_gurdy_description.errors import GurdyError
from my_gurdy_description.resources import resource

CONFIG_DIR = Path(resource('config', 'gait'))
HOP_YAML = CONFIG_DIR / 'hop.yaml'
POSES_YAML = CONFIG_DIR / 'poses.yaml'


@dataclass(frozen=True)
class Step:
    """A named set of targets written per role and/or joint: {key: rad}."""
    name: str
    targets: Dict[str, float]


@dataclass(frozen=True)
class HopConfig:
    basic_angle: float
    angle_change_range: Tuple[float, float]
    hops: int
    phases: Tuple[Dict[str, float], ...]


@dataclass(frozen=True)
class RunConfig:
    tolerance: float
    timeout: float
    check_rate: float
    resend_rate: float
    move_period: float = 0.0   # s; 0 = the next move starts as soon as this one arrived


@dataclass(frozen=True)
class GaitConfig:
    init: Tuple[Step, ...]
    hop: HopConfig
    random_moves: int
    run: RunConfig
    source: str = '<dict>'


def read_yaml(path):
    """The YAML document in `path` (a mapping), GurdyError if missing or malformed."""
    try:
        with open(path, encoding='utf-8') as f:
            data = yaml.safe_load(f)
    except OSError as exc:
        raise GurdyError('cannot read %s: %s' % (path, exc.strerror)) from None
    except yaml.YAMLError as exc:
        raise GurdyError('%s: not valid YAML: %s' % (path, str(exc).replace('\n', ' '))) from None
    if not isinstance(data, dict):
        raise GurdyError('%s: expected a mapping at the top level' % path)
    return data


def number(value, where):
    """`value` as a float, GurdyError unless it is a finite number (not a bool)."""
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise GurdyError('%s: expected a number, got %r' % (where, value))
    return float(value)


class _Reader:
    """Typed access to a YAML mapping, errors naming the file and the key path."""

    def __init__(self, data, where):
        self.data, self.where = data, where

    def get(self, key, default=None):
        """The value at key; a missing key is an error unless a default (not None) is given."""
        if not isinstance(self.data, dict):
            raise GurdyError('%s: expected a mapping' % self.where)
        if key not in self.data:
            if default is None:
                raise GurdyError('%s: missing key %s' % (self.where, key))
            return default
        return self.data[key]

    def sub(self, key):
        return _Reader(self.get(key, None), '%s.%s' % (self.where, key))

    def number(self, key, default=None, positive=False):
        value = number(self.get(key, default), '%s.%s' % (self.where, key))
        if positive and value <= 0:
            raise GurdyError('%s.%s: must be > 0, got %r' % (self.where, key, value))
        return value

    def count(self, key, default=None):
        value = self.get(key, default)
        if isinstance(value, bool) or not isinstance(value, int) or value < 0:
            raise GurdyError('%s.%s: expected a whole number >= 0, got %r' % (self.where, key, value))
        return value

    def list(self, key, default=None):
        value = self.get(key, default)
        if not isinstance(value, list) or not value:
            raise GurdyError('%s.%s: expected a non-empty list' % (self.where, key))
        return value


def targets_spec(value, where):
    """A {role or joint: finite number} mapping from YAML."""
    if not isinstance(value, dict) or not value:
        raise GurdyError('%s: expected a non-empty mapping of role or joint to angle' % where)
    return {str(key): number(angle, '%s.%s' % (where, key)) for key, angle in value.items()}


def parse_gait_config(data, source='<dict>'):
    top = _Reader(data, source)
    init = []
    for i, entry in enumerate(top.list('init')):
        step = _Reader(entry, '%s.init[%d]' % (source, i))
        name = step.get('name', None)
        init.append(Step(str(name), targets_spec(step.get('targets', None), '%s.targets' % step.where)))
    hop = top.sub('hop')
    where = hop.where + '.angle_change_range'
    c_range = tuple(number(v, where) for v in hop.list('angle_change_range'))
    if len(c_range) != 2 or c_range[0] > c_range[1]:
        raise GurdyError('%s: expected [low, high] with low <= high' % where)
    phases = tuple(targets_spec(p, '%s.phases[%d]' % (hop.where, i))
                   for i, p in enumerate(hop.list('phases')))
    run = top.sub('run')
    return GaitConfig(
        init=tuple(init),
        hop=HopConfig(hop.number('basic_angle'), c_range, hop.count('hops'), phases),
        random_moves=top.sub('random').count('moves'),
        run=RunConfig(run.number('tolerance', positive=True), run.number('timeout', positive=True),
                      run.number('check_rate', positive=True), run.number('resend_rate', positive=True),
                      run.number('move_period', 0.0)),
        source=source)


def load_gait_config(path=HOP_YAML):
    return parse_gait_config(read_yaml(path), str(path))


def parse_poses(data, source='<dict>') -> Dict[str, Dict[str, float]]:
    poses = data.get('poses') if isinstance(data, dict) else None
    if not isinstance(poses, dict) or not poses:
        raise GurdyError('%s: expected a non-empty mapping under poses' % source)
    return {str(name): targets_spec(spec, '%s.poses.%s' % (source, name)) for name, spec in poses.items()}


def load_poses(path=POSES_YAML):
    return parse_poses(read_yaml(path), str(path))
