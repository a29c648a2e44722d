"""The stepping loop's guard against non-finite and unphysical physics state (ROS-free).

Bullet does not stop on NaN or inf, nor on a solve that diverges while staying finite (explicit
joint damping beyond its stable bound, an absurd effort or force): a model then carries NaN, or
joint speeds of 1000 rad/s, from then on, and with it every joint state, odometry and IMU
reading. The guard finds that and puts the model back. A model is unphysical when

* a joint is faster than JOINT_SPEED_FACTOR x its URDF velocity limit, and at least
  MIN_JOINT_SPEED (rad/s or m/s; a joint without a limit: MIN_JOINT_SPEED), at pybullet's
  velocity clamp (limits.max_joint_velocity: a diverging solve reaches it within steps) or at
  every test for JOINT_SPEED_PERSIST: light joints with strong actuators pass 100 rad/s for a
  few steps in ordinary moves and impacts (the yaw_joints variant's 2.2e-6 kg m^2 hips reach
  440 rad/s for 1-4 steps moving 0.5 rad), and such a state is not kept either; or
* its base (root link origin) is faster than MAX_BASE_SPEED, or
* its base is more than MAX_TRAVEL from where it was TRAVEL_WINDOW of sim time before.

The tests, cheapest first:

* after every physics step, a model whose joints the stepping loop has just read (for its next
  control update) is tested on those values, without a call of its own: the read returns the sum
  of the squared joint speeds (NaN when any value is not finite), compared with the square of
  the robot's smallest joint bound (sim/pybullet_hw.py); any other model's base velocity is read
  (one pybullet call) and its squared speed compared with MAX_BASE_SPEED^2 (NaN fails too: a
  non-finite value anywhere in a multibody reaches the base velocity and every joint velocity in
  the same step, the articulated-body solve couples them). A model failing its test is examined
  in full (every joint against its own bound) right then;
* every SNAPSHOT_EVERY steps each model's whole state is read (base pose and velocity, every
  joint's position and velocity, raw pybullet coordinates) and tested in full, travel and base
  speed included, and kept as the state to restore when it passes. The base of a model whose
  joints were read is so tested every SNAPSHOT_EVERY steps, not every step: the state it is
  restored to is the same (the last kept one, which passed), only the report comes up to
  SNAPSHOT_EVERY steps later. The state a service sets (set_model_state / set_model_configuration,
  a spawn, a reset) is kept as set, even beyond these bounds (the base's bounds then wait until
  the model is back within them);
* a model found non-finite or unphysical is set back to its kept state (at most SNAPSHOT_EVERY
  steps old; set back to the same kept state a second time, at rest: the motion from it broke
  the model again), an error names the model, the bodies and, where it can tell, the cause (a joint
  whose explicit damping is beyond its stable bound at this step, and the fix), throttled to one
  line per model per LOG_PERIOD of sim time (with a count; a reset that sends the time back
  starts the throttle afresh), and the world emits 'restore' so the model's controllers restart
  holding the restored positions. A static model (the ground plane) the broken model's NaN
  reached in the solve is put back in place too (its pose is its own: nothing else is changed),
  so every other model keeps colliding and moving as if nothing had happened.
"""
import logging
import math

import pybullet as p

LOG = logging.getLogger(__name__)
SNAPSHOT_EVERY = 50      # steps between two kept states of a finite model (50 ms at 1 ms)
LOG_PERIOD = 1.0         # s sim, at most one error line per model
MAX_NAMED = 4            # bodies named in one error line
JOINT_SPEED_FACTOR = 10.0   # x the URDF velocity limit ...
MIN_JOINT_SPEED = 100.0     # ... and at least this (rad/s, m/s)
JOINT_SPEED_PERSIST = 0.01  # s sim: so long beyond the bound at every test, or ...
CLAMP_SHARE = 0.99          # ... at this share of pybullet's clamp (limits.max_joint_velocity)
PENDING = 'pending'         # a verdict: too fast, not yet for long enough
MAX_BASE_SPEED = 20.0       # m/s
MAX_TRAVEL = 10.0           # m within TRAVEL_WINDOW
TRAVEL_WINDOW = 0.1         # s sim


