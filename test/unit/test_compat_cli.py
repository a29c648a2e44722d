"""The command lines of the gazebo_ros and controller_manager stand-ins, where they need no
roscore: usage texts, exit codes, option parsing."""
import pytest

from my_gurdy_description.control import cm_cli
from my_gurdy_description.errors import GurdyError
from my_gurdy_description.gazebo import gzserver


def test_controller_manager_without_a_verb_prints_usage_and_exits_0(capsys):
    assert cm_cli.main(['controller_manager']) == 0
    assert capsys.readouterr().out.startswith('Commands:\n    load <name>')


def test_controller_manager_unknown_verb_prints_usage_and_exits_1(capsys):
    assert cm_cli.main(['controller_manager', 'frobnicate', 'x']) == 1
    assert 'reload-libraries' in capsys.readouterr().out


@pytest.mark.parametrize('word, verb', [('lc', 'list'), ('lt', 'list-types'), ('sp', 'spawn'),
                                        ('kl', 'kill'), ('load', 'load'), ('stop', 'stop'),
                                        ('reload-libraries', 'reload-libraries'), ('nope', None)])
def test_controller_manager_verbs_and_aliases(word, verb):
    assert cm_cli.verb_of(word) == verb


@pytest.mark.parametrize('argv', [['unspawner'], ['unspawner', '-h'], ['unspawner', '--help']])
def test_unspawner_without_names_prints_help_and_exits_1(argv, capsys):
    assert cm_cli.unspawner_main(argv) == 1
    assert 'Stops a set of controllers until killed.' in capsys.readouterr().out


def test_gzserver_command_line_as_empty_world_launch_builds_it():
    a = gzserver.parse_args('-u --verbose -e ode /tmp/my.world'.split())
    assert (a.pause, a.verbose, a.physics, a.world) == (True, True, 'ode', '/tmp/my.world')
    a = gzserver.parse_args(['-e', 'ode', '-s', 'libgazebo_ros_api_plugin.so'])
    assert (a.pause, a.world, a.server_plugin) == (False, 'worlds/empty.world',
                                                   ['libgazebo_ros_api_plugin.so'])


def test_gzserver_rejects_unknown_options_in_one_line():
    with pytest.raises(GurdyError, match='unrecognized arguments: --frobnicate'):
        gzserver.parse_args(['--frobnicate'])
    assert gzserver.main(argv=['gzserver', '--frobnicate']) == 1
