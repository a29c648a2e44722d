"""gait/spin.py: the base model's turn on the spot. The gait (order per sense, every foot the same
radial stride, one leg in the air at a time), the on/off rate loop TurnHold from synthetic yaw
readings, config errors, and in the real simulation (ROS-free rig) the closed loop turning the
base model at a commanded rate in both senses."""
import copy

import pytest
from config_edit import with_value

from my_gurdy_description.errors import GurdyError
from my_gurdy_description.gait import spin, walk
from my_gurdy_description.gait.config import read_yaml
from my_gurdy_description.gait.holds import TurnHold
from my_gurdy_description.gait.legs import model_legs
from my_gurdy_description.gait.walk_config import WALK_YAML, load_walk_config

CFG = load_walk_config()
TURN = spin.load_turn_config()
DATA = read_yaml(WALK_YAML)
LEGS = model_legs()


def swing_order(gait, sense):
    seen = []
    for k in range(600):
        t = k * TURN.period / 200
        up = [leg for leg in LEGS.names
              if walk.wave_phase(TURN.period, CFG.swing_share, gait.order(sense), leg, t)[0]]
        assert len(up) <= 1
        if up and (not seen or seen[-1] != up[0]):
            seen.append(up[0])
    return seen


def test_each_sense_swings_the_legs_round_the_other_way():
    gait = spin.SpinGait(CFG, TURN, LEGS)
    ccw = swing_order(gait, 1)
    assert ccw[:3] == list(TURN.ccw_order)
    cw = swing_order(gait, -1)
    assert cw[:3] == list(reversed(TURN.ccw_order))


@pytest.mark.parametrize('sense', [1, -1])
def test_every_foot_strides_the_same_radially(sense):
    gait = spin.SpinGait(CFG, TURN, LEGS)
    for leg in LEGS.names:
        feet = [gait.foot(leg, k * TURN.period / 100, sense) for k in range(100)]
        radii = [r for r, _ in feet]
        assert max(radii) - min(radii) == pytest.approx(TURN.stride, rel=0.05)
        assert max(CFG.stand_height - d for _, d in feet) == pytest.approx(CFG.lift, rel=0.01)
    assert len(gait.targets(0.1, sense)) == 6


def test_turn_hold_turns_while_lagging_and_stands_while_ahead():
    hold = TurnHold(band=0.05, max_lead=0.3)
    assert hold.update(0.0, 0.0, 0.2) == 0            # the reference starts at the body's yaw
    assert hold.update(0.2, 0.0, 0.2) == 0            # 0.04 rad behind: within the band
    assert hold.update(0.3, 0.0, 0.2) == 1            # 0.06 behind: turn (+)
    assert hold.update(0.4, 0.1, 0.2) == 1            # -0.02: still turning (hysteresis)
    assert hold.update(0.5, 0.2, 0.2) == 0            # 0.1 - 0.2 = -0.1 ahead: stand
    assert hold.update(0.6, 0.2, 0.0) == 0 and hold.lead is None        # zero command resets


def test_turn_hold_clockwise_and_across_pi():
    hold = TurnHold(band=0.05, max_lead=0.3)
    hold.update(0.0, -3.1, -0.5)
    assert hold.update(0.2, -3.1, -0.5) == -1         # reference -3.2 wraps to +3.08: still behind
    assert hold.update(0.4, 3.0, -0.5) == -1          # turned across -pi: reference -3.3, yaw 3.0


def test_turn_hold_lead_is_capped():
    hold = TurnHold(band=0.05, max_lead=0.3)
    hold.update(0.0, 0.0, 0.5)
    hold.update(10.0, 0.0, 0.5)                       # body stuck: 5 rad commanded
    assert hold.lead == pytest.approx(0.3)
    assert hold.update(10.1, 0.31, 0.5) == 1          # catches up within 0.35 rad, not 5
    assert hold.update(10.2, 0.45, 0.5) == 0


def test_turn_hold_starts_afresh_when_the_sense_changes():
    hold = TurnHold(band=0.05, max_lead=0.3)
    hold.update(0.0, 0.0, 0.5)
    assert hold.update(1.0, 0.0, 0.5) == 1            # 0.3 behind counter-clockwise
    assert hold.update(1.02, 0.0, -0.5) == 0          # clockwise now: a new reference, no lead
    assert hold.lead == 0.0


def test_turn_hold_without_yaw_stands():
    assert TurnHold(0.05, 0.3).update(1.0, None, 0.5) == 0


def test_spin_turner_clock_runs_only_while_turning():
    stand = walk.WalkGait(CFG, LEGS).stand
    turner = spin.SpinTurner(CFG, TURN, LEGS, stand)
    assert turner.targets(0.0, 0.0, 0.5) == stand()
    assert turner.targets(0.1, 0.0, 0.5) == stand()   # 0.05 behind: not yet
    turner.targets(0.2, 0.0, 0.5)
    assert turner.spin_time == pytest.approx(0.1)
    turner.targets(0.3, 0.5, 0.5)                     # ahead: stands, clock stops
    assert turner.spin_time == pytest.approx(0.1)


@pytest.mark.parametrize('path,value,message', [
    (('base_turn', 'ccw_order'), ['M1', 'M2', 'M1'], 'every leg once'),
    (('base_turn', 'stride'), 0, 'must be > 0'),
    (('base_turn', 'band'), -0.1, 'must be > 0'),
])
def test_config_errors(path, value, message):
    with pytest.raises(GurdyError, match=message):
        spin.parse_turn_config(with_value(DATA, path, value), 'walk.yaml')


def test_missing_turn_section_is_named():
    data = copy.deepcopy(DATA)
    del data['base_turn']
    with pytest.raises(GurdyError, match='base_turn'):
        spin.parse_turn_config(data, 'walk.yaml')


def test_a_turn_order_of_other_legs_is_refused():
    turn = spin.parse_turn_config(with_value(DATA, ('base_turn', 'ccw_order'), ['M1', 'M2']),
                                  'walk.yaml')
    with pytest.raises(GurdyError, match='base_turn.ccw_order: must name every leg'):
        spin.SpinGait(CFG, turn, LEGS)


@pytest.mark.parametrize('rate', [0.2, -0.2])
def test_the_base_model_turns_at_the_commanded_rate(rate):
    """The walking controller on the base model, in the ROS-free harness."""
    from my_gurdy_description.bench import walk as bench_walk
    walker = bench_walk.HarnessWalker(yaw_joints=False)
    try:
        result = bench_walk.turn(walker, rate, 15.0)
    finally:
        walker.close()
    assert result.achieved == pytest.approx(rate, abs=0.05), result
    assert result.max_tilt < 30.0 and result.drift < 0.15, result     # m in 15 s: on the spot