def joint_speed_bound(velocity_limit):
    """The speed beyond which a joint is unphysical (see the module docstring)."""
    if math.isfinite(velocity_limit) and velocity_limit > 0:
        return max(JOINT_SPEED_FACTOR * velocity_limit, MIN_JOINT_SPEED)
    return MIN_JOINT_SPEED


class _Kept:
    __slots__ = ('time', 'base', 'velocity', 'joints', 'track', 'exempt', 'restores')


class FiniteGuard:
    """See the module docstring. `check()` runs after every world.step()."""

    def __init__(self, world):
        self.world = world
        self._kept = {}          # model name -> _Kept
        self._logged = {}        # model name -> (sim time of the last error line, restores since)
        self._fast = {}          # model name -> (first, last) step its joints were found too fast
        self.restores = 0        # models put back, all models together
        for robot in world.models.values():
            self.keep(robot, service=True)
        self._bind()
        world.subscribe(self._on_world_event)

    def _on_world_event(self, event, robot):
        if event == 'delete':
            self._kept.pop(robot.name, None)
            self._logged.pop(robot.name, None)
            self._fast.pop(robot.name, None)
        elif event in ('spawn', 'set_state'):
            self.keep(robot, service=True)
        elif event in ('reset_simulation', 'reset_world'):
            for model in self.world.models.values():
                self.keep(model, service=True)
        if event == 'reset_simulation':
            self._logged.clear()     # sim time starts again at 0: so do the throttles
        if event in ('spawn', 'delete', 'reset_simulation'):
            self._bind()        # body ids change with a world rebuild

    # ---------------------------------------------------------------------------- state
    @staticmethod
    def _read(robot):
        cid, body = robot.client, robot.body_id
        base = p.getBasePositionAndOrientation(body, physicsClientId=cid)
        velocity = p.getBaseVelocity(body, physicsClientId=cid)
        idx = [robot.joint_index[j] for j in robot.moving_joints]
        joints = ([s[:2] for s in p.getJointStates(body, idx, physicsClientId=cid)]
                  if idx else [])
        return base, velocity, joints

    def keep(self, robot, service=False):
        """Remember robot's current state as the one to restore, when it passes the tests (a
        state a service set: when finite). Returns the verdict of `_verdict` (None = kept)."""
        base, velocity, joints = self._read(robot)
        kept = self._kept.get(robot.name)
        verdict = self._verdict(robot, base, velocity, joints, kept, service)
        if verdict is PENDING:
            return None              # not kept, not broken (yet)
        if verdict is not None:
            return verdict
        if kept is None:
            kept = self._kept[robot.name] = _Kept()
            kept.track, kept.exempt = None, False
        now = self.world.time
        if service or kept.track is None:
            kept.track = [(now, base[0])]          # a teleport is no travel
            kept.exempt = not self._base_plausible(velocity[0])
        else:
            track = kept.track
            if track[-1][0] == now:
                track[-1] = (now, base[0])
            else:
                track.append((now, base[0]))
            # the newest position at least TRAVEL_WINDOW old first, then the newer ones
            cut = now - TRAVEL_WINDOW + 1e-9
            while len(track) > 1 and track[1][0] <= cut:
                del track[0]
            if kept.exempt and self._base_plausible(velocity[0]):
                kept.exempt = False
        kept.time = now
        kept.base, kept.velocity, kept.joints = base, velocity, joints
        kept.restores = 0
        return None

    @staticmethod
    def _base_plausible(lin):
        return lin[0] * lin[0] + lin[1] * lin[1] + lin[2] * lin[2] <= MAX_BASE_SPEED ** 2

    def _persists(self, robot, fast, gap):
        """Whether joints beyond their bounds are unphysical: at pybullet's velocity clamp at
        once, else once they have been so at every test for JOINT_SPEED_PERSIST (the previous
        test `gap` steps before)."""
        world = self.world
        if max(f[1] for f in fast) >= CLAMP_SHARE * world.params['limits']['max_joint_velocity']:
            return True
        k = world.steps
        first, last = self._fast.get(robot.name, (k, k))
        if last < k - gap:
            first = k
        self._fast[robot.name] = (first, k)
        return (k - first) * world.time_step >= JOINT_SPEED_PERSIST - 1e-9

    def _verdict(self, robot, base, velocity, joints, kept, service=False, gap=SNAPSHOT_EVERY):
        """None when the state is finite and physical, PENDING when joints are beyond their
        bounds but not yet for long enough, else (what, bodies). `gap`: steps since the
        previous test of this model."""
        values = sum(base[0]) + sum(base[1]) + sum(velocity[0]) + sum(velocity[1]) + \
            sum(a + b for a, b in joints)
        if not math.isfinite(values):
            return 'non-finite physics state', self._nonfinite(robot, base, velocity, joints)
        if service:
            return None
        fast = [(name, abs(v), bound) for name, (_, v), bound
                in zip(robot.moving_joints, joints, robot.hw.speed_bounds) if abs(v) > bound]
        if fast:
            if not self._persists(robot, fast, gap):
                return PENDING
            fast.sort(key=lambda f: -f[1] / f[2])
            bodies = ['%s (%.4g > %g)' % f for f in fast]
            return 'unphysical joint speed', bodies
        self._fast.pop(robot.name, None)
        exempt = kept is not None and kept.exempt
        lin = velocity[0]
        if not exempt and not self._base_plausible(lin):
            speed = math.sqrt(sum(v * v for v in lin))
            return 'unphysical base speed', ['%s (%.4g m/s > %g m/s)' % (
                robot.parsed.root_link, speed, MAX_BASE_SPEED)]
        if kept is not None and kept.track and not exempt:
            now, pos = self.world.time, base[0]
            t0, p0 = kept.track[0]
            if t0 <= now - TRAVEL_WINDOW + 1e-9:
                travel = math.sqrt(sum((a - b) ** 2 for a, b in zip(pos, p0)))
                if travel > MAX_TRAVEL:
                    return 'unphysical travel', ['%s (%.4g m in %.3g s > %g m in %g s)' % (
                        robot.parsed.root_link, travel, now - t0, MAX_TRAVEL, TRAVEL_WINDOW)]
        return None

    @staticmethod
    def _nonfinite(robot, base, velocity, joints):
        (pos, q), (lin, ang) = base, velocity
        bad = [] if math.isfinite(sum(pos) + sum(q) + sum(lin) + sum(ang)) else \
            [robot.parsed.root_link]
        return bad + [name for name, s in zip(robot.moving_joints, joints)
                      if not math.isfinite(s[0] + s[1])]

    @staticmethod
    def _cause(robot):
        """The joint whose explicit damping diverges at this step (at the restored
        configuration, the last good one), and the fix; else None."""
        dynamics = robot.dynamics
        unstable = dynamics.unstable_joints() if dynamics is not None else []
        if not unstable:
            return None
        joint, ratio = unstable[0]
        return ("joint '%s': explicit damping %g is beyond its stable bound at this step "
                "(dt * damping / inertia = %.3g > 2); fix: <gazebo reference=\"%s\">"
                "<implicitSpringDamper>true</implicitSpringDamper></gazebo>"
                % (joint, dynamics.table[joint].damping, ratio, joint))

    def nonfinite_bodies(self, robot):
        """Names of the root link and the joints whose state is not finite now."""
        return self._nonfinite(robot, *self._read(robot))

    def _bind(self):
        # static models (the ground plane, SDF <static>) do not move: nothing to check; they
        # are put back where they are after a restore (see _restore_statics)
        self._bodies = [(robot, robot.body_id, robot.client)
                        for robot in self.world.models.values() if not robot.static]
        self._statics = [robot for robot in self.world.models.values() if robot.static]

    # ---------------------------------------------------------------------------- check
    def check(self, tested=None, suspects=None):
        """Test every model after a step; restore the broken ones. Returns how many.
        `tested`: names of models already found plausible at this step (every joint position
        and velocity just read: the stepping loop's read for the next control update);
        `suspects`: names of models whose read at this step failed that test."""
        restored = 0
        snapshot = self.world.steps % SNAPSHOT_EVERY == 0
        velocity = p.getBaseVelocity
        bound = MAX_BASE_SPEED ** 2
        for robot, body, cid in self._bodies:
            name = robot.name
            if tested and name in tested:
                if snapshot:
                    restored += self._snapshot(robot)
                continue
            if not (suspects and name in suspects):
                lin, ang = velocity(body, cid)
                if lin[0] * lin[0] + lin[1] * lin[1] + lin[2] * lin[2] + \
                        0.0 * (ang[0] + ang[1] + ang[2]) <= bound:
                    if snapshot:
                        restored += self._snapshot(robot)
                    continue
            restored += self._examine(robot, snapshot)
        return restored

    def _snapshot(self, robot):
        verdict = self.keep(robot)
        if verdict is None:
            return 0
        self._restore(robot, verdict)
        return 1

    def _examine(self, robot, snapshot):
        """A model that failed a quick test: tested in full, restored when broken."""
        base, velocity, joints = self._read(robot)
        kept = self._kept.get(robot.name)
        verdict = self._verdict(robot, base, velocity, joints, kept, gap=1)
        if verdict is PENDING:
            return 0
        if verdict is None:
            return self._snapshot(robot) if snapshot else 0
        self._restore(robot, verdict)
        return 1

    def _restore(self, robot, verdict):
        kept = self._kept.get(robot.name)
        cid, body = robot.client, robot.body_id
        if kept is None:        # only when no good state was ever seen: the spawn state
            robot.reset_to_spawn()
            since = 'its spawn state'
        else:
            # put back to the same kept state again, the model broke again: its motion from
            # there leads to the same break (a hard landing of light legs, say), so from the
            # second time on the kept pose is restored at rest, which ends the repetition
            kept.restores += 1
            rest = kept.restores > 1
            zero = (0.0, 0.0, 0.0)
            p.resetBasePositionAndOrientation(body, kept.base[0], kept.base[1],
                                              physicsClientId=cid)
            p.resetBaseVelocity(body, zero if rest else kept.velocity[0],
                                zero if rest else kept.velocity[1], physicsClientId=cid)
            for j, (position, velocity) in zip(robot.moving_joints, kept.joints):
                p.resetJointState(body, robot.joint_index[j], position, 0.0 if rest else velocity,
                                  physicsClientId=cid)
            since = 'its state at t = %.3f s%s' % (kept.time, ', at rest' if rest else '')
        robot.hw.read()
        self.restores += 1
        statics = self._restore_statics()
        self._report(robot, verdict, since, statics, self._cause(robot))
        self.world.state_restored(robot)

    def _restore_statics(self):
        """Static models a NaN reached through contact (bullet integrates even a fixed base's
        pose with the solve's velocity) back at their kept pose, at rest. Returns their names."""
        put_back = []
        for model in self._statics:
            kept = self._kept.get(model.name)
            cid, body = model.client, model.body_id
            (pos, q), (lin, ang) = (p.getBasePositionAndOrientation(body, physicsClientId=cid),
                                    p.getBaseVelocity(body, physicsClientId=cid))
            if kept is None or math.isfinite(sum(pos) + sum(q) + sum(lin) + sum(ang)):
                continue
            p.resetBasePositionAndOrientation(body, kept.base[0], kept.base[1],
                                              physicsClientId=cid)
            p.resetBaseVelocity(body, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), physicsClientId=cid)
            put_back.append(model.name)
        return put_back

    def _report(self, robot, verdict, since, statics=(), cause=None):
        now = self.world.time
        logged_at, unlogged = self._logged.get(robot.name, (-math.inf, 0))
        if logged_at <= now < logged_at + LOG_PERIOD:
            self._logged[robot.name] = (logged_at, unlogged + 1)
            return
        what, bad = verdict
        named = ', '.join(bad[:MAX_NAMED]) + (' and %d more' % (len(bad) - MAX_NAMED)
                                              if len(bad) > MAX_NAMED else '')
        LOG.error("model '%s': %s at t = %.3f s (%s)%s; restored to %s%s%s",
                  robot.name, what, now, named or 'base velocity',
                  '; cause: ' + cause if cause else '', since,
                  ''.join("; static model '%s' put back in place" % s for s in statics),
                  ' (%d more restores since the last report)' % unlogged if unlogged else '')
        self._logged[robot.name] = (now, 0)
