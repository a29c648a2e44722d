"""gait/walk.py, the yaw_joints variant: YawWalkGait (foot placement in 2-D: yaw + hip + knee IK,
stance feet moving together at the body's velocity reversed, turning about the body centre, one
foot in the air at a time), the gait chosen from the robot's joints, and the heading / course
loops."""
import math

import pytest

from my_gurdy_description.gait import holds, ik, walk
from my_gurdy_description.gait.legs import model_legs
from my_gurdy_description.gait.walk_config import WALK_YAML, load_walk_config, parse_walk_config

CFG = load_walk_config()
LEGS = model_legs(yaw_joints=True)
GAIT = walk.YawWalkGait(CFG, LEGS)
YAW_JOINTS = LEGS.joints('yaw')


def feet(time, vx, vy, wz=0.0):
    targets = GAIT.targets(time, vx, vy, wz)
    return {leg.name: ik.foot_position(leg, targets[leg.hip.name], targets[leg.knee.name],
                                       targets[leg.yaw.name]) for leg in LEGS}


def test_gait_follows_the_robot_joints():
    assert isinstance(walk.gait_for_legs(CFG, LEGS), walk.YawWalkGait)
    base = walk.gait_for_legs(CFG, model_legs())
    assert type(base) is walk.WalkGait
    assert len(base.stand()) == 6 and len(GAIT.stand()) == 9


@pytest.mark.parametrize('leg', ['M1', 'M2', 'M3'])
@pytest.mark.parametrize('x,y', [(0.0, 0.0), (0.02, -0.01), (-0.015, 0.02)])
def test_leg_angles_round_trip(leg, x, y):
    d = LEGS[leg].direction
    r = CFG.yaw_gait.stand_radius
    target = (r * math.cos(d) + x, r * math.sin(d) + y, CFG.yaw_gait.stand_height)
    angles = ik.leg_angles(LEGS[leg], *target)
    assert ik.foot_position(LEGS[leg], angles[1], angles[2], angles[0]) == pytest.approx(
        target, abs=1e-6)


def test_one_foot_in_the_air_at_a_time():
    g = CFG.yaw_gait
    for k in range(200):
        t = 2 * g.period * k / 200
        lifted = [leg for leg, (_, _, depth) in feet(t, 0.05, 0.0).items()
                  if depth < g.stand_height - 1e-6]
        assert len(lifted) <= 1


def stance_samples(vx, vy, wz, samples=60):
    """(leg, t) of every foot on the ground at `samples` times of a period (and still at t+dt)."""
    step = GAIT.stepping(vx, vy, wz)
    for k in range(samples):
        t = step.period * k / samples
        for leg in LEGS.names:
            if not any(walk.wave_phase(step.period, step.swing_share, step.order, leg, u)[0]
                       for u in (t, t + 1e-4)):
                yield leg, t


def within_reach(name, x, y, depth):
    leg = LEGS[name]
    d = leg.direction
    hx, hy = x - leg.hip_radius * math.cos(d), y - leg.hip_radius * math.sin(d)
    z = depth + leg.hip_z
    return math.hypot(hx, hy) <= math.sqrt((ik.REACH_SHARE * (leg.upper + leg.lower)) ** 2 - z * z)


@pytest.mark.parametrize('vx,vy,wz', [(0.03, 0.0, 0.0), (-0.02, 0.025, 0.0), (0.0, 0.0, 0.4),
                                      (0.02, 0.0, -0.3), (0.0, -0.03, 0.2)])
def test_stance_feet_stay_put_on_the_ground(vx, vy, wz):
    """Over a short step every foot on the ground moves, in base_link, as a world-fixed point
    does when the body moves at (vx, vy, wz): -v - wz x p (the body shift is common to all feet
    and does not move the body in the world here, so it is taken out). Checked where the foot
    is within the leg's reach (the planner stops it at the reach otherwise: counted)."""
    g, dt = CFG.yaw_gait, 1e-4
    reach_limited = []
    for leg, t in stance_samples(vx, vy, wz):
        a, b = feet(t, vx, vy, wz), feet(t + dt, vx, vy, wz)
        (s0x, s0y), (s1x, s1y) = GAIT.body_shift(t, vx, vy, wz), GAIT.body_shift(t + dt, vx, vy, wz)
        if not all(within_reach(leg, *GAIT.foot(leg, u, vx, vy, wz)) for u in (t, t + dt)):
            reach_limited.append(t)
            continue
        (x0, y0, z0), (x1, y1, z1) = a[leg], b[leg]
        px, py = x0 - s0x, y0 - s0y
        assert z0 == pytest.approx(g.stand_height) and z1 == pytest.approx(g.stand_height)
        assert ((x1 - s1x) - px) / dt == pytest.approx(-vx + wz * py, abs=1e-3)
        assert ((y1 - s1y) - py) / dt == pytest.approx(-vy - wz * px, abs=1e-3)
    # the foot that has just landed, `shift` further out than its neutral spot (the body was
    # away from it), starts its stance at the leg's reach for a moment (until the body has
    # shifted away from the next leg: (1/3 - swing_share) of the period)
    assert len(reach_limited) <= 2, reach_limited


