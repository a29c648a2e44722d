"""Every controller type the controller manager loads by name: ros_controllers' joint controllers
(control/controllers.py) and Gurdy's behaviour controllers (walking, jumping, fall recovery)."""
from .controllers import CONTROLLER_TYPES
from .jump_controller import JumpController
from .legged import FallRecoveryController
from .walk_controller import WalkController

BEHAVIOUR_TYPES = {c.TYPE: c for c in (WalkController, JumpController, FallRecoveryController)}
ALL_TYPES = dict(CONTROLLER_TYPES, **BEHAVIOUR_TYPES)
