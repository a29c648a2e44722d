"""Joint damping, springs and Coulomb friction of one model, as Gazebo classic's ODE applies them.

Upstream (gazebo11: gazebo/physics/Joint.cc, gazebo/physics/ode/ODEJoint.cc; sdformat's
parser_urdf.cc for the URDF side):

* URDF `<dynamics damping friction>` becomes the SDF axis' `<dynamics><damping>/<friction>`;
  `<gazebo reference="joint">` `<springStiffness>` / `<springReference>` its `<spring_stiffness>`
  / `<spring_reference>`, and `<implicitSpringDamper>` (or the deprecated `<cfmDamping>`) the
  joint's `<physics><ode><implicit_spring_damper>`. Joint::Load hands damping, stiffness and
  reference to SetStiffnessDamping, which ODEJoint applies at every step (ApplyStiffnessDamping).
* friction (ODEJoint::SetParam "friction"): the joint's motor with target velocity 0 and
  maximum force = friction, a row of the constraint solve: Coulomb friction, stiction included.
* without the flag (ApplyExplicitStiffnessDamping): the torque -damping * velocity +
  stiffness * (reference - position) from the state at the start of the step. Explicit: the
  velocity changes by a factor (1 - dt b / I) per step, which diverges once dt b / I > 2 (I the
  joint's effective inertia); the stepping loop's guard (sim/guard.py) names such a joint.
* with the flag (ApplyImplicitStiffnessDamping): a constraint row at the spring reference with
  ERP = dt kp / (dt kp + kd) and CFM = 1 / (dt kp + kd) (KpKdToCFMERP): the spring-damper solved
  with the step, the joint's velocity after it
      v' = (v_free - dt k (q - q_ref) / I) / (1 + dt b / I + dt^2 k / I)
  (v_free: the velocity the step's forces alone give), stable for any b and k. ODE drops the row
  while the joint is at a limit; here the limit's row and this one act together.

Here (pybullet):

* explicit damping is pybullet's jointDamping (the same torque -b v, from the velocity at the
  start of the step: the same factor 1 - dt b / I); an explicit spring is a torque written
  before each step;
* the implicit row is the joint's pybullet motor, which bullet solves with the contacts after
  the step's forces (btMultiBodyJointMotor: target velocity = kp (q_target - q) / dt + v_free +
  kd (v_target - v_free)). With kd = 1 - 1 / D, kp = dt^2 k / (I D), D = 1 + dt b / I +
  dt^2 k / I, q_target = q_ref it is the v' above. I is the inertia the row sees, 1 / (M^-1)_jj
  of the model's mass matrix M (floating base included), refreshed every
  joints.inertia_refresh s of sim time and after any state change;
* friction is the same motor's: alone, target 0 and max force = friction (as ODE). With implicit
  damping on the same joint (one pybullet motor per joint), the motor's target also carries the
  friction: v' = (w - dt F sign(w) / I) / D, w = v - dt k (q - q_ref) / I from the state before
  the step, and where friction can stop the joint within the step (|w| <= dt F / I) the motor
  holds it with max force F, the spring then a torque (stiction, as ODE's friction row). This
  takes one joint read and one motor write per step for such a model; the others write only
  at the inertia refresh.

A model with neither springs nor implicit damping costs nothing per step.
"""
import math
import weakref
from dataclasses import dataclass

import numpy as np
import pybullet as p

# N m (or N): the implicit row's force bound. ODE's row has none; bullet's motor needs one, far
# above any joint torque a model sees.
IMPLICIT_MAX_FORCE = 1.0e10


@dataclass
class JointDynamicsValues:
    """One joint's dynamics as Gazebo reads them (damping N m s/rad, friction N m,
    stiffness N m/rad, reference rad; implicit = <implicitSpringDamper>)."""
    name: str
    index: int
    damping: float = 0.0
    friction: float = 0.0
    stiffness: float = 0.0
    reference: float = 0.0
    implicit: bool = False

    @property
    def implicit_row(self):
        """ODE applies the implicit row only where there is damping or a spring."""
        return self.implicit and (self.damping > 0 or self.stiffness > 0)


