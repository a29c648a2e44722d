"""The walking gaits' numbers: config/gait/walk.yaml (the base model's wave gait `gait`, its turn on
the spot `base_turn`, the yaw_joints variant's `yaw_gait`). The robot itself (legs, directions,
link lengths, joint names and limits) comes from its URDF (gait/legs.py), not from here.
"""
from dataclasses import dataclass
from typing import NamedTuple, Optional, Tuple

from my_gurdy_description.errors import GurdyError
from my_gurdy_description.gait.config import CONFIG_DIR, _Reader, read_yaml

WALK_YAML = CONFIG_DIR / 'walk.yaml'


class Stepping(NamedTuple):
    """The stepping of a wave gait in one mode (walking, turning on the spot)."""
    period: float
    swing_share: float
    order: Tuple[str, ...]
    shift: float


@dataclass(frozen=True)
class YawGaitConfig:
    """The yaw_gait section: the 2-D wave gait of the yaw_joints variant and its loops."""
    period: float
    swing_share: float
    order: Tuple[str, ...]
    lift: float
    stand_radius: float
    stand_height: float
    shift: float                        # at shift_speed and above
    slow_shift: float                   # standing still; in between in proportion to the speed
    shift_speed: float
    max_speed: float
    turn: Stepping                      # turning on the spot (order: counter-clockwise)
    heading_gain: float
    max_heading_rate: float
    velocity_gain: float
    velocity_window: float


@dataclass(frozen=True)
class WalkConfig:
    """The base model's wave gait (section `gait`) and the yaw gait (None without it)."""
    period: float
    swing_share: float
    order: Tuple[str, ...]
    stand_radius: float
    stand_height: float
    lift: float
    stride: float
    max_speed: float
    yaw_gait: Optional[YawGaitConfig] = None
    source: str = '<dict>'


def leg_order(section, key='order'):
    """section[key] as a tuple of distinct leg names (checked against the robot's legs later)."""
    order = tuple(str(v) for v in section.list(key))
    if len(set(order)) != len(order):
        raise GurdyError('%s.%s: must name every leg once, got %r' % (section.where, key, list(order)))
    return order


def parse_order(gait, key='order'):
    """(swing order, swing share) of a gait section: one leg in the air at a time."""
    order = leg_order(gait, key)
    share = gait.number('swing_share', positive=True)
    if share * len(order) > 1.0 + 1e-9:
        raise GurdyError('%s.swing_share: at most 1/%d (one leg in the air at a time), got %r'
                         % (gait.where, len(order), share))
    return order, share


def _parse_yaw_gait(top):
    if 'yaw_gait' not in top.data:
        return None
    gait = top.sub('yaw_gait')
    order, share = parse_order(gait)
    turn = gait.sub('turn')
    turn_order, turn_share = parse_order(turn, 'ccw_order')
    return YawGaitConfig(
        period=gait.number('period', positive=True), swing_share=share, order=order,
        lift=gait.number('lift'), stand_radius=gait.number('stand_radius', positive=True),
        stand_height=gait.number('stand_height', positive=True),
        shift=gait.number('shift'), slow_shift=gait.number('slow_shift'),
        shift_speed=gait.number('shift_speed', positive=True), max_speed=gait.number('max_speed', positive=True),
        turn=Stepping(turn.number('period', positive=True), turn_share, turn_order,
                      turn.number('shift')),
        heading_gain=gait.number('heading_gain'),
        max_heading_rate=gait.number('max_heading_rate', positive=True),
        velocity_gain=gait.number('velocity_gain'),
        velocity_window=gait.number('velocity_window', positive=True))


def parse_walk_config(data, source='<dict>'):
    top = _Reader(data, source)
    gait = top.sub('gait')
    order, share = parse_order(gait)
    return WalkConfig(
        period=gait.number('period', positive=True), swing_share=share, order=order,
        stand_radius=gait.number('stand_radius', positive=True),
        stand_height=gait.number('stand_height', positive=True),
        lift=gait.number('lift'), stride=gait.number('stride'),
        max_speed=gait.number('max_speed', positive=True), yaw_gait=_parse_yaw_gait(top),
        source=source)


def load_walk_config(path=WALK_YAML):
    return parse_walk_config(read_yaml(path), str(path))
