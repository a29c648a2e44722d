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
from typing import Dict, Tuple

from my_gurdy_description.errors import GurdyError
from my_gurdy_description.gait.config import CONFIG_DIR, _Reader, read_yaml

WALK_YAML = CONFIG_DIR / 'walk.yaml'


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

    def joints(self, leg):
        n = leg.lstrip('M')
        return self.upper_joint.format(n=n), self.lower_joint.format(n=n)


def parse_walk_config(data, source='<dict>'):
    top = _Reader(data, source)
    legs = top.sub('legs')
    if not isinstance(legs.data, dict) or len(legs.data) < 3:
        raise GurdyError('%s: expected three or more legs' % legs.where)
    kin, gait, lim = top.sub('kinematics'), top.sub('gait'), top.sub('limits')
    order = tuple(str(v) for v in gait.list('order'))
    if sorted(order) != sorted(legs.data):
        raise GurdyError('%s.order: must name every leg once, got %r' % (gait.where, list(order)))
    share = gait.number('swing_share', positive=True)
    if share * len(order) > 1.0 + 1e-9:
        raise GurdyError('%s.swing_share: at most 1/%d (one leg in the air at a time), got %r'
                         % (gait.where, len(order), share))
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
        timeout=lim.number('timeout', positive=True))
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
        phi = (time / c.period - c.order.index(leg) / len(c.order)) % 1.0
        if phi < c.swing_share:
            return True, phi / c.swing_share
        return False, (phi - c.swing_share) / (1.0 - c.swing_share)

    def foot(self, leg, time, vx, vy):
        """(radius, depth) of `leg`'s foot at `time` walking at (vx, vy) (clamped)."""
        c = self.config
        speed = math.hypot(vx, vy)
        a = 0.0 if speed == 0 else c.stride * min(1.0, speed / c.max_speed) * math.cos(
            math.atan2(vy, vx) - c.legs[leg])
        swing, s = self.leg_phase(leg, time)
        if swing:       # from inward (-a/2) to outward (+a/2), lifted on a sine arc
            return (c.stand_radius + a * (s - 0.5) if a else c.stand_radius,
                    c.stand_height - c.lift * math.sin(math.pi * s) * (1 if a else 0))
        return c.stand_radius + a * (0.5 - s), c.stand_height

    def targets(self, time, vx, vy, wz=0.0) -> Dict[str, float]:
        vx, vy, _ = self.clamp(vx, vy, wz)
        if vx == 0 and vy == 0:
            return self.stand()
        out = {}
        for leg in self.config.legs:
            upper, lower = self.config.joints(leg)
            out[upper], out[lower] = leg_ik(self.config, *self.foot(leg, time, vx, vy))
        return out