@pytest.mark.parametrize('direction', range(0, 360, 45))
def test_at_max_speed_few_stance_feet_are_beyond_reach(direction):
    """At yaw_gait.max_speed the stride (speed x stance time) plus the body shift takes a
    stance foot beyond the leg's reach (the foot then stops at the reach, and slips) in at most
    4 % of the stance samples (measured: 2.3-3.2 %; the foot that has just landed, until the
    body has shifted away from the next leg)."""
    a, top = math.radians(direction), CFG.yaw_gait.max_speed
    vx, vy = top * math.cos(a), top * math.sin(a)
    samples = list(stance_samples(vx, vy, 0.0, 100))
    out = sum(not within_reach(leg, *GAIT.foot(leg, t, vx, vy)) for leg, t in samples)
    assert out / len(samples) <= 0.04


def test_the_body_shift_grows_with_the_speed():
    g = CFG.yaw_gait
    assert GAIT.stepping().shift == g.slow_shift
    assert GAIT.stepping(0.0, -g.shift_speed / 2).shift == pytest.approx(
        (g.slow_shift + g.shift) / 2)
    assert GAIT.stepping(g.max_speed, 0.0).shift == g.shift


def test_stand_and_zero_command():
    stand = GAIT.stand()
    assert GAIT.targets(0.3, 0.0, 0.0, 0.0) == stand
    assert all(stand[j] == 0.0 for j in YAW_JOINTS)
    # the turn command alone moves the legs
    assert GAIT.targets(0.3, 0.0, 0.0, 0.3) != stand


def test_commands_are_clamped():
    vx, vy = GAIT.clamp(1.0, 0.0)
    assert (vx, vy) == (pytest.approx(CFG.yaw_gait.max_speed), 0.0)


@pytest.mark.parametrize('wz', [0.3, -0.3])
def test_turning_on_the_spot_steps_as_yaw_gait_turn(wz):
    """Turning on the spot: yaw_gait.turn's period and shift, the swing wave running round the
    body in the turn's sense (the legs' directions step by +120 deg counter-clockwise, -120 deg
    clockwise), one leg in the air at a time; walking, even while turning, steps as walking."""
    g, turn = CFG.yaw_gait, CFG.yaw_gait.turn
    step = GAIT.stepping(0.0, 0.0, wz)
    assert (step.period, step.swing_share, step.shift) == (turn.period, turn.swing_share, turn.shift)
    assert sorted(step.order) == sorted(LEGS.names) and step.order[0] == turn.order[0]
    for a, b in zip(step.order, step.order[1:] + step.order[:1]):
        step_deg = math.degrees(math.remainder(LEGS[b].direction - LEGS[a].direction, 2 * math.pi))
        assert step_deg == pytest.approx(120.0 if wz > 0 else -120.0)
    assert GAIT.stepping(0.06, 0.0, wz) == (g.period, g.swing_share, g.order, g.shift)
    assert GAIT.stepping(0.03, 0.0, wz) == GAIT.stepping(0.0, 0.03, 0.0)
    lifted = []
    for k in range(300):
        t = turn.period * k / 300
        up = [leg for leg, (_, _, depth) in feet(t, 0.0, 0.0, wz).items()
              if depth < g.stand_height - 1e-6]
        assert len(up) <= 1
        if up and (not lifted or lifted[-1] != up[0]):
            lifted.append(up[0])
    assert tuple(lifted) == step.order


@pytest.mark.parametrize('vx,wz', [(0.0, 0.4), (0.03, 0.0), (0.03, 0.4)])
def test_body_shift_towards_the_lifted_leg(vx, wz):
    step = GAIT.stepping(vx, 0.0, wz)
    for k in range(50):
        t = step.period * k / 50
        assert math.hypot(*GAIT.body_shift(t, vx, 0.0, wz)) <= step.shift + 1e-12
    # mid-swing of the first leg the feet are `shift` towards it
    d = LEGS[step.order[0]].direction
    assert GAIT.body_shift(0.5 * step.swing_share * step.period, vx, 0.0, wz) == pytest.approx(
        (step.shift * math.cos(d), step.shift * math.sin(d)))


