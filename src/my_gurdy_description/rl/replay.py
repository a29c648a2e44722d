"""A policy in the environment under a cmd_vel script, as the policy controller sees it: the
reference a deployment through ROS is compared with (gurdy_policy.launch,
control/policy_controller.py).

A script is [(sim time s since the controller started, (vx, vy, wz)), ...]: each command is sent
from its time on. The controller stands settle_seconds, then at every policy tick k (time
settle_seconds + k / policy_rate) limits the command in force (control/cmd_vel.py: velocity
bounds narrowed to the training ranges, acceleration limits) and acts on it; run() gives the
environment the same limited command at each step (randomisation off: the world users run).
"""
import numpy as np

from ..control.cmd_vel import limit_all


def command_at(script, time):
    """The script's command in force at `time` (zeros before the first)."""
    current = (0.0, 0.0, 0.0)
    for start, command in script:
        if time >= start - 1e-9:
            current = tuple(float(c) for c in command)
    return current


def limited_commands(limits, script, config, steps):
    """The command the controller acts on at each of `steps` policy ticks."""
    dt = 1.0 / config['policy_rate']
    last, out = (0.0, 0.0, 0.0), []
    for k in range(steps):
        wanted = command_at(script, config['settle_seconds'] + k * dt)
        last = limit_all(limits, wanted, last, dt)
        out.append(last)
    return out


def run(env, policy, commands, seed=0):
    """Step `env` (a GurdyWalkEnv) with `policy` for len(commands) steps, commands[k] in the
    k-th observation: (observations, actions, base positions after each step, fall states)."""
    obs, info = env.reset(seed=seed, options={'command': commands[0]})
    observations, actions, positions, states = [], [], [], []
    for k in range(len(commands)):
        if k + 1 < len(commands):
            env.command = tuple(commands[k + 1])
        action = policy.act(obs)
        observations.append(obs)
        actions.append(action)
        obs, _, _, _, info = env.step(action)
        positions.append(env.robot.base_pose()[0])
        states.append(info['fall_state'])
    return np.array(observations), np.array(actions), np.array(positions), states
