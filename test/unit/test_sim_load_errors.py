"""What the loader refuses before pybullet takes a model, in one line naming the cause: meshes
that give no geometry (empty, junk, zero triangles), more links than pybullet answers for,
elements nested too deep; a one-line URDF of many links loads (pybullet's line reader would cut
it); an overflowing quaternion is normalised, not called zero (real pybullet world)."""
import struct

import pytest
from geometry_msgs.msg import Pose

from my_gurdy_description.errors import GurdyError
from my_gurdy_description.gazebo.conversions import pose_from_msg
from my_gurdy_description.sim.urdf_loader import PYBULLET_LINE, PYBULLET_MAX_LINKS
from my_gurdy_description.sim.world import World

INERTIAL = ('<inertial><mass value="0.1"/><inertia ixx="1e-3" iyy="1e-3" izz="1e-3" ixy="0" '
            'ixz="0" iyz="0"/></inertial>')


@pytest.fixture(scope='module')
def world():
    w = World()
    yield w
    w.close()


def mesh_robot(path):
    return ('<robot name="m"><link name="body">%s<collision><geometry><mesh filename="%s"/>'
            '</geometry></collision></link></robot>' % (INERTIAL, path))


def star(links):
    """One line of text (as a generator writes it): a base and links-1 fixed children."""
    return '<robot name="s">%s%s</robot>' % (
        ''.join('<link name="link%d">%s</link>' % (i, INERTIAL) for i in range(links)),
        ''.join('<joint name="joint%d" type="fixed"><parent link="link0"/><child link="link%d"/>'
                '</joint>' % (i, i) for i in range(1, links)))


DAE_NO_TRIANGLES = ('<?xml version="1.0"?><COLLADA xmlns="http://www.collada.org/2005/11/'
                    'COLLADASchema" version="1.4.1"><library_geometries><geometry id="g"><mesh>'
                    '<source id="s"><float_array id="a" count="0"></float_array></source>'
                    '<vertices id="v"><input semantic="POSITION" source="#s"/></vertices>'
                    '<triangles count="0"><input semantic="VERTEX" source="#v" offset="0"/>'
                    '<p></p></triangles></mesh></geometry></library_geometries></COLLADA>')


@pytest.mark.parametrize('name, content, why', [
    ('empty.dae', b'', 'not a COLLADA file: no element found'),
    ('junk.dae', b'\x00\x01junk', 'not a COLLADA file'),
    ('flat.dae', DAE_NO_TRIANGLES.encode(), 'it has no triangles'),
    ('empty.stl', b'', 'not an STL file'),
    ('none.stl', b'\0' * 80 + struct.pack('<I', 0), 'it has no triangles'),
    ('junk.stl', b'garbage' * 20, 'not an STL file'),
    ('empty.obj', b'# nothing\nv 0 0 0\n', 'it has no triangles'),
])
def test_a_mesh_without_geometry_is_refused_with_its_file(world, tmp_path, name, content, why):
    path = tmp_path / name
    path.write_bytes(content)
    with pytest.raises(GurdyError) as err:
        world.spawn('m', mesh_robot(path))
    text = str(err.value)
    assert "link 'body' <collision>: mesh %s gives no geometry: " % path in text
    assert why in text and '\n' not in text
    assert 'm' not in world.models


def test_a_real_mesh_loads(world):
    from my_gurdy_description.resources import resource
    path = resource('models', 'gurdy', 'meshes', 'gurdy_head_v2.dae')
    robot = world.spawn('head', mesh_robot(path))
    assert robot.name in world.models
    world.delete('head')


def test_more_links_than_pybullet_answers_for(world):
    with pytest.raises(GurdyError, match='^%d links: pybullet takes at most %d in one model'
                       % (10000, PYBULLET_MAX_LINKS)):
        world.spawn('big', star(10000))


def test_a_one_line_urdf_longer_than_pybullets_line_loads(world):
    text = star(PYBULLET_MAX_LINKS)
    assert '\n' not in text and len(text) > 3 * PYBULLET_LINE
    robot = world.spawn('wide', text)
    assert len(robot.link_index) == PYBULLET_MAX_LINKS
    robot.base_pose()
    world.delete('wide')


def test_a_line_pybullet_cannot_read_is_named(world):
    text = '<robot name="n"><link name="%s"/></robot>' % ('x' * 9000)
    with pytest.raises(GurdyError, match=r'^<link name="xxx.*\.\.\. is 9\d\d\d characters on one '
                       r'line: pybullet reads a URDF in lines of at most 8191'):
        world.spawn('n', text)


def test_deep_nesting_is_one_line(world):
    text = '<robot name="d"><link name="a"/>%s%s</robot>' % ('<x>' * 100000, '</x>' * 100000)
    with pytest.raises(GurdyError, match='^unparsable URDF: <x> is nested 101 elements deep: '
                       'at most 100$'):
        world.spawn('d', text)


def test_an_overflowing_quaternion_is_normalised():
    msg = Pose()
    msg.orientation.x = msg.orientation.y = msg.orientation.z = msg.orientation.w = 1e200
    assert pose_from_msg(msg)[1] == pytest.approx((0.5, 0.5, 0.5, 0.5))
