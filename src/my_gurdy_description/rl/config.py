"""The environment's configuration: config/rl/walk.yaml (or a mapping of the same shape), checked.

`load_env_config(source=None, **overrides)` -> a plain dict (JSON-able: a policy file keeps it):
source None = the package's file, a path, or a mapping; overrides replace top-level keys
(`randomisation={'enabled': False}` merges into that section). GurdyError names the bad key.
"""
import copy
import math

from ..errors import GurdyError
from ..gait.config import read_yaml
from ..resources import resource

WALK_YAML = resource('config', 'rl', 'walk.yaml')
VARIANTS = ('base', 'yaw_joints')
AXES = ('vx', 'vy', 'wz')
RANDOMISED = ('friction', 'mass', 'motor_strength', 'latency')
REWARD_TERMS = ('tracking', 'velocity_scale', 'velocity_window', 'yaw_tracking', 'yaw_rate_scale',
                'heading', 'action_rate', 'tilt', 'fall')
OPTIONAL_REWARD = {'velocity_window': 0.0, 'heading': 0.0}   # absent: the velocity of one step, no term


def _number(value, where, positive=False):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) \
            or value < 0 or (positive and value == 0):
        raise GurdyError('%s: expected a number %s 0, got %r' % (where, '>' if positive else '>=',
                                                                  value))
    return float(value)


def _range(value, where, signed=False):
    if not isinstance(value, (list, tuple)) or len(value) != 2:
        raise GurdyError('%s: expected [low, high], got %r' % (where, value))
    lo, hi = value
    for v in value:
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise GurdyError('%s: expected [low, high] numbers, got %r' % (where, value))
    if lo > hi or (not signed and lo < 0):
        raise GurdyError('%s: expected %slow <= high, got %r'
                         % (where, '' if signed else '0 <= ', value))
    return [float(lo), float(hi)]


def _directions(spec, where):
    """{directions: [[vx, vy, wz], ...], speed: [low, high]}: a command is one direction, drawn
    uniformly, times a speed drawn uniformly (the planar part a unit vector, or wz alone)."""
    directions = spec.get('directions')
    if not isinstance(directions, list) or not directions:
        raise GurdyError('%s.directions: expected a list of [vx, vy, wz]' % where)
    out = []
    for d in directions:
        if not isinstance(d, (list, tuple)) or len(d) != 3:
            raise GurdyError('%s.directions: expected [vx, vy, wz], got %r' % (where, d))
        out.append([_number(abs(v), '%s.directions' % where) * (1 if v >= 0 else -1) for v in d])
        if not any(out[-1]):
            raise GurdyError('%s.directions: a direction is all zero' % where)
    return {'directions': out, 'speed': _range(spec.get('speed'), '%s.speed' % where)}


def command_bounds(config, variant):
    """{'vx': (low, high), 'vy': ..., 'wz': ...}: the commands the env draws for `variant` in a
    checked config, per axis (either form of the command section), 0 always included."""
    spec = config['command'][variant]
    if 'directions' not in spec:
        return {axis: (min(0.0, spec[axis][0]), max(0.0, spec[axis][1])) for axis in AXES}
    lo, hi = spec['speed']
    values = [[0.0] for _ in AXES]
    for d in spec['directions']:
        for k, v in enumerate(d):
            values[k] += [v * lo, v * hi]
    return {axis: (min(v), max(v)) for axis, v in zip(AXES, values)}


def check_env_config(data, source='<dict>'):
    """The checked, normalised copy of a configuration mapping."""
    if not isinstance(data, dict):
        raise GurdyError('%s: expected a mapping, got %r' % (source, data))
    out = copy.deepcopy(data)
    for key in ('policy_rate', 'episode_seconds', 'action_scale'):
        out[key] = _number(data.get(key), '%s: %s' % (source, key), positive=True)
    for key in ('settle_seconds', 'gait_clock_hz', 'command_seconds'):
        out[key] = _number(data.get(key, 0.0), '%s: %s' % (source, key))
    out['imu_noise_seed'] = int(data.get('imu_noise_seed', 0))
    command = data.get('command')
    if not isinstance(command, dict):
        raise GurdyError('%s: command: expected a mapping of variants' % source)
    for variant in VARIANTS:
        ranges = command.get(variant)
        where = '%s: command.%s' % (source, variant)
        if isinstance(ranges, dict) and 'directions' in ranges:
            out['command'][variant] = _directions(ranges, where)
            continue
        if not isinstance(ranges, dict):
            raise GurdyError('%s: expected {vx, vy, wz} ranges or {directions, speed}' % where)
        out['command'][variant] = {axis: _range(ranges.get(axis), '%s.%s' % (where, axis),
                                                signed=True)
                                   for axis in AXES}
    reward = data.get('reward') or {}
    out['reward'] = {k: _number(reward.get(k, OPTIONAL_REWARD.get(k)), '%s: reward.%s' % (source, k),
                                positive=k.endswith('_scale')) for k in REWARD_TERMS}
    observation = data.get('observation') or {}
    scale = observation.get('command_scale', [1.0, 1.0, 1.0])
    if not isinstance(scale, (list, tuple)) or len(scale) != 3:
        raise GurdyError('%s: observation.command_scale: expected [vx, vy, wz], got %r'
                         % (source, scale))
    out['observation'] = {
        'command_scale': [_number(v, '%s: observation.command_scale' % source, positive=True)
                          for v in scale],
        'clock_command': bool(observation.get('clock_command', False)),
        'bias': bool(observation.get('bias', False)),
        'command_parts': bool(observation.get('command_parts', False)),
        'heading_parts': bool(observation.get('heading_parts', False)),
        'heading_gain': _number(observation.get('heading_gain', 0.0),
                                '%s: observation.heading_gain' % source),
        'heading_limit': _number(observation.get('heading_limit', 1.0),
                                 '%s: observation.heading_limit' % source, positive=True)}
    if out['observation']['heading_gain'] < 0:
        raise GurdyError('%s: observation.heading_gain must be >= 0' % source)
    rand = data.get('randomisation') or {}
    out['randomisation'] = {'enabled': bool(rand.get('enabled', False))}
    for key in RANDOMISED:
        out['randomisation'][key] = _range(rand.get(key), '%s: randomisation.%s' % (source, key))
    for key in ('friction', 'mass', 'motor_strength'):
        if out['randomisation'][key][0] <= 0:
            raise GurdyError('%s: randomisation.%s: factors must be > 0' % (source, key))
    return out


def load_env_config(source=None, **overrides):
    """See the module docstring."""
    if source is None or isinstance(source, str) or hasattr(source, '__fspath__'):
        path = WALK_YAML if source is None else source
        data, where = read_yaml(path), str(path)
    else:
        data, where = copy.deepcopy(source), '<dict>'
    for key, value in overrides.items():
        if isinstance(value, dict) and isinstance(data.get(key), dict):
            data[key] = dict(data[key], **value)
        else:
            data[key] = value
    return check_env_config(data, where)
