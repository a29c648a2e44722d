"""cmd_vel walking, ROS-free (time injected): config/gait/walk.yaml.

A wave gait: in each cycle of `period` s every leg swings once, in `order`, one at a time, for
`swing_share` of the cycle (lifted by `lift`, moved outward along its plane); in stance it
moves inward at constant speed, pushing the body. Each leg's radial stride is the commanded
direction projected on the leg's plane (stride * cos(direction - leg direction)) scaled by the
commanded speed over max_speed: legs ahead reach out and pull, legs behind push. Foot targets
(radius from the head's axis, height below base_link) become hip / knee angles by two-link IK.
"""
import math
from dataclasses import dataclass
from typing import Dict, NamedTuple, Optional, Tuple

from my_gurdy_description.angles import normalize_angle
from my_gurdy_description.errors import GurdyError
from my_gurdy_description.gait.config import CONFIG_DIR, _Reader, read_yaml

WALK_YAML = CONFIG_DIR / 'walk.yaml'
REACH_SHARE = 0.98           # yaw gait: feet no further from the hip than this share of the leg


@dataclass(frozen=True)
class WalkConfig:
    legs: Dict[str, float]              # 'M1' -> direction (rad)
    upper_joint: str
    lower_joint: str
    hip_radius: float
    hip_z: float
    upper: float
    lower: float
    period: float
    swing_share: float
    order: Tuple[str, ...]
    stand_radius: float
    stand_height: float
    lift: float
    stride: float
    max_speed: float
    max_yaw_rate: float
    timeout: float
    yaw_joint: Optional[str] = None
    yaw_gait: Optional['YawGaitConfig'] = None

    def joints(self, leg):
        n = leg.lstrip('M')
        return self.upper_joint.format(n=n), self.lower_joint.format(n=n)

    def yaw_joint_of(self, leg):
        return self.yaw_joint.format(n=leg.lstrip('M'))


@dataclass(frozen=True)
class YawGaitConfig:
    """The yaw_gait section: the 2-D wave gait of the yaw_joints variant."""
    period: float
    swing_share: float
    order: Tuple[str, ...]
    lift: float
    stand_radius: float
    stand_height: float
    shift: float
    yaw_limit: float
    heading_gain: float
    max_heading_rate: float
    max_speed: float
    course_gain: float
    max_course_correction: float
    course_window: float
    turn: 'Stepping'                    # turning on the spot (order: counter-clockwise)


class Stepping(NamedTuple):
    """The stepping of the yaw gait in one mode (walking, turning on the spot)."""
    period: float
    swing_share: float
    order: Tuple[str, ...]
    shift: float


def leg_order(section, legs, key='order'):
    """section[key] as a tuple of leg names, GurdyError unless it names every leg once."""
    order = tuple(str(v) for v in section.list(key))
    if sorted(order) != sorted(legs):
        raise GurdyError('%s.%s: must name every leg once, got %r'
                         % (section.where, key, list(order)))
    return order


def _parse_order(gait, legs, key='order'):
    """(swing order, swing share) of a gait section: one leg in the air at a time."""
    order = leg_order(gait, legs, key)
    share = gait.number('swing_share', positive=True)
    if share * len(order) > 1.0 + 1e-9:
        raise GurdyError('%s.swing_share: at most 1/%d (one leg in the air at a time), got %r'
                         % (gait.where, len(order), share))
    return order, share


def _parse_yaw_gait(top, legs):
    if 'yaw_gait' not in top.data:
        return None, None
    gait = top.sub('yaw_gait')
    order, share = _parse_order(gait, legs)
    turn = gait.sub('turn')
    turn_order, turn_share = _parse_order(turn, legs, 'ccw_order')
    return str(top.get('yaw_joint')), YawGaitConfig(
        period=gait.number('period', positive=True), swing_share=share, order=order,
        lift=gait.number('lift'), stand_radius=gait.number('stand_radius', positive=True),
        stand_height=gait.number('stand_height', positive=True),
        shift=gait.number('shift'), yaw_limit=gait.number('yaw_limit', positive=True),
        heading_gain=gait.number('heading_gain'),
        max_heading_rate=gait.number('max_heading_rate', positive=True),
        max_speed=gait.number('max_speed', positive=True),
        course_gain=gait.number('course_gain'),
        max_course_correction=gait.number('max_course_correction', positive=True),
        course_window=gait.number('course_window', positive=True),
        turn=Stepping(turn.number('period', positive=True), turn_share, turn_order,
                      turn.number('shift')))


