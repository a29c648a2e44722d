"""The RobotHW of one pybullet body: the controllers' joint handles on the physics.

Actuation (gazebo_ros_control's DefaultRobotHWSim, noetic):
  effort    -> EffortJointSaturationHandle: min_eff = -effort_limit, max_eff = +effort_limit;
               pos < lower: min_eff = 0, pos > upper: max_eff = 0; vel < -velocity_limit:
               min_eff = 0, vel > velocity_limit: max_eff = 0; command saturated to
               [min_eff, max_eff] (a NaN command applies 0), in control.bank's arrays for
               every effort joint of the robot at once. Applied with ONE
               setJointMotorControlArray(TORQUE_CONTROL) per step; JointData.effort = applied value.
  position  -> PositionJointSaturationHandle (command clamped to the limits and to
               prev_cmd +- velocity_limit * dt), then set kinematically every step
               (resetJointState, as Gazebo's Joint::SetPosition): the joint *is* at the command.
  velocity  -> command clamped to +-velocity_limit, VELOCITY_CONTROL with max force effort_limit
               (Gazebo ODE: joint "vel" + "fmax" params).
  none      -> a passive joint (no transmission).
"""
import math
import weakref

import pybullet as p

from ..control import bank
from ..control.hardware import JointData, RobotHW
from .guard import MIN_JOINT_SPEED, joint_speed_bound
from .handles import SensorReader


class BankJoint(JointData):
    """An effort joint whose state and command live in its physics client's ControlBank columns (the
    JointData interface; reads and writes go to the arrays the vectorised update uses)."""

    def __init__(self, joint, control_bank, column):
        for f in ('name', 'type', 'lower', 'upper', 'effort_limit', 'velocity_limit', 'interface',
                  'hold_position'):
            object.__setattr__(self, f, getattr(joint, f))
        object.__setattr__(self, '_bank', control_bank)
        object.__setattr__(self, '_column', column)
        self.position, self.velocity = joint.position, joint.velocity
        self.effort, self.command = joint.effort, joint.command

    def _field(row):
        def get(self):
            return float(self._bank.J[row, self._column])

        def put(self, value):
            self._bank.J[row, self._column] = value
        return property(get, put)

    position = _field(bank.J_POS)
    velocity = _field(bank.J_VEL)
    effort = _field(bank.J_EFFORT)
    command = _field(bank.J_CMD)
    del _field


class PybulletHW(RobotHW):
    """The RobotHW of one pybullet body: read() and write() as gazebo_ros_control's readSim /
    writeSim (see the module docstring for the limits applied). Its effort joints are columns of
    the ControlBank shared by every robot of its physics client (`bank`, `bank_columns`; made by
    the first robot's hardware): the saturation runs there, over arrays, and the position
    controllers bound to these joints take the bank's slots (control/backends.py)."""

    def __init__(self, robot, joints, time_step):
        effort = [j for j in joints if j.interface == 'effort']
        self.bank = control_bank = bank.shared_bank(robot.client)
        self.bank_columns = control_bank.add_robot(effort)
        handles = {j.name: BankJoint(j, control_bank, self.bank_columns.column[j.name])
                   for j in effort}
        super().__init__([handles.get(j.name, j) for j in joints])
        # weak: robot -> hw -> robot would be a reference cycle, and a deleted model's whole
        # description would wait for the cyclic GC (~9 KiB of memory per spawn/delete cycle)
        robot = weakref.proxy(robot)
        self._robot = robot
        self.time_step = time_step
        order = list(self.joints.values())
        self._effort = [j for j in order if j.interface == 'effort']
        self._position = [j for j in order if j.interface == 'position']
        self._velocity = [j for j in order if j.interface == 'velocity']
        self._plain = [j for j in order if j.interface != 'effort']
        self._all = self._effort + self._plain        # read order: the bank's columns first
        self._prev_pos_cmd = {j.name: None for j in self._position}
        self.sensors = SensorReader(robot, self)
        self.bind()
        # the guard's bounds (sim/guard.py), URDF joint order as robot.moving_joints, and the
        # square of the smallest one, which read() tests the sum of squared speeds against
        by_name = {j.name: joint_speed_bound(j.velocity_limit) for j in order}
        self.speed_bounds = [by_name.get(name, MIN_JOINT_SPEED) for name in robot.moving_joints]
        self._speed_bound2 = min(self.speed_bounds, default=MIN_JOINT_SPEED) ** 2

    def release(self):
        """The model is deleted: its columns and slots go back to the bank."""
        self.bank.remove_robot(self.bank_columns)

    def bind(self):
        """(Re)read the pybullet body id and joint indices (after a world rebuild)."""
        r = self._robot
        self._body, self._cid = r.body_id, r.client
        self._all_idx = [r.joint_index[j.name] for j in self._all]
        self._effort_idx = [r.joint_index[j.name] for j in self._effort]
        self._position_idx = [r.joint_index[j.name] for j in self._position]
        self._velocity_idx = [r.joint_index[j.name] for j in self._velocity]

    @property
    def read_indices(self):
        """The pybullet joint indices read() reads, in its order."""
        return list(self._all_idx)

    @property
    def effort_indices(self):
        """The pybullet joint indices of write()'s torque write, in its order."""
        return list(self._effort_idx)

    def reset(self):
        """Forget the position handles' previous commands and the applied efforts."""
        for name in self._prev_pos_cmd:
            self._prev_pos_cmd[name] = None
        for j in self._all:
            j.effort = 0.0
        self.sensors.reset()

    def read(self):
        """Every non-fixed joint's position (unwrapped: pybullet's raw joint coordinate) and
        velocity, with one getJointStates call; then the active sensor handles. Returns whether
        every value read is finite and the joints slower than the guard's smallest bound (the
        sum of their squared speeds below its square; None for a robot without moving joints)."""
        self.sensors.read()
        if not self._all_idx:
            return None
        states = p.getJointStates(self._body, self._all_idx, physicsClientId=self._cid)
        cols = self.bank_columns
        n = cols.stop - cols.start
        squares = bank.read_states(self.bank.J, cols.start, states, n)
        if self._plain:
            for j, s in zip(self._plain, states[n:]):
                j.position = s[0]
                j.velocity = s[1]
                squares += s[1] * s[1] + 0.0 * s[0]
        return squares <= self._speed_bound2          # False for NaN too

    def write(self, saturated=False):
        """Apply every actuated joint's command for the next physics step (`saturated`: the
        bank's saturation already ran for this step, ControlBank.saturate_all)."""
        if self._effort:
            cols = self.bank_columns
            if not saturated:
                self.bank.saturate(cols)
            forces = self.bank.J[bank.J_EFFORT, cols.start:cols.stop].tolist()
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
