"""The numbers of a run (ROS-free): moves, time per move, upright share, distance, real-time factor.

`run_stats(recording)` reads a Recording's session (sim start..end of the mover): the base poses
sampled inside it give the upright share (tilt below UPRIGHT_DEG), the last one whether Gurdy ended
upside down (tilt above UPSIDE_DOWN_DEG), the first and last the distance travelled (base xy).
"""
import math
from dataclasses import dataclass
from typing import List, Optional

import numpy as np

from my_gurdy_description.sim_math import tilt_from_quaternion

UPRIGHT_DEG = 30.0          # "upright": tilt < 30 deg
UPSIDE_DOWN_DEG = 90.0      # body z axis pointing below the horizon
GOAL_MOVE_TIME = 0.5        # s sim, the most a move of a hop session should take
GOAL_UPRIGHT = 0.95         # share of the time


@dataclass
class RunStats:
    moves_done: int
    moves_arrived: int
    move_mean: Optional[float]        # s sim, arrived moves
    move_max: Optional[float]
    samples: int                      # base poses inside the session
    sample_rate: Optional[float]      # Hz sim
    upright_share: Optional[float]
    max_tilt_deg: Optional[float]
    final_tilt_deg: Optional[float]
    distance_xy: Optional[float]      # m, start to end of the session
    path_xy: Optional[float]          # m, along the sampled path
    sim_duration: Optional[float]
    wall_duration: Optional[float]

    @property
    def upside_down(self):
        return self.final_tilt_deg is not None and self.final_tilt_deg > UPSIDE_DOWN_DEG

    @property
    def real_time_factor(self):
        if not self.sim_duration or not self.wall_duration:
            return None
        return self.sim_duration / self.wall_duration

    @property
    def all_arrived(self):
        return self.moves_done > 0 and self.moves_arrived == self.moves_done

    def checks(self):
        """[(check text, met or not)]: what a good hop session does."""
        return [
            ('every move arrived', self.all_arrived),
            ('every move <= %.1f s sim' % GOAL_MOVE_TIME,
             self.move_max is not None and self.all_arrived and self.move_max <= GOAL_MOVE_TIME),
            ('upright >= %.0f %% of the time' % (100 * GOAL_UPRIGHT),
             self.upright_share is not None and self.upright_share >= GOAL_UPRIGHT),
            ('not upside down at the end', self.final_tilt_deg is not None and not self.upside_down),
        ]

    def lines(self) -> List[str]:
        def num(value, fmt, unit=''):
            return 'n/a' if value is None else (fmt % value) + unit
        out = ['moves: %d done, %d arrived, %d not arrived'
               % (self.moves_done, self.moves_arrived, self.moves_done - self.moves_arrived),
               'time per move (arrived, sim): mean %s, max %s'
               % (num(self.move_mean, '%.3f', ' s'), num(self.move_max, '%.3f', ' s')),
               'upright (tilt < %.0f deg): %s of %d poses sampled at %s; max tilt %s'
               % (UPRIGHT_DEG, num(None if self.upright_share is None else 100 * self.upright_share,
                                   '%.1f', ' %'),
                  self.samples, num(self.sample_rate, '%.0f', ' Hz sim'),
                  num(self.max_tilt_deg, '%.1f', ' deg')),
               'end: tilt %s, %s' % (num(self.final_tilt_deg, '%.1f', ' deg'),
                                     'UPSIDE DOWN' if self.upside_down else 'not upside down'),
               'distance travelled (base xy): %s start to end, %s along the path'
               % (num(self.distance_xy, '%.3f', ' m'), num(self.path_xy, '%.3f', ' m')),
               'sim time %s in %s wall: real-time factor %s'
               % (num(self.sim_duration, '%.2f', ' s'), num(self.wall_duration, '%.2f', ' s'),
                  num(self.real_time_factor, '%.2f'))]
        out.append('checks: ' + '; '.join('%s: %s' % (text, 'yes' if ok else 'NO')
                                          for text, ok in self.checks()))
        return out


def tilts_deg(quats):
    return np.array([math.degrees(tilt_from_quaternion(q)) for q in quats])


def run_stats(recording) -> RunStats:
    moves = recording.moves
    times = [m.duration for m in moves if m.arrived]
    t, pos, quat = recording.base_arrays()
    start, end = recording.session or ((t[0], t[-1]) if len(t) else (0.0, 0.0))
    inside = (t >= start) & (t <= end)
    t, pos, quat = t[inside], pos[inside], quat[inside]
    tilt = tilts_deg(quat)
    n = len(t)
    steps = np.diff(pos[:, :2], axis=0) if n > 1 else np.zeros((0, 2))
    wall = recording.wall
    return RunStats(
        moves_done=len(moves), moves_arrived=len(times),
        move_mean=float(np.mean(times)) if times else None,
        move_max=float(np.max(times)) if times else None,
        samples=n,
        sample_rate=(n - 1) / (t[-1] - t[0]) if n > 1 and t[-1] > t[0] else None,
        upright_share=float(np.mean(tilt < UPRIGHT_DEG)) if n else None,
        max_tilt_deg=float(tilt.max()) if n else None,
        final_tilt_deg=float(tilt[-1]) if n else None,
        distance_xy=float(np.linalg.norm(pos[-1, :2] - pos[0, :2])) if n else None,
        path_xy=float(np.linalg.norm(steps, axis=1).sum()) if n > 1 else None,
        sim_duration=(end - start) if recording.session else None,
        wall_duration=(wall[1] - wall[0]) if wall else None)
