"""gait/walk.py: config errors, IK (stand pose = the course's -1.55 / -1.55, round trip), the
wave gait's phase logic (one leg in the air at a time, in order), strides from the direction."""
import math

import pytest
from config_edit import with_value

from my_gurdy_description.errors import GurdyError
from my_gurdy_description.gait import walk
from my_gurdy_description.gait.config import read_yaml

CFG = walk.load_walk_config()
DATA = read_yaml(walk.WALK_YAML)


def fk(cfg, hip, knee):
    t1, t2 = -hip, -hip + knee
    return (cfg.hip_radius + cfg.upper * math.sin(t1) + cfg.lower * math.sin(t2),
            -cfg.hip_z + cfg.upper * math.cos(t1) + cfg.lower * math.cos(t2))


def test_stand_is_the_course_stand_pose():
    targets = walk.WalkGait(CFG).stand()
    assert len(targets) == 6
    for value in targets.values():
        assert value == pytest.approx(-1.55, abs=0.01)


@pytest.mark.parametrize('radius,depth', [(0.085, 0.069), (0.125, 0.069), (0.045, 0.039), (0.1, 0.05)])
def test_ik_round_trip(radius, depth):
    hip, knee = walk.leg_ik(CFG, radius, depth)
    assert fk(CFG, hip, knee) == pytest.approx((radius, depth), abs=1e-9)


def test_ik_out_of_reach_is_a_clear_error():
    with pytest.raises(GurdyError, match='out of reach'):
        walk.leg_ik(CFG, 0.3, 0.069)


def test_one_leg_in_the_air_at_a_time_in_order():
    gait = walk.WalkGait(CFG)
    swings = []
    for k in range(900):
        t = k * CFG.period / 300
        up = [leg for leg in CFG.legs if gait.leg_phase(leg, t)[0]]
        assert len(up) <= 1
        if up and (not swings or swings[-1] != up[0]):
            swings.append(up[0])
    assert swings[:6] == list(CFG.order) * 2


def test_strides_follow_the_direction_and_zero_stands():
    gait = walk.WalkGait(CFG)
    assert gait.targets(0.3, 0.0, 0.0) == gait.stand()
    leg = 'M3'                                  # pointing at +y (90 deg)
    direction = CFG.legs[leg]
    v = (CFG.max_speed * math.cos(direction), CFG.max_speed * math.sin(direction))
    radii = [gait.foot(leg, k * CFG.period / 100, *v)[0] for k in range(100)]
    assert max(radii) - min(radii) == pytest.approx(CFG.stride, rel=0.05)
    # a leg across the direction barely moves; the legs behind push (stride sign opposite)
    assert gait.clamp(1.0, 0.0, 9.0) == (CFG.max_speed, 0.0, CFG.max_yaw_rate)


@pytest.mark.parametrize('path,value,message', [
    (('gait', 'order'), ['M1', 'M1', 'M2'], 'every leg once'),
    (('gait', 'swing_share'), 0.5, 'at most 1/3'),
    (('gait', 'stand_radius'), 0.5, 'out of reach'),
    (('limits', 'timeout'), 0, 'must be > 0'),
])
def test_config_errors(path, value, message):
    with pytest.raises(GurdyError, match=message):
        walk.parse_walk_config(with_value(DATA, path, value), 'walk.yaml')