def parse_walk_config(data, source='<dict>'):
    top = _Reader(data, source)
    legs = top.sub('legs')
    if not isinstance(legs.data, dict) or len(legs.data) < 3:
        raise GurdyError('%s: expected three or more legs' % legs.where)
    kin, gait, lim = top.sub('kinematics'), top.sub('gait'), top.sub('limits')
    order, share = _parse_order(gait, legs.data)
    yaw_joint, yaw_gait = _parse_yaw_gait(top, legs.data)
    cfg = WalkConfig(
        legs={str(k): math.radians(legs.number(k)) for k in legs.data},
        upper_joint=str(top.get('upper_joint')), lower_joint=str(top.get('lower_joint')),
        hip_radius=kin.number('hip_radius'), hip_z=kin.number('hip_z'),
        upper=kin.number('upper', positive=True), lower=kin.number('lower', positive=True),
        period=gait.number('period', positive=True), swing_share=share, order=order,
        stand_radius=gait.number('stand_radius', positive=True),
        stand_height=gait.number('stand_height', positive=True),
        lift=gait.number('lift'), stride=gait.number('stride'),
        max_speed=lim.number('max_speed', positive=True),
        max_yaw_rate=lim.number('max_yaw_rate', positive=True),
        timeout=lim.number('timeout', positive=True), yaw_joint=yaw_joint, yaw_gait=yaw_gait)
    leg_ik(cfg, cfg.stand_radius, cfg.stand_height)       # the stand pose must be reachable
    return cfg


def load_walk_config(path=WALK_YAML):
    return parse_walk_config(read_yaml(path), str(path))


def leg_ik(cfg, radius, depth):
    """(hip, knee) angles putting the foot at `radius` from the head's axis and `depth` below
    base_link, knee bent outward-up (the stand pose's branch). GurdyError if out of reach."""
    x, z = radius - cfg.hip_radius, depth + cfg.hip_z        # from the hip: out, down
    d2 = x * x + z * z
    c = (d2 - cfg.upper ** 2 - cfg.lower ** 2) / (2 * cfg.upper * cfg.lower)
    if not -1.0 <= c <= 1.0:
        raise GurdyError('foot at radius %.3f m, depth %.3f m is out of reach' % (radius, depth))
    bend = math.acos(c)                                      # knee bend (>= 0)
    # foot direction from the hip, measured from straight down towards outward
    phi = math.atan2(x, z)
    alpha = math.atan2(cfg.lower * math.sin(bend), cfg.upper + cfg.lower * math.cos(bend))
    theta1 = phi + alpha                                     # upper leg from down, outward
    return -theta1, -bend


def wave_phase(period, swing_share, order, leg, time):
    """(in_swing, progress 0..1 within the swing or the stance) of `leg` at `time` in a wave
    gait: leg k of `order` starts its swing at k / len(order) of each `period`."""
    phi = (time / period - order.index(leg) / len(order)) % 1.0
    if phi < swing_share:
        return True, phi / swing_share
    return False, (phi - swing_share) / (1.0 - swing_share)


def radial_foot(cfg, swing, s, stride):
    """(radius, depth) of a foot striding `stride` m along its leg's plane at progress `s` of its
    swing (from inward, -stride/2, to outward, lifted on a sine arc) or of its stance (back
    inward at constant speed, pushing the body); stride 0 stands."""
    if swing:
        lift = cfg.lift * math.sin(math.pi * s) if stride else 0.0
        return cfg.stand_radius + stride * (s - 0.5), cfg.stand_height - lift
    return cfg.stand_radius + stride * (0.5 - s), cfg.stand_height


