"""The URDF tools as a user runs them (the Makefile's commands): generate, --check, graph, the reader.

Bad input must give exactly one `error: ...` line on stderr and exit 1, never a traceback, and must
never replace an existing output file.
"""
import os
import shutil
import subprocess
import sys

import pytest

from my_gurdy_description.description.urdf_model import load_urdf, parse_urdf
from my_gurdy_description.errors import GurdyError

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))
FIXTURES = os.path.join(ROOT, 'test', 'fixtures')
XACRO = os.path.join(ROOT, 'urdf', 'gurdy.urdf.xacro')
URDF = os.path.join(ROOT, 'urdf', 'gurdy.urdf')
GENERATE = [sys.executable, '-m', 'my_gurdy_description.description.generate']
GRAPH = [sys.executable, '-m', 'my_gurdy_description.tools.graph']


def run(cmd, env=None):
    return subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=120, env=env)


def assert_one_line_error(proc, *words):
    assert proc.returncode == 1, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith('error: '), proc.stderr
    assert 'Traceback' not in proc.stderr
    for word in words:
        assert word in lines[0]


def fixture(name):
    return os.path.join(FIXTURES, name)


def test_generate_writes_a_checked_urdf(tmp_path):
    out = tmp_path / 'gurdy.urdf'
    proc = run(GENERATE + [XACRO, str(out)])
    assert proc.returncode == 0, proc.stderr
    assert 'robot gurdy: 11 links, 10 joints (6 movable), 6 transmissions' in proc.stdout
    with open(URDF) as committed:
        assert out.read_text() == committed.read()  # same bytes wherever it is called from
    assert run(['check_urdf', str(out)]).returncode == 0


def test_generate_passes_args_to_xacro(tmp_path):
    out = tmp_path / 'basic.urdf'
    assert run(GENERATE + [XACRO, str(out), 'meshes:=false', 'gazebo:=false']).returncode == 0
    model = load_urdf(str(out))
    assert model.transmissions == () and model.gazebo == ()
    assert all(v.geometry.kind != 'mesh' for l in model.links.values() for v in l.visuals)


def test_check_accepts_the_committed_urdf_and_the_xacro():
    for path in (URDF, XACRO):
        proc = run(GENERATE + ['--check', path])
        assert proc.returncode == 0 and proc.stdout.startswith('ok: '), proc.stderr


@pytest.mark.parametrize('name, words', [
    ('bad_syntax.xacro', ['xacro failed', 'bad_syntax.xacro', 'mismatched tag']),
    ('bad_macro.xacro', ['xacro failed', 'unknown macro name: xacro:no_such_leg']),
    ('missing.xacro', ['no such xacro file']),
])
def test_broken_xacro_fails_cleanly_and_keeps_the_old_output(tmp_path, name, words):
    out = tmp_path / 'out.urdf'
    out.write_text('previous')
    assert_one_line_error(run(GENERATE + [fixture(name), str(out)]), *words)
    assert out.read_text() == 'previous'
    assert os.listdir(tmp_path) == ['out.urdf']  # no temporary left behind
    assert_one_line_error(run(GENERATE + ['--check', fixture(name)]), *words)


@pytest.mark.parametrize('name, words', [
    ('bad_tree.urdf', ['check_urdf rejected', 'bad_tree.urdf']),
    ('bad_limits.urdf', ['check_urdf rejected', 'does not specify limits']),
    ('bad_xml.urdf', ['check_urdf rejected', 'bad_xml.urdf']),
    ('missing.urdf', ['no such URDF file']),
])
def test_broken_urdf_fails_check_cleanly(name, words):
    assert_one_line_error(run(GENERATE + ['--check', fixture(name)]), *words)


def test_generate_rejects_a_xacro_whose_output_check_urdf_refuses(tmp_path):
    src = tmp_path / 'tree.xacro'
    with open(fixture('bad_tree.urdf')) as f:  # valid xacro (plain XML), broken robot
        src.write_text(f.read())
    out = tmp_path / 'tree.urdf'
    assert_one_line_error(run(GENERATE + [str(src), str(out)]), 'check_urdf rejected', 'tree.urdf')
    assert not out.exists()


@pytest.mark.parametrize('args, words', [
    ([], ['usage']),
    ([XACRO], ['usage']),
    ([XACRO, 'out.urdf', 'meshes=false'], ['usage']),
    (['--check', URDF, 'meshes:=false'], ['only apply to .xacro']),
    (['--bogus'], ['unrecognized arguments']),
    ([XACRO, '/no/such/dir/out.urdf'], ['output folder does not exist']),
])
def test_bad_command_lines(args, words):
    assert_one_line_error(run(GENERATE + args), *words)


