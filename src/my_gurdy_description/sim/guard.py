"""The stepping loop's guard against non-finite physics state (ROS-free).

Bullet does not stop on NaN or inf: a body whose solver blows up (an absurd effort on a joint
with a huge effort limit, a force far beyond the model's scale) carries NaN in its pose from
then on, and with it every joint state, odometry and IMU reading. The guard finds that at the
step it appears and puts the model back:

* after every physics step, each model's base velocity is read (one pybullet call per model)
  and tested with one sum: a non-finite value anywhere in a multibody reaches the base velocity
  and every joint velocity in the same step (the articulated-body solve couples them), and the
  pose only integrates velocities that pybullet clamps at limits.max_joint_velocity. A model
  whose joints the stepping loop has just read (for its next control update) is tested on
  those values instead, without a call of its own;
* a finite model's whole state (base pose and velocity, every joint's position and velocity,
  raw pybullet coordinates) is kept every SNAPSHOT_EVERY steps, and right after a spawn, a
  service's set_model_state / set_model_configuration, or a reset;
* a model found non-finite is set back to its kept state (at most SNAPSHOT_EVERY steps old),
  an error names the model and the bodies that were non-finite (throttled to one line per
  model per LOG_PERIOD of sim time, with a count), and the world emits 'restore' so the model's
  controllers restart holding the restored positions. The other models and the world run on.
"""
import logging
import math

import pybullet as p

LOG = logging.getLogger(__name__)
SNAPSHOT_EVERY = 50      # steps between two kept states of a finite model (50 ms at 1 ms)
LOG_PERIOD = 1.0         # s sim, at most one error line per model
MAX_NAMED = 4            # bodies named in one error line


class _Kept:
    __slots__ = ('time', 'base', 'velocity', 'joints')


class FiniteGuard:
    """See the module docstring. `check()` runs after every world.step()."""

    def __init__(self, world):
        self.world = world
        self._kept = {}          # model name -> _Kept
        self._logged = {}        # model name -> (sim time of the last error line, restores since)
        self.restores = 0        # models put back, all models together
        for robot in world.models.values():
            self.keep(robot)
        self._bind()
        world.subscribe(self._on_world_event)

    def _on_world_event(self, event, robot):
        if event == 'delete':
            self._kept.pop(robot.name, None)
            self._logged.pop(robot.name, None)
        elif event in ('spawn', 'set_state'):
            self.keep(robot)
        elif event in ('reset_simulation', 'reset_world'):
            for model in self.world.models.values():
                self.keep(model)
        if event in ('spawn', 'delete', 'reset_simulation'):
            self._bind()        # body ids change with a world rebuild

    def keep(self, robot):
        """Remember robot's current state (when finite) as the one to restore."""
        cid, body = robot.client, robot.body_id
        base = p.getBasePositionAndOrientation(body, physicsClientId=cid)
        velocity = p.getBaseVelocity(body, physicsClientId=cid)
        idx = [robot.joint_index[j] for j in robot.moving_joints]
        joints = ([s[:2] for s in p.getJointStates(body, idx, physicsClientId=cid)]
                  if idx else [])
        if not math.isfinite(sum(base[0]) + sum(base[1]) + sum(velocity[0]) + sum(velocity[1])
                             + sum(a + b for a, b in joints)):
            return False
        kept = self._kept.get(robot.name)
        if kept is None:
            kept = self._kept[robot.name] = _Kept()
        kept.time = self.world.time
        kept.base, kept.velocity, kept.joints = base, velocity, joints
        return True

    def _bind(self):
        # static models (the ground plane, SDF <static>) do not move: nothing to check or restore
        self._bodies = [(robot, robot.body_id, robot.client)
                        for robot in self.world.models.values() if not robot.static]

    def check(self, tested=None):
        """Test every model after a step; restore the non-finite ones. Returns how many.
        `tested`: names of models already known finite at this step (every joint position and
        velocity just read: the stepping loop's read for the next control update)."""
        restored = 0
        snapshot = self.world.steps % SNAPSHOT_EVERY == 0
        velocity, finite = p.getBaseVelocity, math.isfinite
        for robot, body, cid in self._bodies:
            if tested and robot.name in tested:
                if snapshot:
                    self.keep(robot)
                continue
            lin, ang = velocity(body, cid)
            if finite(lin[0] + lin[1] + lin[2] + ang[0] + ang[1] + ang[2]):
                if snapshot:
                    self.keep(robot)
                continue
            self._restore(robot)
            restored += 1
        return restored

    def nonfinite_bodies(self, robot):
        """Names of the root link and the joints whose state is not finite now."""
        cid, body = robot.client, robot.body_id
        (pos, q), (lin, ang) = (p.getBasePositionAndOrientation(body, physicsClientId=cid),
                                p.getBaseVelocity(body, physicsClientId=cid))
        bad = [] if math.isfinite(sum(pos) + sum(q) + sum(lin) + sum(ang)) else \
            [robot.parsed.root_link]
        idx = [robot.joint_index[j] for j in robot.moving_joints]
        for name, s in zip(robot.moving_joints,
                           p.getJointStates(body, idx, physicsClientId=cid) if idx else []):
            if not math.isfinite(s[0] + s[1]):
                bad.append(name)
        return bad

    def _restore(self, robot):
        kept = self._kept.get(robot.name)
        bad = self.nonfinite_bodies(robot)
        cid, body = robot.client, robot.body_id
        if kept is None:        # only when no finite state was ever seen: the spawn state
            robot.reset_to_spawn()
            since = 'its spawn state'
        else:
            p.resetBasePositionAndOrientation(body, kept.base[0], kept.base[1],
                                              physicsClientId=cid)
            p.resetBaseVelocity(body, kept.velocity[0], kept.velocity[1], physicsClientId=cid)
            for j, (position, velocity) in zip(robot.moving_joints, kept.joints):
                p.resetJointState(body, robot.joint_index[j], position, velocity,
                                  physicsClientId=cid)
            since = 'its state at t = %.3f s' % kept.time
        robot.hw.read()
        self.restores += 1
        self._report(robot, bad, since)
        self.world.state_restored(robot)

    def _report(self, robot, bad, since):
        now = self.world.time
        logged_at, unlogged = self._logged.get(robot.name, (-math.inf, 0))
        if now - logged_at < LOG_PERIOD:
            self._logged[robot.name] = (logged_at, unlogged + 1)
            return
        named = ', '.join(bad[:MAX_NAMED]) + (' and %d more' % (len(bad) - MAX_NAMED)
                                              if len(bad) > MAX_NAMED else '')
        LOG.error("model '%s': non-finite physics state at t = %.3f s (%s); restored to %s%s",
                  robot.name, now, named or 'base velocity', since,
                  ' (%d more restores since the last report)' % unlogged if unlogged else '')
        self._logged[robot.name] = (now, 0)
