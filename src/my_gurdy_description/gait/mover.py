"""Moves as data: the course's init and hop sequences, random targets and named poses.

A Move is a name and {joint: target rad}. `MovePlanner` turns the gait config (init steps, hop
phases, written per leg-map role or joint) and poses into Moves for a JointTable: generated targets
(hop, random) are clamped to
the joint limits and the clamped joints recorded; written targets (init steps, poses) must lie
within the limits (GurdyError otherwise). Randomness comes from an injected random.Random.
"""
import math
import random
from dataclasses import dataclass
from typing import Dict, List, Tuple

from my_gurdy_description.errors import GurdyError

MODES = ('init', 'hop', 'random', 'pose')


@dataclass(frozen=True)
class Move:
    name: str
    targets: Dict[str, float]
    clamped: Tuple[str, ...] = ()


class MovePlanner:
    """Builds Moves for `table` (JointTable) from a GaitConfig and {pose name: targets spec}."""

    def __init__(self, table, gait, poses=None):
        self.table = table
        self.gait = gait
        self.roles = table.roles()
        self.poses = dict(poses or {})
        for step in gait.init:
            self.expand(step.targets, '%s init step %s' % (gait.source, step.name))
        for name, spec in self.poses.items():
            self.expand(spec, 'pose %s' % name)

    def expand(self, spec, what, clamp=False):
        """{role or joint: rad} -> ({joint: rad}, clamped joints); roles first, joint names win."""
        targets = {}
        for key in sorted(spec, key=lambda k: k in self.table):
            if key in self.roles:
                targets.update({name: spec[key] for name in self.roles[key]})
            elif key in self.table:
                targets[key] = spec[key]
            else:
                raise GurdyError('%s: %s is neither a role (%s) nor a commanded joint'
                                 % (what, key, ', '.join(self.roles) or 'none: no legs'))
        if clamp:
            return self.table.clamp(targets)
        self.table.validate(targets, what)
        return targets, ()

    def _move(self, name, spec, what, clamp=False):
        targets, clamped = self.expand(spec, what, clamp)
        return Move(name, targets, clamped)

    def init(self) -> List[Move]:
        """The course's gurdy_init_pos_sequence."""
        return [self._move(s.name, s.targets, 'init step %s' % s.name) for s in self.gait.init]

    def angle_change(self, rng) -> float:
        low, high = self.gait.hop.angle_change_range
        return rng.uniform(low, high)

    def check_angle_change(self, c):
        low, high = self.gait.hop.angle_change_range
        if not (math.isfinite(c) and low <= c <= high):
            raise GurdyError('angle change %g is outside %g..%g' % (c, low, high))
        return c

    def hop(self, hops, c) -> List[Move]:
        """`hops` moves of the course's gurdy_hop with angle change `c` (rad)."""
        self.check_angle_change(c)
        if hops < 0:
            raise GurdyError('hops must be >= 0, got %d' % hops)
        base, phases = self.gait.hop.basic_angle, self.gait.hop.phases
        moves = []
        for i in range(hops):
            phase = phases[i % len(phases)]
            spec = {key: base + k * c for key, k in phase.items()}
            moves.append(self._move('hop_%d' % (i + 1), spec, 'hop phase %d' % (i % len(phases)),
                                    clamp=True))
        return moves

    def random(self, count, rng) -> List[Move]:
        """`count` moves to uniform targets within the limits (+-pi for unlimited joints)."""
        moves = []
        for i in range(count):
            targets = {}
            for joint in self.table.joints:
                low = joint.lower if math.isfinite(joint.lower) else -math.pi
                high = joint.upper if math.isfinite(joint.upper) else math.pi
                targets[joint.name] = rng.uniform(low, high)
            moves.append(Move('random_%d' % (i + 1), targets))
        return moves

    def pose(self, name) -> Move:
        if name not in self.poses:
            raise GurdyError('unknown pose %s (known: %s)' % (name, ', '.join(sorted(self.poses)) or 'none'))
        return self._move('pose_%s' % name, self.poses[name], 'pose %s' % name)

    def plan(self, mode, hops=None, angle_change=None, pose=None, rng=None, init=True, moves=None):
        """(moves, angle change used or None) for one run of `mode`; hop runs the init first
        unless init=False, as the course's loop does. None = the gait config's value."""
        rng = rng or random.Random()
        if mode == 'init':
            return self.init(), None
        if mode == 'hop':
            c = self.angle_change(rng) if angle_change is None else self.check_angle_change(angle_change)
            count = self.gait.hop.hops if hops is None else hops
            return (self.init() if init else []) + self.hop(count, c), c
        if mode == 'random':
            return self.random(self.gait.random_moves if moves is None else moves, rng), None
        if mode == 'pose':
            if not pose:
                raise GurdyError('mode pose needs a pose name (known: %s)' % ', '.join(sorted(self.poses)))
            return [self.pose(pose)], None
        raise GurdyError('unknown mode %s (one of %s)' % (mode, ', '.join(MODES)))