class WalkGait:
    """Joint targets of the wave gait at a time for a commanded planar velocity."""

    def __init__(self, config: WalkConfig):
        self.config = config

    def clamp(self, vx, vy, wz):
        """The command within the limits (direction kept)."""
        c = self.config
        speed = math.hypot(vx, vy)
        if speed > c.max_speed:
            vx, vy = vx * c.max_speed / speed, vy * c.max_speed / speed
        return vx, vy, max(-c.max_yaw_rate, min(c.max_yaw_rate, wz))

    def stand(self) -> Dict[str, float]:
        c = self.config
        hip, knee = leg_ik(c, c.stand_radius, c.stand_height)
        out = {}
        for leg in c.legs:
            upper, lower = c.joints(leg)
            out[upper], out[lower] = hip, knee
        return out

    def leg_phase(self, leg, time):
        """(in_swing, progress 0..1 within the swing or the stance) of `leg` at `time`."""
        c = self.config
        return wave_phase(c.period, c.swing_share, c.order, leg, time)

    def foot(self, leg, time, vx, vy):
        """(radius, depth) of `leg`'s foot at `time` walking at (vx, vy) (clamped)."""
        c = self.config
        speed = math.hypot(vx, vy)
        a = 0.0 if speed == 0 else c.stride * min(1.0, speed / c.max_speed) * math.cos(
            math.atan2(vy, vx) - c.legs[leg])
        return radial_foot(c, *self.leg_phase(leg, time), a)

    def targets(self, time, vx, vy, wz=0.0) -> Dict[str, float]:
        vx, vy, _ = self.clamp(vx, vy, wz)
        if vx == 0 and vy == 0:
            return self.stand()
        out = {}
        for leg in self.config.legs:
            upper, lower = self.config.joints(leg)
            out[upper], out[lower] = leg_ik(self.config, *self.foot(leg, time, vx, vy))
        return out


