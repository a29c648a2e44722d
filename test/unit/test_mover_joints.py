"""Joint discovery for the mover: the URDF's limits joined with the controllers found in params."""
import math

import pytest

from mover_helpers import HIP, KNEE, control_params, gurdy_table, gurdy_urdf, joint_xml

from my_gurdy_description.errors import GurdyError
from my_gurdy_description.gait.joints import JointTable, discover_controllers

SIX = ['head_upperlegM1_joint', 'head_upperlegM2_joint', 'head_upperlegM3_joint',
       'upperlegM1_lowerlegM1_joint', 'upperlegM2_lowerlegM2_joint', 'upperlegM3_lowerlegM3_joint']


def test_discovery_from_urdf_and_the_repositorys_controller_config():
    table = gurdy_table()
    assert list(table.names) == SIX
    for joint in table.joints:
        assert joint.controller == joint.name + '_position_controller'
        assert (joint.lower, joint.upper) == (HIP if joint.name.startswith('head_') else KNEE)
    assert 'joint_state_controller' not in [j.controller for j in table.joints]


def test_discovery_follows_the_params_not_a_fixed_six():
    params = {'joint_state_controller': {'type': 'x', 'publish_rate': 50},
              'hip2': {'type': 'y', 'joint': 'head_upperlegM2_joint', 'pid': {'p': 1.0}},
              'knee2': {'type': 'y', 'joint': 'upperlegM2_lowerlegM2_joint'},
              'gains': {'p': 3.0}, 'robot_description': '<robot/>', 'rate': 5}
    assert discover_controllers(params) == {'head_upperlegM2_joint': 'hip2',
                                            'upperlegM2_lowerlegM2_joint': 'knee2'}
    table = JointTable.from_description(gurdy_urdf(), params)
    assert table.names == ('head_upperlegM2_joint', 'upperlegM2_lowerlegM2_joint')
    assert table['head_upperlegM2_joint'].controller == 'hip2'


def test_a_two_legged_robot_gets_four_joints():
    params = {k: v for k, v in control_params().items() if 'M3' not in k}
    table = JointTable.from_description(gurdy_urdf(legs=(1, 2)), params)
    assert len(table) == 4


def test_continuous_joint_has_no_limits():
    extra = '<link name="spin_link"/>' + joint_xml('spin_joint', 'head_link', 'spin_link', 'continuous', None)
    table = JointTable.from_description(gurdy_urdf(extra=extra), {'spin': {'joint': 'spin_joint'}})
    assert (table['spin_joint'].lower, table['spin_joint'].upper) == (-math.inf, math.inf)


@pytest.mark.parametrize('params, message', [
    ({}, 'no position controllers under /gurdy'),
    ({'joint_state_controller': {'publish_rate': 50}}, 'no position controllers under /gurdy'),
    (None, 'no controller parameters under /gurdy'),
    ({'a': {'joint': 'head_upperlegM1_joint'}, 'b': {'joint': 'head_upperlegM1_joint'}},
     'joint head_upperlegM1_joint has two controllers under /gurdy: a and b'),
    ({'a': {'joint': 3}}, 'controller a under /gurdy: joint must be a joint name'),
    ({'a': {'joint': 'no_such_joint'}}, 'controller a drives no_such_joint, which is not a movable joint'),
    ({'a': {'joint': 'lowerlegM1_footM1_joint'}}, 'drives lowerlegM1_footM1_joint, which is not a movable'),
])
def test_bad_controller_params_are_clear_errors(params, message):
    with pytest.raises(GurdyError) as err:
        JointTable.from_description(gurdy_urdf(), params, '/gurdy')
    assert message in str(err.value)


@pytest.mark.parametrize('urdf', ['', '<robot name="x"><link name="a"/>', '<nope/>'])
def test_bad_robot_description_is_a_clear_error(urdf):
    with pytest.raises(GurdyError, match='robot_description'):
        JointTable.from_description(urdf, control_params())


def test_validate_and_clamp():
    table = gurdy_table()
    table.validate({'head_upperlegM1_joint': -1.55, 'upperlegM1_lowerlegM1_joint': 1.5708})
    with pytest.raises(GurdyError, match=r'pose x: head_upperlegM1_joint = 0.2 is outside its limits \[-1.55, 0\]'):
        table.validate({'head_upperlegM1_joint': 0.2}, 'pose x')
    with pytest.raises(GurdyError, match='not a finite number'):
        table.validate({'head_upperlegM1_joint': float('nan')})
    with pytest.raises(GurdyError, match='unknown joint nope'):
        table.validate({'nope': 0.0})
    clamped, changed = table.clamp({'head_upperlegM1_joint': 0.5, 'upperlegM1_lowerlegM1_joint': -3.0,
                                    'upperlegM2_lowerlegM2_joint': 1.0})
    assert clamped == {'head_upperlegM1_joint': 0.0, 'upperlegM1_lowerlegM1_joint': -2.9,
                       'upperlegM2_lowerlegM2_joint': 1.0}
    assert changed == ('head_upperlegM1_joint', 'upperlegM1_lowerlegM1_joint')


def test_roles_come_from_the_leg_map():
    table = gurdy_table()
    assert table.roles() == {'upper': tuple(SIX[:3]), 'lower': tuple(SIX[3:])}
    assert table.legs.names == ('M1', 'M2', 'M3')


def test_a_robot_without_legs_has_no_roles():
    urdf = ('<robot name="arm"><link name="a"/><link name="b"/>'
            '<joint name="spin_joint" type="continuous"><parent link="a"/><child link="b"/>'
            '</joint></robot>')
    table = JointTable.from_description(urdf, {'spin': {'joint': 'spin_joint'}})
    assert table.roles() == {}
