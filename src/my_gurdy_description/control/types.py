"""Every controller type the controller manager loads by name: ros_controllers' joint controllers
(control/controllers.py) and Gurdy's behaviour controllers (walking, learned walking, jumping,
fall recovery).

The behaviour controllers' modules (with the gait code behind them, ~10 ms of imports) are
imported when one of them is first looked up: a simulation server that never loads one starts
without them (`python3 -X importtime -c "import my_gurdy_description.gazebo.server"`)."""
import importlib
from collections.abc import Mapping

from .controllers import CONTROLLER_TYPES

# type name -> (module of this package, class name)
BEHAVIOUR_MODULES = {
    'my_gurdy_description/WalkController': ('walk_controller', 'WalkController'),
    'my_gurdy_description/JumpController': ('jump_controller', 'JumpController'),
    'my_gurdy_description/PolicyController': ('policy_controller', 'PolicyController'),
    'my_gurdy_description/FallRecoveryController': ('legged', 'FallRecoveryController'),
}


class _Types(Mapping):
    """type name -> controller class, the behaviour controllers imported on first use."""

    def __init__(self):
        self._classes = dict(CONTROLLER_TYPES)

    def __getitem__(self, name):
        cls = self._classes.get(name)
        if cls is None:
            module, attr = BEHAVIOUR_MODULES[name]
            cls = getattr(importlib.import_module('.' + module, __package__), attr)
            self._classes[name] = cls
        return cls

    def __iter__(self):
        return iter(sorted(set(CONTROLLER_TYPES) | set(BEHAVIOUR_MODULES)))

    def __len__(self):
        return len(set(CONTROLLER_TYPES) | set(BEHAVIOUR_MODULES))


ALL_TYPES = _Types()