def joint_table(robot):
    """name -> JointDynamicsValues for every moving joint of robot (URDF <dynamics>, else
    joints.default_friction_share of the effort limit as friction; the <gazebo> joint tags)."""
    share = float(robot.world.params['joints']['default_friction_share'])
    parsed = robot.parsed
    limits = {j.name: j.effort_limit for j in parsed.joints}
    table = {}
    for name in robot.moving_joints:
        if name in parsed.joint_dynamics:
            damping, friction = parsed.joint_dynamics[name]
        else:
            limit = limits.get(name, 0.0)
            damping, friction = 0.0, share * limit if math.isfinite(limit) else 0.0
        tags = parsed.gazebo.joint(name)
        table[name] = JointDynamicsValues(
            name, robot.joint_index[name], float(damping), float(friction),
            float(tags.spring_stiffness or 0.0), float(tags.spring_reference or 0.0),
            bool(tags.implicit_spring_damper))
    return table


def effective_inertias(robot, positions):
    """Per moving joint (pybullet's dof order), the inertia a row on that joint alone sees,
    1 / (M^-1)_jj of the mass matrix at `positions` (floating base included); M_jj where the
    inverse does not give a positive finite value."""
    n = len(positions)
    mass = np.array(p.calculateMassMatrix(robot.body_id, list(positions),
                                          physicsClientId=robot.client))
    diagonal = np.diag(mass)[-n:]
    try:
        inertia = 1.0 / np.diag(np.linalg.inv(mass))[-n:]
    except np.linalg.LinAlgError:
        inertia = diagonal
    return [float(v) if math.isfinite(v) and v > 0 else max(float(m), 1e-30)
            for v, m in zip(inertia, diagonal)]


