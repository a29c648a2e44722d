"""urdf_loader: parsing errors, package:// resolution, tiny masses, joint table, temp file."""
import os

import pytest
from lxml import etree

from my_gurdy_description.errors import GurdyError
from my_gurdy_description.sim.params import sim_params
from my_gurdy_description.sim.urdf_loader import check_total_mass, prepare_for_pybullet, written

from repo_paths import COURSE_FIXTURE, FIXTURES, ROOT


def read(name):
    with open(os.path.join(FIXTURES, name)) as f:
        return f.read()


@pytest.fixture(scope='module')
def course():
    return prepare_for_pybullet(read('gurdy_course.urdf'))


def test_unparsable_text():
    with pytest.raises(GurdyError, match=r'^unparsable URDF: '):
        prepare_for_pybullet('<robot name="x"><link name="a"></robot>')


def test_not_a_robot():
    with pytest.raises(GurdyError, match=r'^unparsable URDF: root element is <sdf>'):
        prepare_for_pybullet('<sdf version="1.6"/>')


def test_joint_to_unknown_link():
    xml = ('<robot name="x"><link name="a"/><joint name="j" type="fixed"><parent link="a"/>'
           '<child link="b"/></joint></robot>')
    with pytest.raises(GurdyError, match='^unparsable URDF: joint j refers to unknown link b$'):
        prepare_for_pybullet(xml)


def test_unknown_package_is_a_clear_error():
    xml = read('gurdy_course.urdf').replace('package://my_gurdy_description/',
                                            'package://no_such_package_xyz/', 1)
    with pytest.raises(GurdyError) as err:
        prepare_for_pybullet(xml)
    assert str(err.value) == ("package 'no_such_package_xyz' not found "
                              "(package://no_such_package_xyz/models/gurdy/meshes/"
                              "gurdy_head_v2.dae)")


def test_a_missing_mesh_is_named_with_its_link():
    import rospkg
    root = rospkg.RosPack().get_path('my_gurdy_description')
    xml = read('gurdy_course.urdf').replace('gurdy_lowerleg_v2.dae', 'no_such_leg.dae', 1)
    with pytest.raises(GurdyError) as err:
        prepare_for_pybullet(xml)
    assert str(err.value) == (
        "link 'lowerlegM1_link' <visual>: mesh file not found: package://my_gurdy_description/"
        "models/gurdy/meshes/no_such_leg.dae (%s/models/gurdy/meshes/no_such_leg.dae)" % root)
    xml = ('<robot name="x"><link name="a"><collision><geometry><mesh filename="/no/such.stl"/>'
           '</geometry></collision></link></robot>')
    with pytest.raises(GurdyError, match=r"^link 'a' <collision>: mesh file not found: "
                                         r"/no/such.stl$"):
        prepare_for_pybullet(xml)


def test_package_uris_resolved_with_rospack(course):
    import rospkg
    root = rospkg.RosPack().get_path('my_gurdy_description')
    robot = etree.fromstring(course.xml.encode())
    meshes = [m.get('filename') for m in robot.iter('mesh')]
    assert len(meshes) == 7
    assert meshes[0] == os.path.join(root, 'models/gurdy/meshes/gurdy_head_v2.dae')
    for path in meshes:
        assert path.startswith(root + '/models/gurdy/meshes/') and path.endswith('.dae')


def test_gazebo_and_transmissions_are_stripped(course):
    robot = etree.fromstring(course.xml.encode())
    assert robot.findall('gazebo') == [] and robot.findall('transmission') == []


def test_massless_base_link_gets_the_tiny_mass(course):
    tiny = sim_params()['massless_link']
    assert course.massless_links == ['base_link']
    base = etree.fromstring(course.xml.encode()).find("link[@name='base_link']")
    assert float(base.find('inertial/mass').get('value')) == tiny['mass']
    assert float(base.find('inertial/inertia').get('ixx')) == tiny['inertia']
    assert course.urdf_mass == pytest.approx(0.1)       # head + 3 x (upper, lower, foot)
    assert tiny['mass'] / course.urdf_mass < tiny['total_mass_tolerance']


def test_total_mass_check(course):
    check_total_mass(course, 0.1)
    check_total_mass(course, 0.10005)
    with pytest.raises(GurdyError, match="loaded mass 1.1 kg differs from the URDF's 0.1 kg"):
        check_total_mass(course, 1.1)


def test_joint_table(course):
    names = [j.name for j in course.joints]
    assert names == ['head_upperlegM1_joint', 'upperlegM1_lowerlegM1_joint',
                     'head_upperlegM2_joint', 'upperlegM2_lowerlegM2_joint',
                     'head_upperlegM3_joint', 'upperlegM3_lowerlegM3_joint']
    hip, knee = course.joints[0], course.joints[1]
    assert (hip.lower, hip.upper, hip.effort_limit, hip.velocity_limit) == (-1.55, 0.0, 1.0, 0.005)
    assert (knee.lower, knee.upper) == (-2.9, 1.5708)
    assert all(j.interface == 'effort' and j.type == 'revolute' for j in course.joints)
    assert course.root_link == 'base_link'


def test_joint_table_interfaces_and_passive_joints():
    parsed = prepare_for_pybullet(read('sim_joints.urdf'))
    table = {j.name: j for j in parsed.joints}
    assert {n: j.interface for n, j in table.items()} == {
        'j_effort': 'effort', 'j_continuous': 'effort', 'j_position': 'position',
        'j_velocity': 'velocity', 'j_passive': None}
    assert table['j_continuous'].lower == float('-inf')
    assert not table['j_continuous'].has_position_limits
    assert parsed.joint_dynamics['j_passive'] == (0.0, 0.05)
    assert [j.name for j in parsed.actuated] == ['j_effort', 'j_continuous', 'j_position',
                                                 'j_velocity']


def test_transmission_warnings():
    xml = read('sim_joints.urdf').replace(
        'hardware_interface/VelocityJointInterface', 'VelocityJointInterface').replace(
        '<hardwareInterface>hardware_interface/PositionJointInterface</hardwareInterface>',
        '<hardwareInterface>hardware_interface/MagicInterface</hardwareInterface>')
    parsed = prepare_for_pybullet(xml)
    table = {j.name: j.interface for j in parsed.joints}
    assert table['j_velocity'] == 'velocity' and table['j_position'] is None
    assert ("transmission 't_velocity': bare 'VelocityJointInterface' is deprecated "
            "(use hardware_interface/VelocityJointInterface)") in parsed.warnings
    assert ("transmission 't_position': hardware interface 'hardware_interface/MagicInterface' "
            "is not supported (joint not actuated)") in parsed.warnings


def test_written_file_is_removed(course):
    with written(course) as path:
        assert os.path.exists(path)
        with open(path) as f:
            assert f.read() == course.xml
    assert not os.path.exists(path)


def test_fixture_matches_course_values():
    """The fixture and (when present) the generated URDF agree on every physical number."""
    gen = os.path.join(ROOT, 'urdf', 'gurdy.urdf')
    if not os.path.exists(gen):
        pytest.skip('urdf/gurdy.urdf not generated yet')
    a, b = prepare_for_pybullet(read('gurdy_course.urdf')), prepare_for_pybullet(open(gen).read())
    assert [vars(j) for j in a.joints] == [vars(j) for j in b.joints]
    assert a.urdf_mass == pytest.approx(b.urdf_mass)
    assert a.gazebo.links['footM1_link'] == b.gazebo.links['footM1_link']
    assert COURSE_FIXTURE.endswith('gurdy_course.urdf')