class YawWalkGait(WalkGait):
    """The 2-D wave gait of the yaw_joints variant (config yaw_gait).

    Each foot has a neutral spot (stand_radius along its leg's direction, base_link frame). In
    stance (1 - swing_share of the period, Ts s) every foot on the ground moves as a ground
    point seen from a body moving at (v, wz): -v - wz x p (about the body's instantaneous centre
    of rotation; a turn on the spot rotates the feet about the body centre): the feet stay put
    and the body moves. Before a foot lifts, all feet move `shift` towards it (the body away
    from it, over the other two), so the lifted foot carries and drags less. In swing the foot
    lifts and goes forward over the same stride (v Ts, turned by wz Ts) in swing_share of the
    period. Feet (x, y, depth) become yaw + hip + knee angles: the yaw turns the leg's plane at
    the hip onto the foot, the two-link IK reaches out along it.

    Turning on the spot (no linear velocity) it steps as yaw_gait.turn says (stepping()): its
    own period, swing share and shift, the legs swinging in turn.ccw_order for a
    counter-clockwise turn and in the reverse sense round the body (same first leg) for a
    clockwise one: with the swing wave against the turn the stance feet keep the body further
    from the line of the two feet on the ground, the lifted foot carries more and drags, and the
    turn is slow (bench/walk.py).
    """

    def __init__(self, config: WalkConfig):
        if config.yaw_gait is None:
            raise GurdyError('the walk config has no yaw_gait section (needed with yaw joints)')
        super().__init__(config)
        self.yaw = config.yaw_gait

    def clamp(self, vx, vy, wz):
        """The command within the limits (direction kept; yaw_gait.max_speed)."""
        speed, top = math.hypot(vx, vy), self.yaw.max_speed
        if speed > top:
            vx, vy = vx * top / speed, vy * top / speed
        c = self.config
        return vx, vy, max(-c.max_yaw_rate, min(c.max_yaw_rate, wz))

    def stand(self) -> Dict[str, float]:
        c = self.config
        hip, knee = leg_ik(c, self.yaw.stand_radius, self.yaw.stand_height)
        out = {}
        for leg in c.legs:
            upper, lower = c.joints(leg)
            out[upper], out[lower], out[c.yaw_joint_of(leg)] = hip, knee, 0.0
        return out

    def stepping(self, vx=0.0, vy=0.0, wz=0.0) -> Stepping:
        """Period, swing share, swing order and body shift for the command: the walking ones,
        or turning on the spot (no linear velocity) yaw_gait.turn's, its order reversed round the
        body after the first leg for a clockwise turn."""
        g = self.yaw
        if vx != 0 or vy != 0 or wz == 0:
            return Stepping(g.period, g.swing_share, g.order, g.shift)
        turn = g.turn
        return turn if wz > 0 else turn._replace(order=turn.order[:1] + turn.order[:0:-1])

    def foot(self, leg, time, vx, vy, wz=0.0):
        """(x, y, depth) of `leg`'s foot in base_link at `time` for body velocity (vx, vy, wz)."""
        c, g = self.config, self.yaw
        step = self.stepping(vx, vy, wz)
        swing, s = wave_phase(step.period, step.swing_share, step.order, leg, time)
        k = s - 0.5 if swing else 0.5 - s        # stride share ahead of the neutral spot
        ts = step.period * (1.0 - step.swing_share)
        d, r = c.legs[leg], g.stand_radius
        nx, ny = r * math.cos(d), r * math.sin(d)
        if abs(wz * ts) < 1e-9:
            x, y = nx + vx * ts * k, ny + vy * ts * k
        else:       # about the body's instantaneous centre of rotation: a rigid planar motion
            cx, cy = -vy / wz, vx / wz
            ca, sa = math.cos(wz * ts * k), math.sin(wz * ts * k)
            x = cx + ca * (nx - cx) - sa * (ny - cy)
            y = cy + sa * (nx - cx) + ca * (ny - cy)
        sx, sy = self.body_shift(time, vx, vy, wz)
        x, y = x + sx, y + sy
        moving = vx != 0 or vy != 0 or wz != 0
        lift = g.lift * math.sin(math.pi * s) if swing and moving else 0.0
        return x, y, g.stand_height - lift

    def body_shift(self, time, vx=0.0, vy=0.0, wz=0.0):
        """(x, y) added to every foot for the command (vx, vy, wz): the stepping's `shift` m
        towards the leg in the air (the body moves away from it, over the other two feet), eased
        from one swinging leg to the next while all feet are down."""
        legs = self.config.legs
        period, swing_share, order, shift = self.stepping(vx, vy, wz)
        if shift == 0:
            return 0.0, 0.0
        n = len(order)
        phi = (time / period) % 1.0 * n
        k = int(phi) % n
        u = phi - int(phi)                             # 0..1 within leg k's slot
        share = swing_share * n                        # swing share of the slot
        w = 0.0 if u <= share else 0.5 - 0.5 * math.cos(math.pi * (u - share) / (1.0 - share))
        a, b = legs[order[k]], legs[order[(k + 1) % n]]
        return (shift * ((1 - w) * math.cos(a) + w * math.cos(b)),
                shift * ((1 - w) * math.sin(a) + w * math.sin(b)))

    def leg_angles(self, leg, x, y, depth):
        """(yaw, hip, knee) putting `leg`'s foot at (x, y, depth) in base_link."""
        c = self.config
        d = c.legs[leg]
        hx, hy = x - c.hip_radius * math.cos(d), y - c.hip_radius * math.sin(d)
        # beyond the yaw joint's range: the leg stops at its limit (as the controller would)
        limit = self.yaw.yaw_limit
        yaw = max(-limit, min(limit, normalize_angle(math.atan2(hy, hx) - d)))
        # beyond reach (a long stride plus the body shift): the foot as far out as the leg goes
        z = depth + c.hip_z
        reach = math.sqrt(max(0.0, (REACH_SHARE * (c.upper + c.lower)) ** 2 - z * z))
        hip, knee = leg_ik(c, c.hip_radius + min(reach, math.hypot(hx, hy)), depth)
        return yaw, hip, knee

    def targets(self, time, vx, vy, wz=0.0) -> Dict[str, float]:
        vx, vy, wz = self.clamp(vx, vy, wz)
        if vx == 0 and vy == 0 and wz == 0:
            return self.stand()
        out = {}
        for leg in self.config.legs:
            upper, lower = self.config.joints(leg)
            yaw, out[upper], out[lower] = self.leg_angles(leg, *self.foot(leg, time, vx, vy, wz))
            out[self.config.yaw_joint_of(leg)] = yaw
        return out


