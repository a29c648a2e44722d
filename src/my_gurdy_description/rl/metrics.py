"""How well a walk followed its command: numbers from a trajectory alone (no ROS, no simulator), so
the environment's evaluation (rl/evaluate.py) and a check through ROS (/gurdy/odom) compute them
the same way.

`walk_metrics(times, xy, yaw, command)`: times (s), planar base positions (x, y in the world, m),
yaw (rad, the heading, any wrapping) sampled together, and the command (vx, vy in base_link m/s,
wz rad/s) held throughout ->
  velocity        (vx, vy) m/s: the mean velocity in the robot's own frame (each displacement
                  turned into the heading at its start, summed, over the duration)
  speed_along     m/s: that velocity along the commanded direction (0 for a zero command)
  speed_error     |velocity - command| / |command| (the whole vector: too slow, too fast or off
                  to the side all count; |velocity| / 1 cm/s for a zero planar command)
  heading_drift   rad: the largest |yaw(t) - yaw(0) - wz t| over the trajectory
  duration        s

`summarise(rows, goal)`: the per-direction table and the pass/fail verdict of many episodes.
"""
import math

import numpy as np

ZERO_SPEED = 0.01   # m/s: a zero planar command's speed error is relative to this


def walk_metrics(times, xy, yaw, command):
    """See the module docstring."""
    t = np.asarray(times, np.float64)
    p = np.asarray(xy, np.float64).reshape(-1, 2)
    h = np.unwrap(np.asarray(yaw, np.float64))
    if not (len(t) == len(p) == len(h) >= 2):
        raise ValueError('walk_metrics: times, xy and yaw need the same length >= 2, got %d, %d, %d'
                         % (len(t), len(p), len(h)))
    duration = float(t[-1] - t[0])
    if not duration > 0:
        raise ValueError('walk_metrics: the times do not advance')
    d = np.diff(p, axis=0)
    c, s = np.cos(h[:-1]), np.sin(h[:-1])
    body = np.stack([c * d[:, 0] + s * d[:, 1], -s * d[:, 0] + c * d[:, 1]], axis=1)
    velocity = body.sum(axis=0) / duration
    cmd = np.array(command[:2], np.float64)
    wz = float(command[2]) if len(command) > 2 else 0.0
    speed = float(np.hypot(*cmd))
    along = float(velocity @ cmd / speed) if speed > 0 else 0.0
    error = float(np.hypot(*(velocity - cmd)) / (speed if speed > 0 else ZERO_SPEED))
    drift = float(np.max(np.abs(h - h[0] - wz * (t - t[0]))))
    return {'velocity': (float(velocity[0]), float(velocity[1])), 'speed_along': along,
            'speed_error': error, 'heading_drift': drift, 'duration': duration}


def direction_name(command):
    """forward, backward, left, right (the planar command's main axis) or turn/stand."""
    vx, vy = float(command[0]), float(command[1])
    if vx == 0 and vy == 0:
        return 'turn' if len(command) > 2 and command[2] else 'stand'
    if abs(vx) >= abs(vy):
        return 'forward' if vx > 0 else 'backward'
    return 'left' if vy > 0 else 'right'


def summarise(rows, goal):
    """rows: dicts of walk_metrics plus 'command' and 'fell' (bool); goal: speed_error,
    heading_drift (rad), fall_fraction (the most allowed) and min_speed (m/s along, the least).
    -> (table rows per direction, overall dict with 'passed' and the reasons it did not)."""
    table = []
    reasons = []
    order = ('forward', 'backward', 'left', 'right', 'turn', 'stand')
    names = sorted({direction_name(r['command']) for r in rows}, key=order.index)
    for name in names:
        group = [r for r in rows if direction_name(r['command']) == name]
        up = [r for r in group if not r['fell']] or group
        entry = {'direction': name, 'episodes': len(group),
                 'command_speed': float(np.mean([math.hypot(*r['command'][:2]) for r in group])),
                 'speed_along': float(np.mean([r['speed_along'] for r in up])),
                 'speed_error': float(np.mean([r['speed_error'] for r in up])),
                 'heading_drift': float(np.mean([r['heading_drift'] for r in up])),
                 'heading_drift_max': float(np.max([r['heading_drift'] for r in up])),
                 'fall_fraction': float(np.mean([bool(r['fell']) for r in group]))}
        table.append(entry)
        if entry['speed_error'] > goal['speed_error']:
            reasons.append('%s: speed error %.0f %% > %.0f %%' % (
                name, 100 * entry['speed_error'], 100 * goal['speed_error']))
        if entry['heading_drift'] > goal['heading_drift']:
            reasons.append('%s: heading drift %.1f deg > %.1f deg' % (
                name, math.degrees(entry['heading_drift']), math.degrees(goal['heading_drift'])))
        if goal.get('min_speed') and entry['speed_along'] < goal['min_speed']:
            reasons.append('%s: %.3f m/s < %.3f m/s' % (name, entry['speed_along'],
                                                        goal['min_speed']))
    falls = float(np.mean([bool(r['fell']) for r in rows])) if rows else 1.0
    if falls > goal['fall_fraction']:
        reasons.append('falls in %.0f %% of the episodes > %.0f %%' % (
            100 * falls, 100 * goal['fall_fraction']))
    return table, {'episodes': len(rows), 'fall_fraction': falls, 'passed': not reasons,
                   'reasons': reasons}
