"""The controller manager's type table: every type by name, the behaviour controllers imported
only when looked up."""
import subprocess
import sys

from my_gurdy_description.control.controllers import CONTROLLER_TYPES
from my_gurdy_description.control.types import ALL_TYPES, BEHAVIOUR_MODULES


def test_every_type_is_found_under_its_own_name():
    assert set(ALL_TYPES) == set(CONTROLLER_TYPES) | set(BEHAVIOUR_MODULES)
    assert len(ALL_TYPES) == len(CONTROLLER_TYPES) + 4
    for name in ALL_TYPES:
        assert ALL_TYPES[name].TYPE == name
    assert ALL_TYPES.get('nobody/NoController') is None


def test_the_server_starts_without_the_behaviour_controllers_modules():
    code = ('import sys; import my_gurdy_description.gazebo.server; '
            'print(sorted(m for m in sys.modules if m.endswith(("walk_controller", '
            '"jump_controller", "policy_controller", ".legged", ".gait.walk"))))')
    out = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True,
                         timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == '[]'