def test_graph_makes_a_pdf(tmp_path):
    proc = run(GRAPH + [URDF, str(tmp_path / 'graph')])
    assert proc.returncode == 0, proc.stderr
    pdf = tmp_path / 'graph' / 'gurdy.pdf'
    data = pdf.read_bytes()
    assert data.startswith(b'%PDF-') and len(data) > 1000
    gv = (tmp_path / 'graph' / 'gurdy.gv').read_text()
    for name in ('base_link', 'head_upperlegM3_joint', 'footM2_link'):
        assert name in gv


def test_graph_without_dot_fails_clearly(tmp_path):
    bin_dir = tmp_path / 'bin'  # a PATH with the graph tool but no graphviz
    bin_dir.mkdir()
    tool = shutil.which('urdf_to_graphviz') or shutil.which('urdf_to_graphiz')
    os.symlink(tool, bin_dir / os.path.basename(tool))
    env = dict(os.environ, PATH=str(bin_dir))
    assert_one_line_error(run(GRAPH + [URDF, str(tmp_path / 'g')], env=env), '`dot` not found')


@pytest.mark.parametrize('args, words', [
    ([], ['usage']),
    ([fixture('bad_xml.urdf'), 'out'], ['not well-formed']),
    ([fixture('missing.urdf'), 'out'], ['cannot read']),
])
def test_graph_bad_input(tmp_path, args, words):
    args = [a if a != 'out' else str(tmp_path) for a in args]
    assert_one_line_error(run(GRAPH + args), *words)


# --- the reader ----------------------------------------------------------------------------------

@pytest.mark.parametrize('name, words', [
    ('bad_tree.urdf', ['unknown link head_link']),
    ('bad_limits.urdf', ['revolute joint needs <limit>']),
    ('bad_xml.urdf', ['not well-formed XML']),
])
def test_reader_rejects_bad_urdf(name, words):
    with pytest.raises(GurdyError) as err:
        load_urdf(fixture(name))
    assert name in str(err.value) and all(w in str(err.value) for w in words)


@pytest.mark.parametrize('xml, words', [
    ('<robt name="x"><link name="a"/></robt>', ['not <robot>']),
    ('<robot name="x"/>', ['no <link>']),
    ('<robot name="x"><link name="a"/><link name="a"/></robot>', ['two links named a']),
    ('<robot name="x"><link name="a"/><link name="b"/></robot>', ['one root link', 'found 2']),
    ('<robot name="x"><link name="a"><collision><geometry/></collision></link></robot>',
     ['exactly one of']),
    ('<robot name="x"><link name="a"><inertial><mass value="abc"/><inertia ixx="1" ixy="0" '
     'ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link></robot>', ['link a mass', 'not numbers']),
    ('<robot name="x"><link name="a"/><link name="b"/><joint name="j" type="hinge"><parent '
     'link="a"/><child link="b"/></joint></robot>', ["unknown type 'hinge'"]),
    ('<robot name="x"><link name="a"/><transmission name="t"><joint name="q"/></transmission>'
     '</robot>', ['drives unknown joint q']),
])
def test_reader_error_messages(xml, words):
    with pytest.raises(GurdyError) as err:
        parse_urdf(xml, 'snippet')
    message = str(err.value)
    assert message.startswith('snippet: ') and '\n' not in message
    assert all(w in message for w in words), message


def test_reader_defaults_and_queries():
    model = load_urdf(URDF)
    assert model.total_mass == pytest.approx(0.1)
    assert model.parent_joint('base_link') is None
    assert model.parent_joint('footM1_link').name == 'lowerlegM1_footM1_joint'
    assert [j.child for j in model.child_joints('head_link')] == \
        ['upperlegM1_link', 'upperlegM2_link', 'upperlegM3_link']
    assert model.movable_joints()[:2] == ['head_upperlegM1_joint', 'upperlegM1_lowerlegM1_joint']
    assert model.transmission_for('head_upperlegM2_joint').name == 'tran_head_upperlegM2_joint'
    assert model.transmission_for('base_head_joint') is None
    bare = parse_urdf('<robot name="x"><link name="a"/><link name="b"/><joint name="j" '
                      'type="continuous"><parent link="a"/><child link="b"/></joint></robot>')
    joint = bare.joints['j']
    assert joint.axis == (1.0, 0.0, 0.0) and joint.origin.xyz == (0, 0, 0) and joint.limit is None
