"""The leg map (gait/legs.py), derived from the URDF of every variant: three legs M1..M3 with the
hip placements and link lengths of config/gurdy/*.yaml, joint names per role, the URDF's limits
and the joint signs the gaits use; the camera arm is not a leg; a robot without legs, or with a
leg that does not hang straight at 0, is a clear error."""
import math

import pytest
import yaml

from my_gurdy_description.errors import GurdyError
from my_gurdy_description.gait import ik
from my_gurdy_description.gait.legs import LegMap, model_legs
from my_gurdy_description.resources import resource

ARGS = ('yaw_joints', 'camera_arm', 'prismatic_feet', 'jump')


def geometry():
    """Hip xyz per leg, knee and foot offsets from config/gurdy/joints.yaml (its !radians tags
    are not needed for the positions)."""
    class Loader(yaml.SafeLoader):
        pass
    Loader.add_constructor('!radians', lambda loader, node: 0.0)
    with open(resource('config', 'gurdy', 'joints.yaml')) as f:
        return yaml.load(f, Loader=Loader)


VARIANTS = [(False,) * 4] + [tuple(i == k for i in range(4)) for k in range(4)] + [(True,) * 4]


@pytest.mark.parametrize('flags', VARIANTS)
def test_every_variant_has_the_same_three_legs(flags):
    """The base model, each variant arg alone and all of them together."""
    args = dict(zip(ARGS, flags))
    legs = model_legs(**args)
    g = geometry()
    assert legs.names == ('M1', 'M2', 'M3')
    for leg in legs:
        hx, hy, hz = g['hip'][leg.name]['xyz']
        assert math.degrees(leg.direction) == pytest.approx(math.degrees(math.atan2(hy, hx)),
                                                            abs=0.01)   # (0.02165: 3 digits)
        assert leg.hip_radius == pytest.approx(math.hypot(hx, hy), abs=1e-6)
        assert leg.hip_z == pytest.approx(hz)
        assert leg.upper == pytest.approx(g['knee']['xyz'][2])
        assert leg.lower == pytest.approx(g['foot']['xyz'][2])
        assert leg.foot_radius == pytest.approx(0.008)
        n = leg.name[1:]
        assert leg.hip.name == 'head_upperlegM%s_joint' % n
        assert leg.knee.name == 'upperlegM%s_lowerlegM%s_joint' % (n, n)
        assert leg.foot_link == 'footM%s_link' % n
        assert (leg.hip.lower, leg.hip.upper, leg.knee.lower, leg.knee.upper) == (
            -1.55, 0.0, -2.9, 1.5708)
        assert (leg.hip.sign, leg.knee.sign) == (-1.0, 1.0)
        assert (leg.yaw is not None) == args['yaw_joints']
        if leg.yaw is not None:
            assert (leg.yaw.name, leg.yaw.sign) == ('head_upperlegM%s_yaw_joint' % n, 1.0)
            assert (leg.yaw.lower, leg.yaw.upper) == (-0.8, 0.8)
        assert (leg.foot is not None) == args['prismatic_feet']
        if leg.foot is not None:
            assert leg.foot.name == 'lowerlegM%s_footM%s_joint' % (n, n)
    assert legs.has_yaw == args['yaw_joints']
    roles = legs.roles()
    assert not any('camera' in joint for joint in roles)
    assert sorted(legs.joints('upper')) == ['head_upperlegM%d_joint' % k for k in (1, 2, 3)]


def test_the_course_stand_pose_from_the_leg_map():
    """The course's stand (-1.55 / -1.55) puts the foot where the gaits' stand radius and height
    say (config/gait/walk.yaml gait: 0.085 m out, 0.069 m below base_link)."""
    leg = model_legs()['M3']
    x, y, depth = ik.foot_position(leg, -1.55, -1.55)
    assert (math.hypot(x, y), depth) == pytest.approx((0.085, 0.069), abs=0.002)


def test_a_robot_without_legs():
    with pytest.raises(GurdyError, match='robot box has no legs'):
        LegMap.from_urdf('<robot name="box"><link name="base_link"/></robot>')


def test_a_leg_that_does_not_hang_straight():
    urdf = ('<robot name="r"><link name="b"/><link name="u"/><link name="l"/><link name="f"/>'
            '<joint name="hip" type="revolute"><parent link="b"/><child link="u"/>'
            '<origin xyz="0.02 0 0"/><axis xyz="0 1 0"/>'
            '<limit lower="-1" upper="1" effort="1" velocity="1"/></joint>'
            '<joint name="knee" type="revolute"><parent link="u"/><child link="l"/>'
            '<origin xyz="0.05 0 0"/><axis xyz="0 1 0"/>'
            '<limit lower="-1" upper="1" effort="1" velocity="1"/></joint>'
            '<joint name="foot" type="fixed"><parent link="l"/><child link="f"/>'
            '<origin xyz="0.05 0 0"/></joint></robot>')
    with pytest.raises(GurdyError, match='leg of hip: with its joints at 0 the leg must hang '
                       'straight down'):
        LegMap.from_urdf(urdf)


def test_orders_are_checked_against_the_legs():
    legs = model_legs()
    assert legs.check_order(['M2', 'M3', 'M1'], 'x') == ('M2', 'M3', 'M1')
    with pytest.raises(GurdyError, match=r"x: must name every leg of the robot \(M1, M2, M3\) "
                       r"once, got \['M1', 'M2'\]"):
        legs.check_order(['M1', 'M2'], 'x')


def test_standing_height_puts_the_lowest_foot_on_the_ground():
    import pybullet as p
    from my_gurdy_description.resources import gurdy_urdf_text
    height = LegMap.from_urdf(gurdy_urdf_text()).standing_height()
    client = p.connect(p.DIRECT)
    try:
        body = p.loadURDF(resource('urdf', 'gurdy.urdf'), (0.0, 0.0, height), useFixedBase=True,
                          physicsClientId=client)
        lowest = min(p.getAABB(body, j, physicsClientId=client)[0][2]
                     for j in range(p.getNumJoints(body, physicsClientId=client)))
    finally:
        p.disconnect(client)
    assert lowest == pytest.approx(0.0, abs=1e-6)


def test_the_launch_files_spawn_height_is_the_harness_and_just_above_standing():
    import xml.etree.ElementTree as ET
    from my_gurdy_description.sim.harness import SPAWN_Z
    from my_gurdy_description.resources import gurdy_urdf_text
    standing = LegMap.from_urdf(gurdy_urdf_text()).standing_height()
    for launch in ('spawn_gurdy', 'gurdy_hop', 'gurdy_walk', 'gurdy_jump'):
        root = ET.parse(resource('launch', launch + '.launch')).getroot()
        z = [float(a.get('default')) for a in root.findall('arg') if a.get('name') == 'z']
        assert z == [SPAWN_Z], launch
    assert 0.0 < SPAWN_Z - standing < 0.01