class JointDynamics:
    """The passive joint forces of one Robot (see the module docstring). `configure()` after
    every load; `before_step(steps)` before every physics step while `active`."""

    def __init__(self, robot):
        # weak: robot -> dynamics -> robot would be a reference cycle (see sim/pybullet_hw.py)
        self.robot = robot = weakref.proxy(robot)
        self.table = joint_table(robot)
        dt, refresh = robot.world.time_step, robot.world.params['joints']['inertia_refresh']
        self._refresh_steps = max(1, int(round(float(refresh) / dt)))
        self._arrange()

    def _arrange(self):
        robot = self.robot
        # joints a velocity interface drives keep that motor (sim/pybullet_hw.py writes it)
        driven = {j.name for j in robot.parsed.joints if j.interface == 'velocity'}
        self.implicit = [d for d in self.table.values() if d.implicit_row and d.name not in driven]
        implicit = {d.name for d in self.implicit}
        self.springs = [d for d in self.table.values()
                        if d.stiffness > 0 and d.name not in implicit]
        self.sliding = [d for d in self.implicit if d.friction > 0]
        self.active = bool(self.implicit or self.springs)
        self._dofs = {name: k for k, name in enumerate(robot.moving_joints)}
        self.inertia = {}
        self._next_refresh = 0

    def configure(self):
        """Apply the table to the loaded body: friction motors, explicit damping, implicit rows."""
        robot = self.robot
        cid, body = robot.client, robot.body_id
        plain = [d for d in self.table.values() if d not in self.implicit]
        if plain:
            p.setJointMotorControlArray(body, [d.index for d in plain], p.VELOCITY_CONTROL,
                                        targetVelocities=[0.0] * len(plain),
                                        forces=[d.friction for d in plain], physicsClientId=cid)
        for d in self.table.values():
            p.changeDynamics(body, d.index, jointDamping=0.0 if d.implicit_row else d.damping,
                             physicsClientId=cid)
        self._next_refresh = 0
        if self.implicit:
            self.before_step(robot.world.steps)

    def set_damping(self, joint, damping):
        """A new damping for `joint` (gazebo set_joint_properties), applied the joint's way."""
        self.table[joint].damping = float(damping)
        self._arrange()
        self.configure()
        self.robot.world.dynamics_changed()

    def stale(self):
        """The state was set: the effective inertias are refreshed before the next step."""
        self._next_refresh = 0

    # --------------------------------------------------------------------------- per step
    def before_step(self, steps):
        if self.sliding or self.springs:
            self._per_step(steps)
        elif steps >= self._next_refresh:
            self._refresh(steps, None)

    def _states(self):
        robot = self.robot
        idx = [robot.joint_index[j] for j in robot.moving_joints]
        return p.getJointStates(robot.body_id, idx, physicsClientId=robot.client)

    def _per_step(self, steps):
        states = self._states()
        if self.implicit:
            if steps >= self._next_refresh:
                self._refresh(steps, states)
            elif self.sliding:
                self._write_rows(states)
        if self.springs:
            self._write_springs(states, self.springs)

    def _refresh(self, steps, states):
        """Effective inertias at the current configuration, then the rows."""
        states = states if states is not None else self._states()
        inertia = effective_inertias(self.robot, [s[0] for s in states])
        for d in self.implicit:
            self.inertia[d.name] = inertia[self._dofs[d.name]]
        self._next_refresh = steps + self._refresh_steps
        self._write_rows(states)

    def _write_rows(self, states):
        """The implicit rows' motors (see the module docstring)."""
        robot = self.robot
        dt = robot.world.time_step
        gains_p, gains_v, targets_q, targets_v, forces = [], [], [], [], []
        hold = []
        for d in self.implicit:
            inertia = self.inertia[d.name]
            denominator = 1.0 + dt * d.damping / inertia + dt * dt * d.stiffness / inertia
            kd = 1.0 - 1.0 / denominator
            kp = dt * dt * d.stiffness / (inertia * denominator)
            target_v, force = 0.0, IMPLICIT_MAX_FORCE
            if d.friction > 0:
                q, v = states[self._dofs[d.name]][:2]
                w = v - dt * d.stiffness * (q - d.reference) / inertia
                stop = dt * d.friction / inertia
                if abs(w) <= stop:          # friction holds the joint in this step
                    kp, kd, force = 0.0, 1.0, d.friction
                    hold.append(d)
                else:
                    target_v = -math.copysign(stop, w) / (denominator * kd)
            gains_p.append(kp)
            gains_v.append(kd)
            targets_q.append(d.reference)
            targets_v.append(target_v)
            forces.append(force)
        p.setJointMotorControlArray(
            robot.body_id, [d.index for d in self.implicit], p.POSITION_CONTROL,
            targetPositions=targets_q, targetVelocities=targets_v, positionGains=gains_p,
            velocityGains=gains_v, forces=forces, physicsClientId=robot.client)
        if hold:
            self._write_springs(states, [d for d in hold if d.stiffness > 0])

    def _write_springs(self, states, joints):
        """Spring torques from the state at the start of the step (ODE's explicit rule)."""
        if not joints:
            return
        robot = self.robot
        torques = [d.stiffness * (d.reference - states[self._dofs[d.name]][0]) for d in joints]
        p.setJointMotorControlArray(robot.body_id, [d.index for d in joints], p.TORQUE_CONTROL,
                                    forces=torques, physicsClientId=robot.client)

    # ---------------------------------------------------------------------------- guard
    def unstable_joints(self):
        """(joint, dt b / I) of every joint whose explicit damping diverges at this step
        (dt b / I > 2, I its effective inertia now), the worst first."""
        robot = self.robot
        explicit = [d for d in self.table.values() if d.damping > 0 and not d.implicit_row]
        if not explicit:
            return []
        inertia = effective_inertias(robot, [s[0] for s in self._states()])
        dt = robot.world.time_step
        ratios = [(d.name, dt * d.damping / inertia[self._dofs[d.name]]) for d in explicit]
        return sorted((r for r in ratios if r[1] > 2.0), key=lambda r: -r[1])
