"""gait/fall.py: classifier from synthetic IMU orientations (bands, hysteresis, hold time), the
recovery state machine (steps in time, odd leg rotation, retries, cooldown) and config errors."""
import math

import pytest
from config_edit import with_value

from my_gurdy_description import sim_math
from my_gurdy_description.errors import GurdyError
from my_gurdy_description.gait import fall
from my_gurdy_description.gait.config import read_yaml
from my_gurdy_description.gait.legs import model_legs

CONFIG = fall.load_fall_config()
LEGS = model_legs()
DATA = read_yaml(fall.FALL_YAML)


def q_tilt(deg, axis_deg=0.0, yaw_deg=0.0):
    """Orientation tilted by `deg` about the horizontal axis at `axis_deg`, after a yaw."""
    a, s = math.radians(axis_deg), math.sin(math.radians(deg) / 2)
    tilt = (math.cos(a) * s, math.sin(a) * s, 0.0, math.cos(math.radians(deg) / 2))
    return sim_math.quaternion_multiply(tilt, sim_math.quaternion_from_rpy(0, 0, math.radians(yaw_deg)))


@pytest.mark.parametrize('deg,state', [(0, 'upright'), (29, 'upright'), (31, 'tilted'),
                                       (59, 'tilted'), (61, 'on_side'), (90, 'on_side'),
                                       (119, 'on_side'), (121, 'upside_down'), (180, 'upside_down')])
@pytest.mark.parametrize('axis', [0, 77, 200])
def test_first_reading_is_the_band_whatever_the_axis_and_heading(deg, state, axis):
    c = fall.FallClassifier(CONFIG.classifier)
    assert c.update(q_tilt(deg, axis, yaw_deg=axis * 1.7), 0.0) == state
    assert c.tilt == pytest.approx(deg, abs=1e-6)


def test_imu_quaternion_of_any_norm_and_sign():
    c = fall.FallClassifier(CONFIG.classifier)
    q = [3 * v for v in q_tilt(180)]
    assert c.update(q, 0.0) == 'upside_down'
    assert fall.tilt_deg([-v for v in q_tilt(45)]) == pytest.approx(45)


def test_hysteresis_noise_around_a_bound_does_not_flip():
    c = fall.FallClassifier(CONFIG.classifier)
    c.update(q_tilt(25), 0.0)
    t = 0.0
    for k in range(100):          # +-4 deg noise around the 30 deg bound, for 10 s at 10 Hz
        t += 0.1
        assert c.update(q_tilt(30 + (4 if k % 2 else -4)), t) == 'upright'
    for _ in range(3):
        t += 0.1
        state = c.update(q_tilt(36), t)
    assert state == 'tilted'
    for _ in range(5):            # back below the bound but inside the margin: stays tilted
        t += 0.1
        assert c.update(q_tilt(27), t) == 'tilted'
    for _ in range(3):
        t += 0.1
        state = c.update(q_tilt(24), t)
    assert state == 'upright'


def test_hold_time_a_short_spike_is_ignored():
    c = fall.FallClassifier(CONFIG.classifier)
    c.update(q_tilt(0), 0.0)
    assert c.update(q_tilt(180), 0.1) == 'upright'        # one reading: not yet
    assert c.update(q_tilt(0), 0.2) == 'upright'
    assert c.update(q_tilt(180), 0.3) == 'upright'
    assert c.update(q_tilt(180), 0.4) == 'upright'
    assert c.update(q_tilt(180), 0.5) == 'upside_down'    # held 0.2 s


def test_bad_orientation_is_a_clear_error():
    c = fall.FallClassifier(CONFIG.classifier)
    with pytest.raises(GurdyError, match='zero length'):
        c.update((0, 0, 0, 0), 0.0)
    with pytest.raises(GurdyError, match='expected a number'):
        c.update((0, 0, float('nan'), 1), 0.0)


def _run(machine, states, until, dt=0.02):
    """Feed `states(t)` until `until`; the list of (t, targets) commanded."""
    out, t = [], 0.0
    while t <= until + 1e-9:
        targets = machine.update(t, states(t))
        if targets:
            out.append((round(t, 3), targets))
        t += dt
    return out


def test_recovery_runs_the_steps_in_time_then_hands_back():
    m = fall.RecoveryMachine(CONFIG.recovery, LEGS)
    assert m.update(0.0, 'upright') is None and not m.recovering
    steps = CONFIG.recovery.steps
    total = CONFIG.recovery.attempt_duration()
    commands = _run(m, lambda t: 'upside_down' if t < total else 'upright', total + 1.0)
    starts = [t for t, _ in commands]
    expected = [0.0]
    for s in steps[:-1]:
        expected.append(round(expected[-1] + s.duration, 3))
    assert starts == pytest.approx(expected, abs=0.021)
    odd = m.odd_leg(1)
    for (_, targets), step in zip(commands, steps):
        assert len(targets) == 6
        assert (targets[LEGS[odd].hip.name], targets[LEGS[odd].knee.name]) == step.odd
        for leg in LEGS:
            if leg.name != odd:
                assert (targets[leg.hip.name], targets[leg.knee.name]) == step.pushers
    assert m.phase == 'idle' and not m.recovering
    assert m.log[-1][1] == 'upright after 1 attempt(s)'


