"""Commanded versus measured joint angles over sim time (matplotlib, Agg), with the base tilt below.

One panel per joint (upper legs left, lower legs right, as the joint names sort), the commanded
value a step line (what the mover sent, clamped to the limits as the controller does), the
measured one from joint_states; moves shaded alternately; a last panel with the tilt and the 30 deg
upright line.
"""
import math

import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt   # noqa: E402  (after choosing the backend)
import numpy as np   # noqa: E402

from my_gurdy_description.record.stats import UPRIGHT_DEG, tilts_deg   # noqa: E402

COMMANDED, MEASURED = '#d62728', '#1f77b4'


def _shade_moves(ax, recording, t0):
    for i, move in enumerate(recording.moves):
        if i % 2:
            ax.axvspan(move.start - t0, move.start + move.duration - t0, color='0.92', lw=0)


def write_plot(recording, path, title='Gurdy: commanded vs measured joint angles'):
    t, q = recording.joints_array()
    start, end = recording.session or (t[0], t[-1])
    t0, lead, t_end = start, 0.2, end + 0.3
    names = recording.joint_names
    columns = 2
    rows = math.ceil(len(names) / columns)
    fig = plt.figure(figsize=(11, 2.1 * rows + 2.4), dpi=100)
    grid = fig.add_gridspec(rows + 1, columns, height_ratios=[1] * rows + [0.9], hspace=0.45)
    order = sorted(names, key=lambda n: (not n.startswith('head_'), n))     # hips, then knees
    keep = (t >= t0 - lead) & (t <= t_end)
    for k, name in enumerate(order):
        ax = fig.add_subplot(grid[k % rows, k // rows])
        _shade_moves(ax, recording, t0)
        ct, cv = recording.commanded(name)
        if len(ct):
            ct, cv = np.append(ct, t_end), np.append(cv, cv[-1])
            ax.step(ct - t0, cv, where='post', color=COMMANDED, lw=1.4, label='commanded')
        ax.plot(t[keep] - t0, q[keep, names.index(name)], color=MEASURED, lw=1.2, label='measured')
        ax.set_xlim(-lead, t_end - t0)
        ax.set_title(name, fontsize=9)
        ax.set_ylabel('rad', fontsize=8)
        ax.tick_params(labelsize=8)
        ax.grid(alpha=0.3)
        if k == 0:
            ax.legend(fontsize=8, loc='upper right')
    ax = fig.add_subplot(grid[rows, :])
    bt, _, bquat = recording.base_arrays()
    inside = (bt >= t0 - lead) & (bt <= t_end)
    _shade_moves(ax, recording, t0)
    ax.plot(bt[inside] - t0, tilts_deg(bquat[inside]), color='#2ca02c', lw=1.2, label='base tilt')
    ax.axhline(UPRIGHT_DEG, color='0.4', ls='--', lw=1, label='%.0f deg' % UPRIGHT_DEG)
    ax.set_xlim(-lead, t_end - t0)
    ax.set_ylim(0, max(UPRIGHT_DEG * 1.5, ax.get_ylim()[1]))
    for move in recording.moves:          # the move names along the top of the tilt panel
        ax.text(move.start - t0, 0.97, move.name.replace('init_', 'init ').replace('hop_', 'hop '),
                transform=ax.get_xaxis_transform(), rotation=90, va='top', ha='left', fontsize=6,
                color='0.35')
    ax.set_ylabel('deg', fontsize=8)
    ax.set_xlabel('sim time (s) from the first move', fontsize=9)
    ax.tick_params(labelsize=8)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc='upper left', bbox_to_anchor=(1.005, 1.0))
    fig.suptitle(title, fontsize=11)
    fig.savefig(path, bbox_inches='tight')
    plt.close(fig)
    return path
