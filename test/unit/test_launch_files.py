"""Every launch file passes roslaunch's own checks (no master needed): each <arg> has doc=, each
top-level launch file loads with its defaults and passes roslaunch-check (rostest's
roslaunch_check: packages, dependencies, nodes), and roslaunch finds it by package name, as
`roslaunch my_gurdy_description <file>` does. Written over launch/ so files added later are covered.

Plus what the URDF tool's launch files do: robot_description from a URDF (as is) or a xacro (with
the variant args), and the nodes urdf_visualize.launch starts.
"""
import glob
import os
import xml.etree.ElementTree as ET

import pytest
import roslaunch.config
import roslaunch.core
import roslaunch.rlutil
import roslib.packages

from my_gurdy_description.description import generate
from my_gurdy_description.description.urdf_model import load_urdf, parse_urdf

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))
PACKAGE = 'my_gurdy_description'
LAUNCH = os.path.join(ROOT, 'launch')
TOP_LEVEL = sorted(glob.glob(os.path.join(LAUNCH, '*.launch')))
INCLUDES = sorted(glob.glob(os.path.join(LAUNCH, 'inc', '*')))
ALL = TOP_LEVEL + INCLUDES
DESCRIPTION = os.path.join(LAUNCH, 'inc', 'description.launch.xml')
VISUALIZE = os.path.join(LAUNCH, 'urdf_visualize.launch')
URDF = os.path.join(ROOT, 'urdf', 'gurdy.urdf')
XACRO = os.path.join(ROOT, 'urdf', 'gurdy.urdf.xacro')
RVIZ = os.path.join(ROOT, 'config', 'urdf.rviz')
REVOLUTE = ['head_upperlegM%d_joint' % n for n in (1, 2, 3)] + \
           ['upperlegM%d_lowerlegM%d_joint' % (n, n) for n in (1, 2, 3)]


def name(path):
    return os.path.relpath(path, LAUNCH)


def load(path, *args):
    """roslaunch's config for ``path`` with command-line style args ('name:=value')."""
    return roslaunch.config.load_config_default([(path, list(args))], None, verbose=False)


def description(*args):
    return load(DESCRIPTION, *args).params['/robot_description'].value


def test_there_are_launch_files():
    assert VISUALIZE in TOP_LEVEL and DESCRIPTION in INCLUDES


def declared_args(element):
    """The <arg> declarations under ``element``: not the <arg>s that pass values to an <include>."""
    for child in element:
        if child.tag == 'arg':
            yield child
        elif child.tag != 'include':
            yield from declared_args(child)


@pytest.mark.parametrize('path', ALL, ids=name)
def test_every_arg_has_doc(path):
    root = ET.parse(path).getroot()
    assert root.tag == 'launch'
    undocumented = [a.get('name') for a in declared_args(root) if not (a.get('doc') or '').strip()]
    assert not undocumented, '%s: <arg> without doc=: %s' % (name(path), undocumented)


@pytest.mark.parametrize('path', INCLUDES, ids=name)
def test_internal_pieces_are_launch_xml(path):
    assert path.endswith('.launch.xml'), 'internal launch pieces are named *.launch.xml'


@pytest.mark.parametrize('path', TOP_LEVEL, ids=name)
def test_roslaunch_check_passes_with_defaults(path):
    assert roslaunch.rlutil.check_roslaunch(path) is None


@pytest.mark.parametrize('path', TOP_LEVEL, ids=name)
def test_roslaunch_finds_it_by_package_name(path):
    """What `roslaunch my_gurdy_description <file>` resolves: exactly this one file."""
    found = roslib.packages.find_resource(PACKAGE, os.path.basename(path))
    assert [os.path.realpath(f) for f in found] == [os.path.realpath(path)]


def test_description_from_urdf_is_the_file_as_is():
    with open(URDF) as stream:
        assert description('model:=' + URDF) == stream.read()


def test_description_from_xacro_is_the_same_robot():
    from_xacro = parse_urdf(description('model:=' + XACRO))
    from_file = load_urdf(URDF)
    assert from_xacro.links == from_file.links
    assert from_xacro.joints == from_file.joints


@pytest.mark.parametrize('variant', ['yaw_joints', 'camera_arm', 'prismatic_feet'])
def test_description_variants_reach_xacro(variant):
    expected = parse_urdf(generate.run_xacro(XACRO, {variant: 'true'}))
    loaded = parse_urdf(description('model:=' + XACRO, variant + ':=true'))
    assert loaded.joints == expected.joints and loaded.links == expected.links
    assert loaded.joints != load_urdf(URDF).joints, '%s:=true changes the robot' % variant


def test_urdf_visualize_shows_a_variant():
    config = load(VISUALIZE, 'model:=' + XACRO, 'camera_arm:=true')
    expected = parse_urdf(generate.run_xacro(XACRO, {'camera_arm': 'true'}))
    assert parse_urdf(config.params['/robot_description'].value).joints == expected.joints


