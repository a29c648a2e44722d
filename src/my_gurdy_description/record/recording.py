"""What a run of Gurdy recorded, as plain data (ROS-free): joint readings, base poses, commands, moves.

Every sample is stamped with sim time (s). Runs are kept as rosbags: record/bag.py reads one into
a Recording, so the pictures can be made again from a bag without running the simulation.
"""
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Tuple

import numpy as np


@dataclass
class MoveRecord:
    """One mover move: name, sim start time, duration (s) and whether every joint arrived."""
    name: str
    start: float
    duration: float
    arrived: bool


@dataclass
class Recording:
    joint_names: List[str]
    limits: Dict[str, Tuple[float, float]] = field(default_factory=dict)   # joint -> (lower, upper)
    joint_t: List[float] = field(default_factory=list)
    joint_q: List[List[float]] = field(default_factory=list)              # per sample, joint_names order
    base_t: List[float] = field(default_factory=list)
    base_pos: List[Tuple[float, float, float]] = field(default_factory=list)
    base_quat: List[Tuple[float, float, float, float]] = field(default_factory=list)   # x, y, z, w
    commands: List[Tuple[float, Dict[str, float]]] = field(default_factory=list)      # every send
    moves: List[MoveRecord] = field(default_factory=list)
    session: Optional[Tuple[float, float]] = None     # sim (start, end) of the mover session
    wall: Optional[Tuple[float, float]] = None        # wall (start, end) of the mover session
    info: Dict[str, object] = field(default_factory=dict)

    # --- adding (the ROS recorder calls these from its callbacks) -------------------------------
    def add_joints(self, t, positions):
        """positions: {joint: rad}; joints of joint_names that are missing are NaN."""
        self.joint_t.append(float(t))
        self.joint_q.append([float(positions.get(n, float('nan'))) for n in self.joint_names])

    def add_base(self, t, pos, quat):
        self.base_t.append(float(t))
        self.base_pos.append(tuple(float(v) for v in pos))
        self.base_quat.append(tuple(float(v) for v in quat))

    def add_command(self, t, targets):
        self.commands.append((float(t), {k: float(v) for k, v in targets.items()}))

    # --- reading ---------------------------------------------------------------------------------
    def joints_array(self):
        """(t[N], q[N, joints]) as numpy arrays."""
        return np.asarray(self.joint_t, float), np.asarray(self.joint_q, float).reshape(-1, len(self.joint_names))

    def base_arrays(self):
        """(t[N], pos[N, 3], quat[N, 4])."""
        return (np.asarray(self.base_t, float), np.asarray(self.base_pos, float).reshape(-1, 3),
                np.asarray(self.base_quat, float).reshape(-1, 4))

    def commanded(self, joint):
        """(t[K], value[K]) of what was sent to `joint`, clamped to its limits as the controller does."""
        lower, upper = self.limits.get(joint, (-np.inf, np.inf))
        pts = [(t, min(max(targets[joint], lower), upper)) for t, targets in self.commands
               if joint in targets]
        arr = np.asarray(pts, float).reshape(-1, 2)
        return arr[:, 0], arr[:, 1]

    def move_starts(self):
        """Sim times at which the sent targets changed (a new move began), in order."""
        starts, last = [], None
        for t, targets in self.commands:
            if targets != last:
                starts.append(t)
                last = targets
        return starts

    def move_at(self, t):
        """The MoveRecord running at sim time t (the last one started), or None."""
        current = None
        for move in self.moves:
            if move.start <= t:
                current = move
        return current