def test_retries_with_another_odd_leg_then_cooldown_then_again():
    cfg = CONFIG.recovery
    m = fall.RecoveryMachine(cfg, LEGS)
    total = cfg.attempt_duration()
    late = 0.02 * len(cfg.steps) * cfg.max_attempts      # each step starts at the next tick
    t_end = cfg.max_attempts * total + late
    commands = _run(m, lambda t: 'upside_down', t_end)
    assert len(commands) == cfg.max_attempts * len(cfg.steps)
    odd_legs = [m.odd_leg(k) for k in range(1, cfg.max_attempts + 1)]
    assert odd_legs == [('M1', 'M2', 'M3')[k % 3] for k in range(cfg.max_attempts)]
    first_push = [targets for _, targets in commands[1::len(cfg.steps)]]
    assert [min(leg.name for leg in LEGS if targets[leg.hip.name] == 0.0)
            for targets in first_push] == odd_legs       # the odd leg stays straight in 'push'
    assert m.phase == 'cooldown' and not m.recovering
    assert m.update(t_end + cfg.cooldown / 2, 'upside_down') is None
    assert m.update(t_end + cfg.cooldown + 0.1, 'upside_down') is not None
    assert m.recovering and m.attempt == 1


def test_tilted_alone_does_not_start_a_recovery():
    m = fall.RecoveryMachine(CONFIG.recovery, LEGS)
    assert _run(m, lambda t: 'tilted', 5.0) == []


def test_unknown_state_is_an_error():
    with pytest.raises(GurdyError, match='unknown fall state'):
        fall.RecoveryMachine(CONFIG.recovery, LEGS).update(0.0, 'sideways')


@pytest.mark.parametrize('path,value,message', [
    (('classifier', 'bounds_deg', 'on_side'), 20.0, 'tilted < on_side'),
    (('classifier', 'hysteresis_deg'), 50.0, 'hysteresis_deg'),
    (('recovery', 'fallen_states'), ['falling'], 'not one of'),
    (('recovery', 'steps', 0, 'duration'), 0, 'must be > 0'),
    (('recovery', 'steps', 1, 'odd'), {'upper': 0.0}, 'missing key lower'),
    (('recovery', 'max_attempts'), 0, 'max_attempts'),
])
def test_config_errors_name_the_key(path, value, message):
    with pytest.raises(GurdyError, match=message):
        fall.parse_fall_config(with_value(DATA, path, value), 'fall.yaml')


# ------------------------------------------------------------------------------ yaw joints
def test_yaw_joints_are_centred_while_recovering():
    legs = model_legs(yaw_joints=True)
    targets = fall.RecoveryMachine(CONFIG.recovery, legs).targets(0, attempt=1)
    assert len(targets) == 9
    assert all(targets[leg.yaw.name] == 0.0 for leg in legs)


# ------------------------------------------------------------------------------ odd leg choice
def _machine(odd_leg):
    import dataclasses
    return fall.RecoveryMachine(dataclasses.replace(CONFIG.recovery, odd_leg=odd_leg), LEGS)


@pytest.mark.parametrize('leg', ['M1', 'M2', 'M3'])
def test_lowest_odd_leg_is_the_side_the_body_leans_to(leg):
    # upside down (180 deg about x), then 20 deg more towards the leg's side: that side is lowest
    d = LEGS[leg].direction
    flipped = sim_math.quaternion_from_rpy(math.pi, 0.0, 0.0)
    world_dir = sim_math.rotate(flipped, (math.cos(d), math.sin(d), 0.0))
    axis = (-world_dir[1], world_dir[0])          # horizontal, across the leg's direction
    s = math.sin(math.radians(20) / 2)
    lean = (axis[0] * s, axis[1] * s, 0.0, math.cos(math.radians(20) / 2))
    q = sim_math.quaternion_multiply(lean, flipped)
    heights = _machine('lowest').leg_heights(q)
    assert min(heights, key=heights.get) == leg and heights[leg] < -0.3
    for choice, expected in (('lowest', leg), ('highest', max(heights, key=heights.get))):
        m = _machine(choice)
        m.update(0.0, 'upside_down', q)
        assert m.odd_leg() == expected
        order = [m.odd_leg(k) for k in (1, 2, 3)]
        assert sorted(order) == ['M1', 'M2', 'M3']      # the retries still take each leg once
        first = m.targets(1)                             # 'push': the odd leg stays straight
        assert (first[LEGS[expected].hip.name], first[LEGS[expected].knee.name]) == \
            CONFIG.recovery.steps[1].odd


def test_in_turn_or_no_orientation_starts_with_the_first_leg():
    q = sim_math.quaternion_from_rpy(math.pi, 0.3, 0.0)
    for m, orientation in ((_machine('in_turn'), q), (_machine('lowest'), None)):
        m.update(0.0, 'upside_down', orientation)
        assert [m.odd_leg(k) for k in (1, 2, 3)] == ['M1', 'M2', 'M3']


def test_unknown_odd_leg_choice_is_an_error():
    with pytest.raises(GurdyError, match='odd_leg'):
        fall.parse_fall_config(with_value(DATA, ('recovery', 'odd_leg'), 'random'), 'fall.yaml')