class HeadingHold:
    """Closed-loop heading (time injected): the body's yaw (odom / IMU) should follow the
    integral of the commanded yaw rate from when walking started; the returned yaw rate command
    adds a PI correction of the error, at most max_heading_rate: heading_gain * error plus the
    integral of integral_gain * error (itself at most max_heading_rate).

    The integral takes out the steady yaw error a proportional loop leaves: the walking wave
    yaws the body one way and the gait turns weakly against its swing wave, so with the gain
    alone the heading settled 10-27 deg off. integral_gain defaults to gain ** 2 / 4, which makes
    the loop on the yaw (an integrator of the commanded rate) critically damped.
    """

    def __init__(self, gain, max_rate, integral_gain=None):
        self.gain, self.max_rate = gain, max_rate
        self.integral_gain = gain * gain / 4.0 if integral_gain is None else integral_gain
        self.reset()

    def reset(self):
        self.reference = self.last_time = None
        self.integral, self.error = 0.0, 0.0

    def rate(self, time, yaw, wz):
        if yaw is None or self.gain == 0:
            return wz
        if self.reference is None:
            self.reference, self.last_time = yaw, time
        dt = max(0.0, time - self.last_time)
        self.reference = normalize_angle(self.reference + wz * dt)
        self.last_time = time
        # the integral of the error up to the previous call (rectangles), then this error
        limit = self.max_rate
        self.integral = max(-limit, min(limit, self.integral + self.integral_gain * self.error * dt))
        self.error = normalize_angle(self.reference - yaw)
        extra = self.gain * self.error + self.integral
        return wz + max(-limit, min(limit, extra))


class CourseHold:
    """Closed-loop course (time injected): the direction the body actually travels (base
    position over the last `window` s, in the body's frame) against the commanded direction; the
    commanded direction is turned by the integral of the error (gain 1/s, at most max_correction
    rad), which takes out the gait's steady sideways bias."""

    def __init__(self, gain, max_correction, window):
        self.gain, self.max_correction, self.window = gain, max_correction, window
        self.reset()

    def reset(self):
        self.samples, self.correction, self.last_time = [], 0.0, None

    def command(self, time, x, y, yaw, vx, vy):
        """(vx, vy) to send for the commanded (vx, vy) (body frame) given the base pose."""
        if self.gain == 0 or (vx == 0 and vy == 0) or x is None:
            return vx, vy
        self.samples.append((time, x, y))
        while self.samples and self.samples[0][0] < time - self.window:
            self.samples.pop(0)
        t0, x0, y0 = self.samples[0]
        dt = 0.0 if self.last_time is None else max(0.0, time - self.last_time)
        self.last_time = time
        if time - t0 >= 0.5 * self.window and math.hypot(x - x0, y - y0) > 1e-4:
            error = normalize_angle(math.atan2(y - y0, x - x0) - yaw - math.atan2(vy, vx))
            limit = self.max_correction
            self.correction = max(-limit, min(limit, self.correction - self.gain * error * dt))
        c, s = math.cos(self.correction), math.sin(self.correction)
        return c * vx - s * vy, s * vx + c * vy


def gait_for_joints(config: WalkConfig, joint_names):
    """YawWalkGait when the robot has every leg's yaw joint (and the config a yaw_gait), else
    the base WalkGait."""
    names = set(joint_names)
    if config.yaw_gait is not None and all(config.yaw_joint_of(leg) in names for leg in config.legs):
        return YawWalkGait(config)
    return WalkGait(config)
