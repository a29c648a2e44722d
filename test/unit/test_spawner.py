"""The spawner's command line and --config reading (no ROS master needed)."""
import pathlib

import pytest

from my_gurdy_description.control.spawner import controllers_in_config, parse_args
from my_gurdy_description.errors import GurdyError

CONFIG = pathlib.Path(__file__).resolve().parents[2] / 'config' / 'gurdy_control.yaml'


def test_upstream_options():
    a = parse_args(['--stopped', '--namespace', '/gurdy', '--timeout', '5', 'a', 'b'])
    assert (a.stopped, a.namespace, a.timeout, a.controllers) == (True, '/gurdy', 5.0, ['a', 'b'])
    a = parse_args(['x'])
    assert (a.stopped, a.timeout, a.wait_for, a.no_timeout) == (False, 30.0, None, False)
    assert parse_args(['--shutdown-timeout', '3', 'x']).shutdown_timeout == '3'


def test_controllers_required_unless_config(capsys):
    with pytest.raises(SystemExit) as exc:
        parse_args([])
    assert exc.value.code == 2
    assert 'the following arguments are required: controller' in capsys.readouterr().err
    assert parse_args(['--config', 'f.yaml']).controllers == []


def test_config_section_for_the_namespace():
    names = controllers_in_config(str(CONFIG), '/gurdy')
    assert names[0] == 'joint_state_controller'
    assert len(names) == 7 and 'upperlegM3_lowerlegM3_joint_position_controller' in names


def test_config_top_level_and_errors(tmp_path):
    flat = tmp_path / 'flat.yaml'
    flat.write_text('a: {type: t}\nb: {type: t}\nnot_a_controller: 3\n')
    assert controllers_in_config(str(flat), '/robot') == ['a', 'b']
    with pytest.raises(GurdyError, match='^no controllers .* for namespace /gurdy in'):
        controllers_in_config(_empty(tmp_path), '/gurdy')
    with pytest.raises(GurdyError, match='^cannot read controller configuration /nope.yaml'):
        controllers_in_config('/nope.yaml', '/gurdy')


def _empty(tmp_path):
    path = tmp_path / 'empty.yaml'
    path.write_text('gurdy: {}\n')
    return str(path)
