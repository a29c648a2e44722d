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
  of the model's mass matrix M (floating base included), refreshed whenever a joint has moved
  joints.inertia_refresh_travel since the last refresh (it depends on the configuration only)
  and after any state change;
* friction is the same motor's: alone, target 0 and max force = friction (as ODE). With implicit
  damping on the same joint (one pybullet motor per joint), the motor's target also carries the
  friction: v' = (w - dt F sign(w) / I) / D, w = v - dt k (q - q_ref) / I from the state before
  the step, and where friction can stop the joint within the step (|w| <= dt F / I) the motor
  holds it with max force F, the spring then a torque (stiction, as ODE's friction row).
  A model with implicit rows or springs costs one joint read per step, a motor write where
  friction changed its mode, and the refreshes (bench.stepping --implicit-damping).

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
        self._travel = float(robot.world.params['joints']['inertia_refresh_travel'])
        self._arrange()

    def _arrange(self):
        robot = self.robot
        # joints a velocity interface drives keep that motor (sim/pybullet_hw.py writes it)
        driven = {j.name for j in robot.parsed.joints if j.interface == 'velocity'}
        self.implicit = [d for d in self.table.values() if d.implicit_row and d.name not in driven]
        self._implicit_names = implicit = {d.name for d in self.implicit}
        self.springs = [d for d in self.table.values()
                        if d.stiffness > 0 and d.name not in implicit]
        self.active = bool(self.implicit or self.springs)
        self._dofs = {name: k for k, name in enumerate(robot.moving_joints)}
        self._idx = [robot.joint_index[j] for j in robot.moving_joints]
        self.inertia = {}
        self._rows, self._slide_rows, self._modes = [], [], None
        self._at = None             # joint positions of the last refresh (None: refresh now)

    def configure(self):
        """Apply the table to the loaded body: friction motors, explicit damping, implicit rows."""
        robot = self.robot
        cid, body = robot.client, robot.body_id
        implicit = self._implicit_names
        plain = [d for d in self.table.values() if d.name not in implicit]
        if plain:
            p.setJointMotorControlArray(body, [d.index for d in plain], p.VELOCITY_CONTROL,
                                        targetVelocities=[0.0] * len(plain),
                                        forces=[d.friction for d in plain], physicsClientId=cid)
        for d in self.table.values():
            p.changeDynamics(body, d.index, jointDamping=0.0 if d.name in implicit else d.damping,
                             physicsClientId=cid)
        self._at = None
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
        self._at = None

    # --------------------------------------------------------------------------- per step
    def before_step(self, steps):
        """Before each physics step: the joints read; the implicit rows refreshed when a joint
        moved joints.inertia_refresh_travel since the last refresh (the inertias depend on the
        configuration only), else rewritten where friction changed its mode; the springs."""
        robot = self.robot
        states = p.getJointStates(robot.body_id, self._idx, physicsClientId=robot.client)
        if self.implicit:
            at = self._at
            if at is None:
                self._refresh(states)
            else:
                travel = self._travel
                for s, a in zip(states, at):
                    d = s[0] - a
                    if d > travel or d < -travel:
                        self._refresh(states)
                        break
                else:
                    if self._slide_rows:
                        self._write_rows(states)
        if self.springs:
            self._write_springs(states, self.springs)

    def _states(self):
        robot = self.robot
        return p.getJointStates(robot.body_id, self._idx, physicsClientId=robot.client)

    def _refresh(self, states):
        """Effective inertias at the current configuration, then each row's constants (see
        the module docstring) and the rows."""
        positions = [s[0] for s in states]
        inertia = effective_inertias(self.robot, positions)
        dt = self.robot.world.time_step
        rows, slide_rows = [], []
        for k, d in enumerate(self.implicit):
            dof = self._dofs[d.name]
            i = self.inertia[d.name] = inertia[dof]
            denominator = 1.0 + dt * d.damping / i + dt * dt * d.stiffness / i
            kd = 1.0 - 1.0 / denominator
            kp = dt * dt * d.stiffness / (i * denominator)
            stop = dt * d.friction / i
            rows.append((d, kp, kd, stop / (denominator * kd)))
            if d.friction > 0:
                slide_rows.append((k, dof, d.reference, dt * d.stiffness / i, stop))
        self._rows, self._slide_rows, self._at = rows, slide_rows, positions
        self._write_rows(states, True)

    def _write_rows(self, states, changed=False):
        """The implicit rows' motors (see the module docstring); written when a joint's
        friction changed from holding to sliding or its direction (or after a refresh).
        Modes: 0 friction holds, +-1 sliding that way, 2 no friction."""
        modes = self._modes
        if changed or modes is None:
            modes = self._modes = [2] * len(self._rows)
            changed = True
        hold = None
        for k, dof, reference, spring, stop in self._slide_rows:
            s = states[dof]
            w = s[1] - spring * (s[0] - reference)
            mode = 1 if w > stop else -1 if w < -stop else 0
            if mode != modes[k]:
                modes[k] = mode
                changed = True
            if mode == 0 and spring:
                hold = (hold or []) + [self._rows[k][0]]
        if changed:
            gains_p, gains_v, targets_v, forces = [], [], [], []
            for (d, kp, kd, slide), mode in zip(self._rows, modes):
                if mode == 0:           # friction holds the joint in this step
                    kp, kd, target, force = 0.0, 1.0, 0.0, d.friction
                else:
                    target, force = (0.0 if mode == 2 else -mode * slide), IMPLICIT_MAX_FORCE
                gains_p.append(kp)
                gains_v.append(kd)
                targets_v.append(target)
                forces.append(force)
            robot = self.robot
            p.setJointMotorControlArray(
                robot.body_id, [d.index for d in self.implicit], p.POSITION_CONTROL,
                targetPositions=[d.reference for d in self.implicit], targetVelocities=targets_v,
                positionGains=gains_p, velocityGains=gains_v, forces=forces,
                physicsClientId=robot.client)
        if hold:
            self._write_springs(states, hold)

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
        explicit = [d for d in self.table.values()
                    if d.damping > 0 and d.name not in self._implicit_names]
        if not explicit:
            return []
        inertia = effective_inertias(robot, [s[0] for s in self._states()])
        dt = robot.world.time_step
        ratios = [(d.name, dt * d.damping / inertia[self._dofs[d.name]]) for d in explicit]
        return sorted((r for r in ratios if r[1] > 2.0), key=lambda r: -r[1])


def main(argv=None):
    """Print the range of Gurdy's effective joint inertias over seeded random configurations
    within its joint limits, and their largest change within joints.inertia_refresh_travel of
    joint travel along straight moves between them (the refresh rule above)."""
    import argparse
    import logging
    import random

    from ..resources import gurdy_urdf_text
    from .world import World
    parser = argparse.ArgumentParser(description=main.__doc__)
    parser.add_argument('--configurations', type=int, default=20)
    parser.add_argument('--seed', type=int, default=0)
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.ERROR)
    world = World()
    try:
        robot = world.spawn('gurdy', gurdy_urdf_text())
        limits = {j.name: (j.lower, j.upper) for j in robot.parsed.joints}
        rng = random.Random(args.seed)
        configurations = [[rng.uniform(*limits[j]) for j in robot.moving_joints]
                          for _ in range(args.configurations)]
        travel = float(robot.world.params['joints']['inertia_refresh_travel'])
        seen, worst = [], 0.0
        for a, b in zip(configurations, configurations[1:]):
            steps = max(1, int(math.ceil(max(abs(x - y) for x, y in zip(a, b)) / travel)))
            path = [effective_inertias(robot, [x + (y - x) * k / steps for x, y in zip(a, b)])
                    for k in range(steps + 1)]
            seen += path
            for u, v in zip(path, path[1:]):
                worst = max(worst, max(abs(y / x - 1.0) for x, y in zip(u, v)))
        for k, name in enumerate(robot.moving_joints):
            values = [i[k] for i in seen]
            print('%-30s %.3g .. %.3g kg m^2' % (name, min(values), max(values)))
        print('largest change within %g rad of travel: %.1f %%' % (travel, 100 * worst))
    finally:
        world.close()
    return 0


if __name__ == '__main__':
    import sys
    sys.exit(main())
