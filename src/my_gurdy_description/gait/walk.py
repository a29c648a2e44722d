"""cmd_vel walking gaits, ROS-free (time injected): joint targets for a commanded body velocity.

WalkGait (the base model): a wave gait; in each cycle of `period` s every leg swings once, in
`order`, one at a time, for `swing_share` of the cycle (lifted by `lift`, moved outward along its
plane); in stance it moves inward at constant speed, pushing the body. Each leg's radial stride is
the commanded direction projected on the leg's plane (stride * cos(direction - leg direction))
scaled by the commanded speed over max_speed.

YawWalkGait (the yaw_joints variant): feet placed in 2-D by yaw + hip + knee (see its docstring).

Numbers: config/gait/walk.yaml (gait/walk_config.py); the legs: the robot's URDF (gait/legs.py).
"""
import math
from typing import Dict

from my_gurdy_description.errors import GurdyError
from my_gurdy_description.gait.ik import leg_angles, leg_ik
from my_gurdy_description.gait.walk_config import Stepping, WalkConfig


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
    """Joint targets of the base wave gait at a time for a commanded planar velocity."""

    def __init__(self, config: WalkConfig, legs):
        self.config, self.legs = config, legs
        self.order = legs.check_order(config.order, '%s gait.order' % config.source)
        self._stand = self._stand_pose(config.stand_radius, config.stand_height)

    def _stand_pose(self, radius, height) -> Dict[str, float]:
        out = {}
        for leg in self.legs:
            out[leg.hip.name], out[leg.knee.name] = leg_ik(leg, radius, height)
            if leg.yaw is not None and self.drives_yaw:
                out[leg.yaw.name] = 0.0
        return out

    drives_yaw = False

    @property
    def max_speed(self):
        return self.config.max_speed

    def joints(self):
        return list(self._stand)

    def clamp(self, vx, vy):
        """The linear command within the gait's max_speed (direction kept)."""
        speed, top = math.hypot(vx, vy), self.max_speed
        if speed > top:
            return vx * top / speed, vy * top / speed
        return vx, vy

    def stand(self) -> Dict[str, float]:
        return dict(self._stand)

    def leg_phase(self, leg, time):
        """(in_swing, progress 0..1 within the swing or the stance) of leg `leg` at `time`."""
        c = self.config
        return wave_phase(c.period, c.swing_share, self.order, leg, time)

    def foot(self, leg, time, vx, vy):
        """(radius, depth) of leg `leg`'s foot at `time` walking at (vx, vy) (clamped)."""
        c = self.config
        speed = math.hypot(vx, vy)
        a = 0.0 if speed == 0 else c.stride * min(1.0, speed / c.max_speed) * math.cos(
            math.atan2(vy, vx) - self.legs[leg].direction)
        return radial_foot(c, *self.leg_phase(leg, time), a)

    def targets(self, time, vx, vy, wz=0.0) -> Dict[str, float]:
        vx, vy = self.clamp(vx, vy)
        if vx == 0 and vy == 0:
            return self.stand()
        out = {}
        for leg in self.legs:
            out[leg.hip.name], out[leg.knee.name] = leg_ik(leg, *self.foot(leg.name, time, vx, vy))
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
    period. Feet (x, y, depth) become yaw + hip + knee angles (gait/ik.py leg_angles).

    Turning on the spot (no linear velocity) it steps as yaw_gait.turn says (stepping()): its
    own period, swing share and shift, the legs swinging in turn.ccw_order for a
    counter-clockwise turn and in the reverse sense round the body (same first leg) for a
    clockwise one.
    """
    drives_yaw = True

    def __init__(self, config: WalkConfig, legs):
        if config.yaw_gait is None:
            raise GurdyError('%s has no yaw_gait section (needed with yaw joints)' % config.source)
        if not legs.has_yaw:
            raise GurdyError('the yaw gait needs a yaw joint on every leg')
        self.config, self.legs, self.yaw = config, legs, config.yaw_gait
        where = '%s yaw_gait' % config.source
        self.order = legs.check_order(self.yaw.order, where + '.order')
        turn = self.yaw.turn
        self.turn = turn._replace(order=legs.check_order(turn.order, where + '.turn.ccw_order'))
        self._stand = self._stand_pose(self.yaw.stand_radius, self.yaw.stand_height)

    @property
    def max_speed(self):
        return self.yaw.max_speed

    def stepping(self, vx=0.0, vy=0.0, wz=0.0) -> Stepping:
        """Period, swing share, swing order and body shift for the command: the walking ones
        (the shift from slow_shift standing to shift at shift_speed and faster), or turning on the
        spot (no linear velocity) yaw_gait.turn's, its order reversed round the
        body after the first leg for a clockwise turn."""
        g = self.yaw
        if vx != 0 or vy != 0 or wz == 0:
            share = min(1.0, math.hypot(vx, vy) / g.shift_speed)
            return Stepping(g.period, g.swing_share, self.order,
                            g.slow_shift + share * (g.shift - g.slow_shift))
        turn = self.turn
        return turn if wz > 0 else turn._replace(order=turn.order[:1] + turn.order[:0:-1])

    def foot(self, leg, time, vx, vy, wz=0.0):
        """(x, y, depth) of leg `leg`'s foot in base_link at `time` for body velocity (vx, vy, wz)."""
        g = self.yaw
        step = self.stepping(vx, vy, wz)
        swing, s = wave_phase(step.period, step.swing_share, step.order, leg, time)
        k = s - 0.5 if swing else 0.5 - s        # stride share ahead of the neutral spot
        ts = step.period * (1.0 - step.swing_share)
        d, r = self.legs[leg].direction, g.stand_radius
        nx, ny = r * math.cos(d), r * math.sin(d)
        if abs(wz * ts) < 1e-9:
            x, y = nx + vx * ts * k, ny + vy * ts * k
        else:       # about the body's instantaneous centre of rotation: a rigid planar motion
            cx, cy = -vy / wz, vx / wz
            ca, sa = math.cos(wz * ts * k), math.sin(wz * ts * k)
            x = cx + ca * (nx - cx) - sa * (ny - cy)
            y = cy + sa * (nx - cx) + ca * (ny - cy)
        sx, sy = self.body_shift(time, vx, vy, wz)
        moving = vx != 0 or vy != 0 or wz != 0
        lift = g.lift * math.sin(math.pi * s) if swing and moving else 0.0
        return x + sx, y + sy, g.stand_height - lift

    def body_shift(self, time, vx=0.0, vy=0.0, wz=0.0):
        """(x, y) added to every foot for the command (vx, vy, wz): the stepping's `shift` m
        towards the leg in the air (the body moves away from it, over the other two feet), eased
        from one swinging leg to the next while all feet are down."""
        period, swing_share, order, shift = self.stepping(vx, vy, wz)
        if shift == 0:
            return 0.0, 0.0
        n = len(order)
        phi = (time / period) % 1.0 * n
        k = int(phi) % n
        u = phi - int(phi)                             # 0..1 within leg k's slot
        share = swing_share * n                        # swing share of the slot
        w = 0.0 if u <= share else 0.5 - 0.5 * math.cos(math.pi * (u - share) / (1.0 - share))
        a, b = self.legs[order[k]].direction, self.legs[order[(k + 1) % n]].direction
        return (shift * ((1 - w) * math.cos(a) + w * math.cos(b)),
                shift * ((1 - w) * math.sin(a) + w * math.sin(b)))

    def targets(self, time, vx, vy, wz=0.0) -> Dict[str, float]:
        vx, vy = self.clamp(vx, vy)
        if vx == 0 and vy == 0 and wz == 0:
            return self.stand()
        out = {}
        for leg in self.legs:
            (out[leg.yaw.name], out[leg.hip.name],
             out[leg.knee.name]) = leg_angles(leg, *self.foot(leg.name, time, vx, vy, wz))
        return out


def gait_for_legs(config: WalkConfig, legs):
    """YawWalkGait when every leg has a yaw joint (and the config a yaw_gait), else WalkGait."""
    if config.yaw_gait is not None and legs.has_yaw:
        return YawWalkGait(config, legs)
    return WalkGait(config, legs)


