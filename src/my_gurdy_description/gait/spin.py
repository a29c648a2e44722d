"""Turning the base model on the spot, ROS-free (time injected): config/gait/walk.yaml `base_turn`.

The base model's legs swing only in their own planes, yet its wave gait turns the body: with
every foot striding radially by the same amount, the wave of swinging legs running round the body
one way turns it the other way (foot slip, like a wave motor; measured by bench/walk.py). The
rate it reaches is not proportional to anything we command (it depends on stride and period, not
monotonically), so the rate is closed-loop: TurnHold integrates the commanded yaw rate into a
reference heading and turns (in the commanded sense) while the measured yaw (odom) lags it by more
than `band`, and stands while it is more than `band` ahead; the reference leads by at most
`max_lead` (a body that cannot keep up does not build up a debt).
"""
import math
from dataclasses import dataclass
from typing import Dict, Tuple

from my_gurdy_description.angles import shortest_angular_distance
from my_gurdy_description.gait.config import _Reader, read_yaml
from my_gurdy_description.gait.walk import (WALK_YAML, WalkConfig, leg_ik, leg_order, radial_foot,
                                            wave_phase)


@dataclass(frozen=True)
class TurnConfig:
    stride: float               # m, radial stride of every foot
    period: float               # s per cycle
    ccw_order: Tuple[str, ...]  # swing order turning the body counter-clockwise (+z)
    band: float                 # rad: hysteresis of the on/off rate loop
    max_lead: float             # rad: most the reference heading runs ahead of the body


def parse_turn_config(data, legs, source='<dict>'):
    turn = _Reader(data, source).sub('base_turn')
    order = leg_order(turn, legs, 'ccw_order')
    return TurnConfig(stride=turn.number('stride', positive=True),
                      period=turn.number('period', positive=True), ccw_order=order,
                      band=turn.number('band', positive=True),
                      max_lead=turn.number('max_lead', positive=True))


def load_turn_config(legs, path=WALK_YAML):
    return parse_turn_config(read_yaml(path), legs, str(path))


class SpinGait:
    """The base wave gait (stand pose, swing share, lift of WalkConfig) with the same radial stride
    for every leg and the swing order of the turning sense."""

    def __init__(self, config: WalkConfig, turn: TurnConfig):
        self.config, self.turn = config, turn

    def order(self, sense):
        return self.turn.ccw_order if sense > 0 else tuple(reversed(self.turn.ccw_order))

    def foot(self, leg, time, sense):
        """(radius, depth) of `leg`'s foot at `time` turning in `sense` (+1 / -1)."""
        c = self.config
        swing, s = wave_phase(self.turn.period, c.swing_share, self.order(sense), leg, time)
        return radial_foot(c, swing, s, self.turn.stride)

    def targets(self, time, sense) -> Dict[str, float]:
        out = {}
        for leg in self.config.legs:
            upper, lower = self.config.joints(leg)
            out[upper], out[lower] = leg_ik(self.config, *self.foot(leg, time, sense))
        return out


class TurnHold:
    """On/off yaw-rate loop (time injected): update() says whether to turn now (+1 / -1) or stand
    (0) so that the measured yaw follows the integral of the commanded rate. `lead` is how far
    (rad, in the commanded sense) that integral is ahead of the body, at most max_lead."""

    def __init__(self, band, max_lead):
        self.band, self.max_lead = band, max_lead
        self.reset()

    def reset(self):
        self.lead = self.last_time = self.last_yaw = self.sense = None
        self.turning = False

    def update(self, time, yaw, wz):
        if yaw is None or wz == 0:
            self.reset()
            return 0
        sense = 1 if wz > 0 else -1
        if self.lead is not None and sense != self.sense:
            self.reset()                                          # a new turn the other way
        self.sense = sense
        if self.lead is None:
            self.lead, self.last_time, self.last_yaw = 0.0, time, yaw
        turned = shortest_angular_distance(self.last_yaw, yaw)     # small per update: no wrap issue
        self.lead = min(self.max_lead, self.lead + sense * (wz * max(0.0, time - self.last_time)
                                                            - turned))
        self.last_time, self.last_yaw = time, yaw
        if self.turning and self.lead < -self.band:
            self.turning = False
        elif not self.turning and self.lead > self.band:
            self.turning = True
        return sense if self.turning else 0


class SpinTurner:
    """The base model's turn on the spot: SpinGait driven by TurnHold on the measured yaw. Time
    injected; the spin gait's own clock runs only while it turns."""

    def __init__(self, config: WalkConfig, turn: TurnConfig, stand):
        self.spin, self.hold, self.stand = SpinGait(config, turn), TurnHold(turn.band, turn.max_lead), stand
        self.reset()

    def reset(self):
        self.hold.reset()
        self.spin_time, self.last_time = 0.0, None

    def targets(self, time, yaw, wz) -> Dict[str, float]:
        """Joint targets turning at `wz` (rad/s) given the body's yaw now (None: stand)."""
        dt = 0.0 if self.last_time is None else max(0.0, time - self.last_time)
        self.last_time = time
        sense = self.hold.update(time, yaw, wz)
        if not sense:
            return self.stand()
        self.spin_time += dt
        return self.spin.targets(self.spin_time, sense)
