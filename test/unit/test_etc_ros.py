"""The ROS etc folder of env.sh: roscore.xml with its command parameters captured once."""
import os
import subprocess
import xml.etree.ElementTree as ET

import pytest

from my_gurdy_description.errors import GurdyError
from my_gurdy_description.tools import etc_ros

from repo_paths import ROOT as REPO

ROSCORE = '''<launch>
  <group ns="/">
    <param name="rosversion" command="echo 1.15.15" />
    <param name="plain" value="x" />
    <node pkg="rosout" type="rosout" name="rosout" respawn="true"/>
  </group>
</launch>
'''


def _etc(tmp_path, text=ROSCORE):
    etc = tmp_path / 'etc'
    etc.mkdir()
    (etc / 'roscore.xml').write_text(text)
    (etc / 'python_logging.conf').write_text('[loggers]\n')
    return etc


def test_commands_become_text_files_with_their_exact_output(tmp_path):
    out = tmp_path / 'out'
    roscore = etc_ros.build(str(out), etc=str(_etc(tmp_path)))
    params = {p.get('name'): p for p in ET.parse(roscore).iter('param')}
    assert 'command' not in params['rosversion'].attrib
    with open(params['rosversion'].get('textfile'), 'rb') as f:
        assert f.read() == b'1.15.15\n'           # as roslaunch sets it from the command
    assert params['plain'].get('value') == 'x'
    assert [n.get('name') for n in ET.parse(roscore).iter('node')] == ['rosout']
    assert os.readlink(out / 'python_logging.conf') == str(tmp_path / 'etc' /
                                                           'python_logging.conf')
    etc_ros.build(str(out), etc=str(tmp_path / 'etc'))        # again: the same, no error


def test_a_failing_command_is_one_clear_error(tmp_path):
    etc = _etc(tmp_path, ROSCORE.replace('echo 1.15.15', 'false'))
    with pytest.raises(GurdyError, match=r"^roscore.xml: 'false' failed"):
        etc_ros.build(str(tmp_path / 'out'), etc=str(etc))


def test_env_sh_points_ros_etc_dir_at_the_built_folder():
    built = os.path.join(REPO, 'build', '.etc_ros', 'roscore.xml')
    if not os.path.exists(built):
        pytest.skip('make setup has not run in this checkout')
    out = subprocess.run(['bash', '-c', 'export ROS_ETC_DIR=/etc/ros; source %s/env.sh; '
                          'echo "$ROS_ETC_DIR"' % REPO], capture_output=True, text=True,
                         timeout=60)
    assert out.stdout.strip() == os.path.dirname(built)
