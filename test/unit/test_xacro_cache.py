"""description/xacro_cache.py: the same output as xacro, kept while what xacro read is unchanged."""
import os
import shutil
import subprocess
import sys

import pytest

from my_gurdy_description.description import xacro_cache
from my_gurdy_description.description.generate import XACRO_CMD

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))


@pytest.fixture
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv('ROS_HOME', str(tmp_path / 'ros_home'))
    return tmp_path / 'ros_home' / 'xacro_cache'


@pytest.fixture
def tree(tmp_path):
    """A copy of urdf/ and config/gurdy/ (the xacro reads its YAML through relative paths)."""
    for part in ('urdf', os.path.join('config', 'gurdy')):
        shutil.copytree(os.path.join(ROOT, part), tmp_path / 'tree' / part)
    return tmp_path / 'tree'


def xacro(*argv, cwd=None):
    return subprocess.run(XACRO_CMD + list(argv), capture_output=True, text=True, cwd=cwd)


def no_xacro(_argv):
    raise AssertionError('xacro ran although nothing changed')


def test_same_output_as_xacro_then_from_the_cache(cache, tree, monkeypatch):
    model = str(tree / 'urdf' / 'gurdy.urdf.xacro')
    want = xacro(model, 'yaw_joints:=true', 'meshes:=false')
    assert want.returncode == 0
    assert xacro_cache.expand([model, 'yaw_joints:=true', 'meshes:=false']) == (0, want.stdout,
                                                                               want.stderr)
    assert len(os.listdir(cache)) == 1
    monkeypatch.setattr(xacro_cache, 'run_xacro', no_xacro)
    assert xacro_cache.expand([model, 'yaw_joints:=true', 'meshes:=false'])[1] == want.stdout


def test_a_changed_include_or_yaml_file_runs_xacro_again(cache, tree):
    model = str(tree / 'urdf' / 'gurdy.urdf.xacro')
    first = xacro_cache.expand([model])[1]
    joints = tree / 'config' / 'gurdy' / 'joints.yaml'
    joints.write_text(joints.read_text().replace('0.005', '0.007'))     # a YAML the xacro loads
    second = xacro_cache.expand([model])[1]
    assert second != first and second == xacro(model).stdout
    leg = tree / 'urdf' / 'inc' / 'leg.xacro'                           # an included file
    leg.write_text(leg.read_text().replace('<joint ', '<joint  ', 1))
    assert xacro_cache.expand([model])[1] == xacro(model).stdout
    assert xacro_cache.expand([model, 'camera_arm:=true'])[1] == xacro(model, 'camera_arm:=true').stdout


def test_an_environment_variable_it_read_is_part_of_the_key(cache, tmp_path, monkeypatch):
    model = tmp_path / 'env.xacro'
    model.write_text('<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">'
                     '<link name="$(optenv GURDY_TEST_LINK base)"/></robot>\n')
    monkeypatch.delenv('GURDY_TEST_LINK', raising=False)
    assert 'name="base"' in xacro_cache.expand([str(model)])[1]
    monkeypatch.setenv('GURDY_TEST_LINK', 'other')
    assert 'name="other"' in xacro_cache.expand([str(model)])[1]


def test_errors_and_options_go_to_xacro_uncached(cache, tmp_path):
    broken = tmp_path / 'broken.xacro'
    broken.write_text('<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">'
                      '<xacro:nope/></robot>\n')
    code, out, err = xacro_cache.expand([str(broken)])
    want = xacro(str(broken))
    assert (code, out) == (want.returncode, want.stdout) and code != 0 and err == want.stderr
    assert not cache.exists() or not os.listdir(cache)
    missing = xacro_cache.expand([str(tmp_path / 'missing.xacro')])
    assert missing[0] != 0 and 'missing.xacro' in missing[2]
    model = os.path.join(ROOT, 'urdf', 'gurdy.urdf.xacro')
    out_file = tmp_path / 'out.urdf'
    assert xacro_cache.expand([model, '-o', str(out_file)])[0] == 0
    assert out_file.read_text() == xacro(model).stdout
    assert not cache.exists() or not os.listdir(cache)


def test_the_command_line_prints_what_xacro_prints(cache):
    model = os.path.join(ROOT, 'urdf', 'gurdy.urdf.xacro')
    for _ in range(2):                                   # a miss, then a hit
        run = subprocess.run([sys.executable, '-m', 'my_gurdy_description.description.xacro_cache',
                              model, 'prismatic_feet:=true'], capture_output=True, text=True)
        assert run.returncode == 0 and run.stdout == xacro(model, 'prismatic_feet:=true').stdout