def test_description_variant_args_reach_xacro():
    geometric = parse_urdf(description('model:=' + XACRO, 'meshes:=false'))
    kinds = {v.geometry.kind for link in geometric.links.values() for v in link.visuals}
    assert 'mesh' not in kinds and kinds, 'meshes:=false is the basic geometric model'
    expected = parse_urdf(generate.run_xacro(XACRO, {'meshes': 'false', 'gazebo': 'false'}))
    plain = parse_urdf(description('model:=' + XACRO, 'meshes:=false', 'gazebo:=false'))
    assert plain.transmissions == () == expected.transmissions
    assert plain.links == expected.links


@pytest.mark.parametrize('model', ['/no/such/gurdy.urdf', '/no/such/gurdy.urdf.xacro'])
def test_description_of_a_missing_model_fails_naming_it(model):
    with pytest.raises((roslaunch.core.RLException, OSError), match=model):
        description('model:=' + model)


def test_urdf_visualize_with_the_course_command_args():
    config = load(VISUALIZE, 'model:=$(find my_gurdy_description)/urdf/gurdy.urdf')
    with open(URDF) as stream:
        assert config.params['/robot_description'].value == stream.read()
    nodes = {n.name: n for n in config.nodes}
    assert sorted(nodes) == ['joint_state_publisher_gui', 'robot_state_publisher', 'rviz']
    assert (nodes['joint_state_publisher_gui'].package,
            nodes['joint_state_publisher_gui'].type) == (PACKAGE, 'joint_state_publisher_gui')
    rviz = nodes['rviz']
    assert rviz.required
    assert os.path.realpath(rviz.args.split()[-1]) == os.path.realpath(RVIZ)


def test_urdf_visualize_defaults_to_the_xacro_and_gui_false_is_plain_jsp():
    config = load(VISUALIZE, 'gui:=false')
    assert sorted(parse_urdf(config.params['/robot_description'].value).movable_joints()) == sorted(REVOLUTE)
    nodes = {(n.package, n.type) for n in config.nodes}
    assert ('joint_state_publisher', 'joint_state_publisher') in nodes
    assert (PACKAGE, 'joint_state_publisher_gui') not in nodes


def test_gurdy_walk_starts_the_walking_model_by_default():
    walking = parse_urdf(load(os.path.join(LAUNCH, 'gurdy_walk.launch')).params['/robot_description'].value)
    yaw = ['head_upperlegM%d_yaw_joint' % n for n in (1, 2, 3)]
    assert set(yaw) <= set(walking.movable_joints()), 'yaw_joints:=true by default'
    base = parse_urdf(load(os.path.join(LAUNCH, 'gurdy_walk.launch'), 'yaw_joints:=false')
                      .params['/robot_description'].value)
    assert sorted(base.movable_joints()) == sorted(REVOLUTE)


def param_tree(config):
    """roslaunch's params as a nested dict, as the parameter server holds them."""
    tree = {}
    for key, param in config.params.items():
        node = tree
        parts = [p for p in key.split('/') if p]
        for part in parts[:-1]:
            node = node.setdefault(part, {})
        node[parts[-1]] = param.value
    return tree


@pytest.mark.parametrize('launch,controller,type_', [
    ('gurdy_walk.launch', 'walk_controller', 'my_gurdy_description/WalkController'),
    ('gurdy_jump.launch', 'jump_controller', 'my_gurdy_description/JumpController'),
])
def test_behaviour_launch_files_start_their_controller_from_its_params(launch, controller, type_):
    """The launch loads the controller's parameters (type, gait numbers, fall routine) and starts
    it with the behaviour spawner (no node of its own drives the legs); the controller manager
    loads it from exactly those parameters."""
    from my_gurdy_description.sim.harness import Harness
    config = load(os.path.join(LAUNCH, launch))
    params = param_tree(config)
    assert params['gurdy'][controller]['type'] == type_
    assert 'fall' in params['gurdy'][controller]
    spawners = [n for n in config.nodes if n.type == 'behaviour_spawner']
    assert [(n.namespace, n.args) for n in spawners] == [('/gurdy/', '--timeout 30 %s' % controller)]
    assert not [n for n in config.nodes if n.type in ('gurdy_walker', 'gurdy_jumper',
                                                      'gurdy_fall_monitor')]
    h = Harness(params['robot_description'], params=params)
    try:
        h.load(controller)
        assert h.controller(controller).TYPE == type_
    finally:
        h.close()


@pytest.mark.parametrize('args,expected', [((), ''), (('real_time_factor:=0',), '0'),
                                           (('real_time_factor:=2.5',), '2.5')])
def test_empty_world_always_sets_the_pacing_params(args, expected):
    """'' = the world file's: a value an earlier run left on the same master is replaced."""
    params = load(os.path.join(LAUNCH, 'empty_world.launch'), *args).params
    assert params['/gazebo/real_time_factor'].value == expected
    assert params['/gazebo/time_step'].value == ''
