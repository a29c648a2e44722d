"""The simulator's physics defaults, read once from config/sim.yaml (the one place for them)."""
import copy
import functools

import yaml

from ..errors import GurdyError
from ..resources import resource

SIM_YAML = resource('config', 'sim.yaml')


@functools.lru_cache(maxsize=None)
def _load(path):
    try:
        with open(path) as f:
            data = yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as e:
        raise GurdyError('cannot read simulator config %s: %s' % (path, e)) from None
    if not isinstance(data, dict):
        raise GurdyError('simulator config %s: expected a mapping' % path)
    return data


def sim_params(path=SIM_YAML):
    """A fresh copy of config/sim.yaml as nested dicts (callers may modify it)."""
    return copy.deepcopy(_load(path))