@pytest.mark.parametrize('key,value,message', [
    ('ccw_order', ['M1', 'M2', 'M2'], 'ccw_order: must name every leg once'),
    ('swing_share', 0.4, 'at most 1/3'),
])
def test_turn_config_errors(key, value, message):
    import copy
    from my_gurdy_description.gait.config import read_yaml
    data = copy.deepcopy(read_yaml(WALK_YAML))
    data['yaw_gait']['turn'][key] = value
    with pytest.raises(walk.GurdyError, match=message):
        parse_walk_config(data, 'walk.yaml')


def test_heading_hold_integral_takes_out_a_steady_yaw_drift():
    """A body that yaws at -0.08 rad/s by itself and turns at only 40 % of the commanded rate:
    the proportional loop alone settles 0.2 rad off, the PI loop (integral gain = gain^2 / 4 by
    default) comes back to the start heading."""
    def settle(hold):
        yaw = 0.0
        for k in range(3000):
            rate = hold.rate(0.02 * k, yaw, 0.0)
            yaw += 0.02 * (0.4 * rate - 0.08)
        return yaw
    assert holds.HeadingHold(1.0, 0.5).integral_gain == pytest.approx(0.25)
    assert settle(holds.HeadingHold(1.0, 0.5, integral_gain=0.0)) == pytest.approx(-0.2, abs=1e-3)
    assert settle(holds.HeadingHold(1.0, 0.5)) == pytest.approx(0.0, abs=1e-3)
    # the integral is bounded by max_rate: a drift the loop cannot match leaves it there
    hold = holds.HeadingHold(1.0, 0.5)
    hold.rate(0.0, 0.0, 0.0)
    for k in range(1, 2000):
        assert hold.rate(0.02 * k, -1.0, 0.0) == pytest.approx(0.5)
    assert hold.integral == pytest.approx(0.5)


def test_heading_hold_turns_back_to_the_start_heading():
    hold = holds.HeadingHold(1.0, 0.5)
    assert hold.rate(0.0, 0.2, 0.0) == 0.0                     # the reference is set here
    assert hold.rate(1.0, 0.3, 0.0) == pytest.approx(-0.1)     # yawed left: turn right
    assert hold.rate(2.0, 1.5, 0.0) == pytest.approx(-0.5)     # capped
    # a commanded turn moves the reference: following it exactly needs no correction
    hold.reset()
    hold.rate(0.0, 0.0, 0.2)
    assert hold.rate(1.0, 0.2, 0.2) == pytest.approx(0.2)


@pytest.mark.parametrize('gain_error', [0.6, 1.4])
def test_velocity_hold_reaches_the_commanded_velocity(gain_error):
    """A body that travels at 60 % (or 140 %) of what the gait is sent, 10 deg right of it: the
    command sent is scaled and turned until the body travels as commanded."""
    hold = holds.VelocityHold(0.5, 1.8, 0.065)
    x = y = 0.0
    bias = math.radians(-10)
    for k in range(2000):
        t = 0.02 * k
        ux, uy = hold.command(t, x, y, 0.3, 0.03, 0.0)
        heading, speed = 0.3 + math.atan2(uy, ux) + bias, gain_error * math.hypot(ux, uy)
        x += 0.02 * speed * math.cos(heading)
        y += 0.02 * speed * math.sin(heading)
    assert math.hypot(ux, uy) * gain_error == pytest.approx(0.03, rel=0.01)
    assert math.atan2(uy, ux) == pytest.approx(-bias, abs=math.radians(1))


def test_velocity_hold_stops_at_max_speed():
    hold = holds.VelocityHold(0.5, 1.8, 0.065)
    for k in range(2000):                  # a body that does not move at all
        ux, uy = hold.command(0.02 * k, 0.0, 0.0, 0.0, 0.03, 0.0)
    assert math.hypot(ux, uy) == pytest.approx(0.065)
    assert abs(hold.factor) * 0.03 <= 0.065 + 1e-9      # no wind-up beyond the limit
    hold.reset()
    assert hold.command(0.0, 0.0, 0.0, 0.0, 0.03, 0.0) == (0.03, 0.0)


def test_no_yaw_gait_section_is_a_clear_error():
    import dataclasses
    with pytest.raises(walk.GurdyError, match='yaw_gait'):
        walk.YawWalkGait(dataclasses.replace(CFG, yaw_gait=None), LEGS)
