"""The RobotHW of one pybullet body: the controllers' joint handles on the physics.

Actuation (gazebo_ros_control's DefaultRobotHWSim, noetic):
  effort    -> EffortJointSaturationHandle: min_eff = -effort_limit, max_eff = +effort_limit;
               pos < lower: min_eff = 0, pos > upper: max_eff = 0; vel < -velocity_limit:
               min_eff = 0, vel > velocity_limit: max_eff = 0; command saturated to
               [min_eff, max_eff] (a NaN command applies 0). Applied with ONE
               setJointMotorControlArray(TORQUE_CONTROL) per step; JointData.effort = applied value.
  position  -> PositionJointSaturationHandle (command clamped to the limits and to
               prev_cmd +- velocity_limit * dt), then set kinematically every step
               (resetJointState, as Gazebo's Joint::SetPosition): the joint *is* at the command.
  velocity  -> command clamped to +-velocity_limit, VELOCITY_CONTROL with max force effort_limit
               (Gazebo ODE: joint "vel" + "fmax" params).
  none      -> a passive joint (no transmission).
"""
import math

import pybullet as p

from ..control.hardware import RobotHW
from .handles import SensorReader


class PybulletHW(RobotHW):
    """The RobotHW of one pybullet body: read() and write() as gazebo_ros_control's readSim /
    writeSim (see the module docstring for the limits applied)."""

    def __init__(self, robot, joints, time_step):
        super().__init__(joints)
        self._robot = robot
        self.time_step = time_step
        order = list(self.joints.values())
        self._all = order
        self._effort = [j for j in order if j.interface == 'effort']
        self._position = [j for j in order if j.interface == 'position']
        self._velocity = [j for j in order if j.interface == 'velocity']
        self._prev_pos_cmd = {j.name: None for j in self._position}
        self.sensors = SensorReader(robot, self)
        self.bind()

    def bind(self):
        """(Re)read the pybullet body id and joint indices (after a world rebuild)."""
        r = self._robot
        self._body, self._cid = r.body_id, r.client
        self._all_idx = [r.joint_index[j.name] for j in self._all]
        self._effort_idx = [r.joint_index[j.name] for j in self._effort]
        self._position_idx = [r.joint_index[j.name] for j in self._position]
        self._velocity_idx = [r.joint_index[j.name] for j in self._velocity]
        self._forces = [0.0] * len(self._effort)

    def reset(self):
        """Forget the position handles' previous commands and the applied efforts."""
        for name in self._prev_pos_cmd:
            self._prev_pos_cmd[name] = None
        for j in self._all:
            j.effort = 0.0
        self.sensors.reset()

    def read(self):
        """Every non-fixed joint's position (unwrapped: pybullet's raw joint coordinate) and
        velocity, with one getJointStates call; then the active sensor handles."""
        self.sensors.read()
        if not self._all_idx:
            return
        states = p.getJointStates(self._body, self._all_idx, physicsClientId=self._cid)
        for j, s in zip(self._all, states):
            j.position = s[0]
            j.velocity = s[1]

    def write(self):
        """Apply every actuated joint's command for the next physics step."""
        if self._effort:
            forces = self._forces
            for k, j in enumerate(self._effort):
                hi = j.effort_limit
                lo = -hi
                pos = j.position
                if pos < j.lower:
                    lo = 0.0
                elif pos > j.upper:
                    hi = 0.0
                vel = j.velocity
                vmax = j.velocity_limit
                if vel < -vmax:
                    lo = 0.0
                elif vel > vmax:
                    hi = 0.0
                cmd = j.command
                if cmd < lo:
                    cmd = lo
                elif cmd > hi:
                    cmd = hi
                elif cmd != cmd:          # NaN: never reaches the physics
                    cmd = 0.0
                j.effort = cmd
                forces[k] = cmd
            p.setJointMotorControlArray(self._body, self._effort_idx, p.TORQUE_CONTROL,
                                        forces=forces, physicsClientId=self._cid)
        if self._position:
            self._write_position()
        if self._velocity:
            self._write_velocity()

    def _write_position(self):
        targets = []
        for j in self._position:
            prev = self._prev_pos_cmd[j.name]
            if prev is None:
                prev = j.position
            lo, hi = j.lower, j.upper
            if not j.has_position_limits:
                lo, hi = -math.inf, math.inf
            if math.isfinite(j.velocity_limit):
                delta = j.velocity_limit * self.time_step
                lo, hi = max(prev - delta, lo), min(prev + delta, hi)
            cmd = j.command
            cmd = prev if cmd != cmd else min(max(cmd, lo), hi)
            self._prev_pos_cmd[j.name] = cmd
            j.effort = 0.0
            targets.append([cmd])
        p.resetJointStatesMultiDof(self._body, self._position_idx, targetValues=targets,
                                   targetVelocities=[[0.0]] * len(targets),
                                   physicsClientId=self._cid)

    def _write_velocity(self):
        targets, forces = [], []
        for j in self._velocity:
            cmd = j.command
            cmd = 0.0 if cmd != cmd else min(max(cmd, -j.velocity_limit), j.velocity_limit)
            targets.append(cmd)
            force = j.effort_limit if math.isfinite(j.effort_limit) else 1e9
            forces.append(force)
            j.effort = 0.0
        p.setJointMotorControlArray(self._body, self._velocity_idx, p.VELOCITY_CONTROL,
                                    targetVelocities=targets, forces=forces,
                                    physicsClientId=self._cid)
