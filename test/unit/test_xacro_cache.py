"""description/xacro_cache.py: the same output as xacro, kept while what xacro read is unchanged."""
import os
import subprocess
import sys

import pytest

from my_gurdy_description.description import xacro_cache, xacro_cli

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))


@pytest.fixture
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv('ROS_HOME', str(tmp_path / 'ros_home'))
    return tmp_path / 'ros_home' / 'xacro_cache'


@pytest.fixture
def tree(tmp_path):
    """A top-level xacro that includes a file and loads a YAML file."""
    (tmp_path / 'inc').mkdir()
    (tmp_path / 'top.xacro').write_text(
        '<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">\n'
        '  <xacro:arg name="long" default="false"/>\n'
        '  <xacro:include filename="inc/leg.xacro"/>\n'
        '  <xacro:leg name="a" length="${xacro.load_yaml(\'inc/sizes.yaml\')[\'a\']}"/>\n'
        '  <xacro:if value="$(arg long)"><link name="tail"/></xacro:if>\n'
        '</robot>\n')
    (tmp_path / 'inc' / 'leg.xacro').write_text(
        '<robot xmlns:xacro="http://www.ros.org/wiki/xacro">\n'
        '  <xacro:macro name="leg" params="name length">\n'
        '    <link name="${name}"><visual><geometry><box size="${length} 1 1"/></geometry>'
        '</visual></link>\n'
        '  </xacro:macro>\n</robot>\n')
    (tmp_path / 'inc' / 'sizes.yaml').write_text('a: 0.25\n')
    return tmp_path


UNCACHED = ('import sys; from my_gurdy_description.description import xacro_cli; '
            'code, out, err = xacro_cli.run(sys.argv[1:]); sys.stdout.write(out); '
            'sys.stderr.write(err); sys.exit(code)')


def xacro(*argv, cwd=None):
    """xacro as the venv's command runs it, without the cache."""
    return subprocess.run([sys.executable, '-c', UNCACHED] + list(argv), capture_output=True,
                          text=True, cwd=cwd)


def no_xacro(_argv):
    raise AssertionError('xacro ran although nothing changed')


def expand(argv):
    return xacro_cache.expand(argv, xacro_cli.run)


def test_same_output_as_xacro_then_from_the_cache(cache):
    model = os.path.join(ROOT, 'urdf', 'gurdy.urdf.xacro')
    want = xacro(model, 'yaw_joints:=true', 'meshes:=false')
    assert want.returncode == 0 and '<robot' in want.stdout
    assert expand([model, 'yaw_joints:=true', 'meshes:=false']) == (0, want.stdout, want.stderr)
    assert len(os.listdir(cache)) == 1
    assert xacro_cache.expand([model, 'yaw_joints:=true', 'meshes:=false'], no_xacro) == \
        (0, want.stdout, want.stderr)
    assert expand([model, 'yaw_joints:=false', 'meshes:=false'])[1] == \
        xacro(model, 'yaw_joints:=false', 'meshes:=false').stdout     # other args: another entry
    assert len(os.listdir(cache)) == 2


def test_a_changed_include_or_yaml_file_runs_xacro_again(cache, tree):
    model = str(tree / 'top.xacro')
    first = expand([model])[1]
    assert 'size="0.25 1 1"' in first and first == xacro(model).stdout
    (tree / 'inc' / 'sizes.yaml').write_text('a: 0.5\n')               # a loaded YAML file
    second = expand([model])[1]
    assert 'size="0.5 1 1"' in second and second == xacro(model).stdout
    leg = tree / 'inc' / 'leg.xacro'                                    # an included file
    leg.write_text(leg.read_text().replace('<visual>', '<collision><geometry><sphere radius="1"/>'
                                                       '</geometry></collision><visual>'))
    third = expand([model])[1]
    assert 'sphere' in third and third == xacro(model).stdout
    assert 'tail' in expand([model, 'long:=true'])[1]
    assert xacro_cache.expand([model], no_xacro)[1] == third            # nothing changed since


def test_an_environment_variable_it_read_is_part_of_the_key(cache, tmp_path, monkeypatch):
    model = tmp_path / 'env.xacro'
    model.write_text('<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">'
                     '<link name="$(optenv GURDY_TEST_LINK base)"/></robot>\n')
    monkeypatch.delenv('GURDY_TEST_LINK', raising=False)
    assert 'name="base"' in expand([str(model)])[1]
    monkeypatch.setenv('GURDY_TEST_LINK', 'other')
    assert 'name="other"' in expand([str(model)])[1]


def test_errors_and_options_go_to_xacro_uncached(cache, tmp_path):
    broken = tmp_path / 'broken.xacro'
    broken.write_text('<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">'
                      '<xacro:nope/></robot>\n')
    code, out, err = expand([str(broken)])
    want = xacro(str(broken))
    assert (code, out) == (want.returncode, want.stdout) and code != 0 and err == want.stderr
    assert not cache.exists() or not os.listdir(cache)
    missing = expand([str(tmp_path / 'missing.xacro')])
    assert missing[0] != 0 and 'missing.xacro' in missing[2]
    model = os.path.join(ROOT, 'urdf', 'gurdy.urdf.xacro')
    out_file = tmp_path / 'out.urdf'
    assert expand([model, '-o', str(out_file)])[0] == 0
    assert out_file.read_text() == xacro(model).stdout
    assert not cache.exists() or not os.listdir(cache)


def test_the_xacro_command_prints_what_xacro_prints(cache):
    model = os.path.join(ROOT, 'urdf', 'gurdy.urdf.xacro')
    for _ in range(2):                                   # a miss, then a hit
        run = subprocess.run(['xacro', model, 'prismatic_feet:=true'], capture_output=True,
                             text=True)
        assert run.returncode == 0 and run.stdout == xacro(model, 'prismatic_feet:=true').stdout
    assert len(os.listdir(cache)) == 1
