"""Every combination of urdf/gurdy.urdf.xacro's boolean args builds and passes check_urdf.

The combinations come from the <xacro:arg> declarations themselves, so args added later (such as the
variants') are covered without editing this file.
"""
import itertools
import os
import xml.etree.ElementTree as ET

import pytest

from my_gurdy_description.description.generate import check, run_xacro
from my_gurdy_description.description.urdf_model import parse_urdf
from my_gurdy_description.errors import GurdyError

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))
XACRO = os.path.join(ROOT, 'urdf', 'gurdy.urdf.xacro')
XACRO_NS = '{http://www.ros.org/wiki/xacro}'


def boolean_args():
    """{name: default} of the top-level file's true/false args."""
    root = ET.parse(XACRO).getroot()
    return {a.get('name'): a.get('default') for a in root.iter(XACRO_NS + 'arg')
            if a.get('default') in ('true', 'false')}


ARGS = boolean_args()
COMBOS = [dict(zip(ARGS, values)) for values in itertools.product(('true', 'false'), repeat=len(ARGS))]


def combo_id(mappings):
    return ','.join('%s=%s' % kv for kv in mappings.items())


@pytest.fixture(scope='module')
def base():
    return parse_urdf(run_xacro(XACRO), 'default')


def test_the_base_args_exist():
    assert ARGS['gazebo'] == 'true' and ARGS['meshes'] == 'true'


def test_defaults_given_explicitly_change_nothing():
    assert run_xacro(XACRO, ARGS) == run_xacro(XACRO)


@pytest.mark.parametrize('mappings', COMBOS, ids=combo_id)
def test_combination_passes_check_urdf(mappings, base):
    model = check(XACRO, mappings)  # real xacro, real check_urdf, our reader
    assert set(base.links) <= set(model.links)
    assert set(base.joints) <= set(model.joints)
    for name, joint in base.joints.items():
        # the base tree stays: a variant may only insert links of its own (the yaw hubs) between
        assert model.joints[name].child == joint.child
        link = model.joints[name].parent
        while link != joint.parent:
            assert link not in base.links, (name, link)
            link = model.parent_joint(link).parent
    if mappings['gazebo'] == 'false':
        assert model.transmissions == () and model.gazebo == ()
    else:
        assert set(base.actuated_joints()) <= set(model.actuated_joints())
        assert len(model.plugins('libgazebo_ros_control.so')) == 1
        assert len(model.plugins('libgazebo_ros_imu.so')) == 1
    if mappings['meshes'] == 'false':
        for name, link in model.links.items():
            # each collision shape is drawn as it is (further visual-only shapes may follow)
            shown = [(v.geometry, v.origin) for v in link.visuals[:len(link.collisions)]]
            assert shown == [(c.geometry, c.origin) for c in link.collisions], name
            assert all(v.geometry.kind != 'mesh' for v in link.visuals), name


def test_gazebo_false_keeps_links_joints_inertials(base):
    bare = parse_urdf(run_xacro(XACRO, {'gazebo': 'false'}), 'gazebo:=false')
    assert bare.links == base.links and bare.joints == base.joints


@pytest.mark.parametrize('value, message', [
    ('yes', 'arg meshes must be true or false, not "yes"'),
    ('2', 'arg meshes must be true or false, not "2"'),
    ('', 'empty value for xacro arg meshes')])
def test_bad_arg_value_is_a_clear_error(value, message):
    with pytest.raises(GurdyError) as err:
        run_xacro(XACRO, {'meshes': value})
    assert '\n' not in str(err.value) and message in str(err.value)


def test_a_users_yaml_file_changes_the_robot_through_an_arg(tmp_path):
    with open(os.path.join(ROOT, 'config', 'gurdy', 'inertial.yaml')) as f:
        text = f.read()
    mine = tmp_path / 'my_inertial.yaml'
    mine.write_text(text.replace('  head_link: 0.01\n', '  head_link: 0.05\n', 1))
    model = parse_urdf(run_xacro(XACRO, {'inertial_params': str(mine)}), 'mine')
    base = parse_urdf(run_xacro(XACRO), 'default')
    assert model.links['head_link'].inertial.mass == 0.05
    assert base.links['head_link'].inertial.mass == 0.01
    assert model.links['upperlegM1_link'].inertial == base.links['upperlegM1_link'].inertial


def test_a_missing_yaml_file_is_one_line_naming_it():
    with pytest.raises(GurdyError) as err:
        run_xacro(XACRO, {'joints_params': '/nonexistent/joints.yaml'})
    assert '\n' not in str(err.value) and '/nonexistent/joints.yaml' in str(err.value)
