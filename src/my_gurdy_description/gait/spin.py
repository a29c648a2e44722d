"""Turning the base model on the spot, ROS-free (time injected): config/gait/walk.yaml `base_turn`.

The base model's legs swing only in their own planes, yet its wave gait turns the body: with
every foot striding radially by the same amount, the wave of swinging legs running round the body
one way turns it the other way (foot slip, like a wave motor). The rate it reaches is not
proportional to anything we command (it depends on stride and period, not monotonically), so the
rate is closed-loop on the measured yaw (gait/holds.py TurnHold).
"""
from dataclasses import dataclass
from typing import Dict, Tuple

from my_gurdy_description.gait.config import _Reader, read_yaml
from my_gurdy_description.gait.holds import TurnHold
from my_gurdy_description.gait.ik import leg_ik
from my_gurdy_description.gait.walk import radial_foot, wave_phase
from my_gurdy_description.gait.walk_config import WALK_YAML, WalkConfig, leg_order


@dataclass(frozen=True)
class TurnConfig:
    stride: float               # m, radial stride of every foot
    period: float               # s per cycle
    ccw_order: Tuple[str, ...]  # swing order turning the body counter-clockwise (+z)
    band: float                 # rad: hysteresis of the on/off rate loop
    max_lead: float             # rad: most the reference heading runs ahead of the body


def parse_turn_config(data, source='<dict>'):
    turn = _Reader(data, source).sub('base_turn')
    return TurnConfig(stride=turn.number('stride', positive=True),
                      period=turn.number('period', positive=True),
                      ccw_order=leg_order(turn, 'ccw_order'),
                      band=turn.number('band', positive=True),
                      max_lead=turn.number('max_lead', positive=True))


def load_turn_config(path=WALK_YAML):
    return parse_turn_config(read_yaml(path), str(path))


class SpinGait:
    """The base wave gait (stand pose, swing share, lift of WalkConfig) with the same radial stride
    for every leg and the swing order of the turning sense."""

    def __init__(self, config: WalkConfig, turn: TurnConfig, legs):
        self.config, self.turn, self.legs = config, turn, legs
        self.ccw = legs.check_order(turn.ccw_order, '%s base_turn.ccw_order' % config.source)

    def order(self, sense):
        return self.ccw if sense > 0 else tuple(reversed(self.ccw))

    def foot(self, leg, time, sense):
        """(radius, depth) of leg `leg`'s foot at `time` turning in `sense` (+1 / -1)."""
        c = self.config
        swing, s = wave_phase(self.turn.period, c.swing_share, self.order(sense), leg, time)
        return radial_foot(c, swing, s, self.turn.stride)

    def targets(self, time, sense) -> Dict[str, float]:
        out = {}
        for leg in self.legs:
            out[leg.hip.name], out[leg.knee.name] = leg_ik(leg, *self.foot(leg.name, time, sense))
        return out


class SpinTurner:
    """The base model's turn on the spot: SpinGait driven by TurnHold on the measured yaw. Time
    injected; the spin gait's own clock runs only while it turns."""

    def __init__(self, config: WalkConfig, turn: TurnConfig, legs, stand):
        self.spin, self.hold = SpinGait(config, turn, legs), TurnHold(turn.band, turn.max_lead)
        self.stand = stand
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
