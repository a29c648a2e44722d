"""The `xacro` command: ROS 1's $(find) inside xacro files and one-line errors (real xacro)."""
import os
import re
import shutil
import subprocess
import sys

import pytest

from my_gurdy_description.description.xacro_cli import one_line

import repo_paths

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
FIXTURES = os.path.join(ROOT, 'test', 'fixtures')
TOP = os.path.join(ROOT, 'urdf', 'gurdy.urdf.xacro')
MODULE = [sys.executable, '-m', 'my_gurdy_description.description.xacro_cli']


def xacro(*args, cwd=None, command=None):
    return subprocess.run((command or MODULE) + list(args), capture_output=True, text=True,
                          cwd=cwd, timeout=120)


def body(urdf_text):
    """The URDF without comments (xacro's banner and the top level's comment name the file)."""
    text = re.sub(r'<!--.*?-->', '', urdf_text, flags=re.S)
    return [l for l in text.splitlines() if l.strip()]


def reference():
    with open(os.path.join(ROOT, 'urdf', 'gurdy.urdf')) as f:
        return body(f.read())


def assert_one_line_error(proc, *words):
    repo_paths.assert_one_line_error(proc, 2, 'xacro: error: ', *words)


def test_a_users_own_top_level_elsewhere_includes_the_package_macros(tmp_path):
    mine = tmp_path / 'my_robot.urdf.xacro'
    mine.write_text('<?xml version="1.0"?>\n<robot name="gurdy" '
                    'xmlns:xacro="http://www.ros.org/wiki/xacro">\n'
                    '  <xacro:include filename="$(find my_gurdy_description)/urdf/inc/gurdy.xacro"/>\n'
                    '  <xacro:gurdy gazebo="true" meshes="true" yaw_joints="false" '
                    'camera_arm="false" prismatic_feet="false" jump="false"/>\n</robot>\n')
    proc = xacro(str(mine), cwd=str(tmp_path))
    assert proc.returncode == 0, proc.stderr
    assert body(proc.stdout) == reference()


def test_a_copy_of_the_top_level_elsewhere_expands_as_the_original(tmp_path):
    copy = tmp_path / 'gurdy.urdf.xacro'
    shutil.copy(TOP, copy)
    elsewhere = xacro('gurdy.urdf.xacro', cwd=str(tmp_path))
    original = xacro('gurdy.urdf.xacro', cwd=os.path.dirname(TOP))
    assert elsewhere.returncode == 0, elsewhere.stderr
    assert elsewhere.stdout == original.stdout


@pytest.mark.parametrize('name, words', [
    ('bad_syntax.xacro', ['XML parsing error: mismatched tag: line 5, column 2',
                          'bad_syntax.xacro']),
    ('bad_macro.xacro', ['unknown macro name: xacro:no_such_leg', 'bad_macro.xacro, line 5']),
    ('missing.xacro', ['No such file or directory: ', 'missing.xacro']),
])
def test_fixtures_fail_in_one_line(name, words):
    assert_one_line_error(xacro(os.path.join(FIXTURES, name)), *words)


@pytest.mark.parametrize('text, words', [
    ('<xacro:include filename="$(find no_such_pkg)/urdf/x.xacro"/>',
     ["$(find no_such_pkg): package 'no_such_pkg' not found", 'e.xacro, line 3']),
    ('<link name="a"><visual><geometry><box size="${width} 1 1"/></geometry></visual></link>',
     ["name 'width' is not defined", 'e.xacro, line 3']),
    ('<xacro:include filename="inc/missing.xacro"/>',
     ['No such file or directory: ./inc/missing.xacro', 'e.xacro, line 3']),
    ('<xacro:property name="g" value="${xacro.load_yaml(\'nope.yaml\')}"/>\n'
     '  <link name="${g[\'a\']}"/>',
     ["No such file or directory: 'nope.yaml'", 'e.xacro, line 3']),
    ('<xacro:macro name="leg" params="n">\n    <link name="leg${n}_${m}"/>\n'
     '  </xacro:macro>\n  <xacro:leg n="1"/>',
     ["name 'm' is not defined", 'e.xacro, line 4', 'in macro leg']),
])
def test_errors_name_what_is_wrong_and_where(tmp_path, text, words):
    (tmp_path / 'e.xacro').write_text(
        '<?xml version="1.0"?>\n<robot name="e" xmlns:xacro="http://www.ros.org/wiki/xacro">\n'
        '  %s\n</robot>\n' % text)
    assert_one_line_error(xacro('e.xacro', cwd=str(tmp_path)), *words)


def test_the_xacro_command_on_path_is_this_one(tmp_path):
    command = shutil.which('xacro')
    assert command and os.path.dirname(command) == os.path.dirname(sys.executable), command
    assert_one_line_error(xacro(str(tmp_path / 'nope.urdf.xacro'), command=[command]),
                          'No such file or directory')
    ok = xacro(TOP, 'yaw_joints:=true', command=[command], cwd=str(tmp_path))
    assert ok.returncode == 0 and 'head_upperlegM1_yaw_joint' in ok.stdout


def test_the_xacro_package_runs_this_xacro(tmp_path):
    # `$(find xacro)/xacro FILE` (roslaunch finds the package's installed script) and
    # `rosrun xacro xacro FILE` give what `xacro FILE` gives, one-line errors included
    from roslaunch.substitution_args import resolve_args
    found = resolve_args('$(find xacro)/xacro')
    assert os.access(found, os.X_OK), found
    plain = xacro(TOP, 'meshes:=false', cwd=str(tmp_path))
    for command in ([found], ['rosrun', 'xacro', 'xacro']):
        out = xacro(TOP, 'meshes:=false', command=command, cwd=str(tmp_path))
        assert out.returncode == 0 and body(out.stdout) == body(plain.stdout), out.stderr
    assert_one_line_error(xacro('nope.xacro', command=[found], cwd=str(tmp_path)),
                          'No such file or directory')


def test_one_line_joins_message_and_location():
    assert one_line('error: boom\nwhen instantiating macro: leg (a.xacro)\nin file: a.xacro\n'
                    'included from: top.xacro\n') == \
        'boom (a.xacro, included from top.xacro, in macro leg)'
    assert one_line('') == 'xacro failed'
