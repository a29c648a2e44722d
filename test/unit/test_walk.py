"""Walking gaits on the leg map: config errors (gait/walk_config.py), IK (gait/ik.py: the stand
pose = the course's -1.55 / -1.55, round trip with the forward kinematics), the base wave gait's
phase logic (one leg in the air at a time, in order) and strides from the direction."""
import math

import pytest
from config_edit import with_value

from my_gurdy_description.errors import GurdyError
from my_gurdy_description.gait import ik, walk
from my_gurdy_description.gait.config import read_yaml
from my_gurdy_description.gait.legs import model_legs
from my_gurdy_description.gait.walk_config import WALK_YAML, load_walk_config, parse_walk_config

CFG = load_walk_config()
DATA = read_yaml(WALK_YAML)
LEGS = model_legs()


def radial(leg, hip, knee):
    """(radius from the body axis, depth) of a foot at these joint positions."""
    x, y, depth = ik.foot_position(leg, hip, knee)
    return math.hypot(x, y), depth


def test_stand_is_the_course_stand_pose():
    targets = walk.WalkGait(CFG, LEGS).stand()
    assert len(targets) == 6
    for value in targets.values():
        assert value == pytest.approx(-1.55, abs=0.01)


@pytest.mark.parametrize('radius,depth', [(0.085, 0.069), (0.125, 0.069), (0.045, 0.039), (0.1, 0.05)])
@pytest.mark.parametrize('name', ['M1', 'M2', 'M3'])
def test_ik_round_trip(name, radius, depth):
    leg = LEGS[name]
    hip, knee = ik.leg_ik(leg, radius, depth)
    assert radial(leg, hip, knee) == pytest.approx((radius, depth), abs=1e-6)


def test_ik_out_of_reach_is_a_clear_error():
    with pytest.raises(GurdyError, match='leg M1: foot at radius 0.300 m, depth 0.069 m is out of reach'):
        ik.leg_ik(LEGS['M1'], 0.3, 0.069)


def test_one_leg_in_the_air_at_a_time_in_order():
    gait = walk.WalkGait(CFG, LEGS)
    swings = []
    for k in range(900):
        t = k * CFG.period / 300
        up = [leg for leg in LEGS.names if gait.leg_phase(leg, t)[0]]
        assert len(up) <= 1
        if up and (not swings or swings[-1] != up[0]):
            swings.append(up[0])
    assert swings[:6] == list(CFG.order) * 2


def test_strides_follow_the_direction_and_zero_stands():
    gait = walk.WalkGait(CFG, LEGS)
    assert gait.targets(0.3, 0.0, 0.0) == gait.stand()
    leg = 'M3'                                  # pointing at +y (90 deg)
    direction = LEGS[leg].direction
    v = (CFG.max_speed * math.cos(direction), CFG.max_speed * math.sin(direction))
    radii = [gait.foot(leg, k * CFG.period / 100, *v)[0] for k in range(100)]
    assert max(radii) - min(radii) == pytest.approx(CFG.stride, rel=0.05)
    assert gait.clamp(1.0, 0.0) == (CFG.max_speed, 0.0)


def test_orders_must_name_the_robots_legs():
    cfg = parse_walk_config(with_value(DATA, ('gait', 'order'), ['M1', 'M2', 'M4']), 'walk.yaml')
    with pytest.raises(GurdyError, match=r"walk.yaml gait.order: must name every leg of the "
                       r"robot \(M1, M2, M3\) once, got \['M1', 'M2', 'M4'\]"):
        walk.WalkGait(cfg, LEGS)


@pytest.mark.parametrize('path,value,message', [
    (('gait', 'order'), ['M1', 'M1', 'M2'], 'every leg once'),
    (('gait', 'swing_share'), 0.5, 'at most 1/3'),
    (('gait', 'period'), 0, 'must be > 0'),
    (('yaw_gait', 'velocity_window'), -1, 'must be > 0'),
])
def test_config_errors(path, value, message):
    with pytest.raises(GurdyError, match=message):
        parse_walk_config(with_value(DATA, path, value), 'walk.yaml')


def test_an_unreachable_stand_is_a_clear_error():
    cfg = parse_walk_config(with_value(DATA, ('gait', 'stand_radius'), 0.5), 'walk.yaml')
    with pytest.raises(GurdyError, match='out of reach'):
        walk.WalkGait(cfg, LEGS)
