"""The pybullet world standing in for Gazebo's: one physics client, a ground plane, models.

Deterministic by construction: fixed step, fixed solver iterations, no real-time simulation, no
sub-stepping; `reset_simulation()` rebuilds the pybullet world from scratch (ground, then every
model in spawn order, at its spawn state) so that the trajectory after a reset is bit-identical to
the one after a fresh start (an in-place reset would keep bullet's warm-started contact cache).

Events: `subscribe(fn)` registers `fn(event, robot)` called with 'spawn', 'delete', 'set_state' (a
service set the robot's pose, twist or joints), 'restore' (the stepping loop's guard put a robot
whose state went non-finite back to its last finite state; see sim/guard.py) (robot given), and
'reset_simulation' and 'reset_world' (robot None), so `Simulation` keeps its schedules in step.
"""
import logging
import math
import os
import ctypes
import ctypes.util
from collections import OrderedDict

import pybullet as p

from ..control.bank import release_shared_bank, shared_bank
from ..errors import GurdyError
from .ground import GROUND_NAME, GroundPlane
from .params import sim_params
from .robot import Robot
from .urdf_loader import prepare_for_pybullet

LOG = logging.getLogger(__name__)


class World:
    """A Gazebo-like world over one pybullet client (DIRECT unless gui=True and a display exists).

    time_step (s), gravity (m/s^2) and solver_iterations default to config/sim.yaml's physics
    section. `models` is an ordered dict name -> Robot (the ground plane `ground_plane` first,
    unless ground=False); `steps` counts physics steps and `time` = steps * time_step (from the
    last time-step change on: see set_time_step).
    """

    def __init__(self, time_step=None, gravity=None, gui=False, solver_iterations=None,
                 params=None, ground=True):
        self.params = params or sim_params()
        phys = self.params['physics']
        self.time_step = float(phys['time_step'] if time_step is None else time_step)
        if not (self.time_step > 0 and math.isfinite(self.time_step)):
            raise GurdyError('time_step must be > 0, got %r' % (time_step,))
        self.gravity = tuple(float(g) for g in (phys['gravity'] if gravity is None else gravity))
        if len(self.gravity) != 3:
            raise GurdyError('gravity must have 3 components, got %r' % (gravity,))
        self.solver_iterations = int(phys['solver_iterations'] if solver_iterations is None
                                     else solver_iterations)
        self.gui = bool(gui) and bool(os.environ.get('DISPLAY'))
        if gui and not self.gui:
            LOG.warning('gui requested but no DISPLAY: running headless (pybullet DIRECT)')
        self.client = p.connect(p.GUI if self.gui else p.DIRECT)
        if self.client < 0:
            raise GurdyError('cannot connect to pybullet')
        self.models = OrderedDict()
        self.steps = 0
        self.time_base = (0.0, 0)        # (time, steps) at the last time-step change
        self._listeners = []
        self._dynamics = []              # JointDynamics run before each step (joint_dynamics.py)
        self._setup()
        if ground:
            self.add_ground()

    # ------------------------------------------------------------------------------- setup
    def _setup(self):
        cid, phys = self.client, self.params['physics']
        p.setRealTimeSimulation(0, physicsClientId=cid)
        p.setGravity(*self.gravity, physicsClientId=cid)
        p.setPhysicsEngineParameter(
            fixedTimeStep=self.time_step, numSubSteps=0,
            numSolverIterations=self.solver_iterations,
            deterministicOverlappingPairs=1, enableConeFriction=0,
            erp=phys['erp'], contactERP=phys['contact_erp'], frictionERP=phys['friction_erp'],
            physicsClientId=cid)
        if self.gui:
            p.configureDebugVisualizer(p.COV_ENABLE_GUI, 0, physicsClientId=cid)

    def add_ground(self, name=GROUND_NAME, pose=None, normal=(0.0, 0.0, 1.0), mu=None, mu2=None):
        """Add Gazebo's ground plane as model `name` (see sim/ground.py); mu / mu2 (default
        config/sim.yaml's) become the ground friction every robot link spawned later meets."""
        if name in self.models:
            raise GurdyError("model name '%s' already exists" % name)
        g = self.params['ground']
        if mu is not None:
            g['mu'] = float(mu)
        if mu2 is not None:
            g['mu2'] = float(mu2)
        ground = GroundPlane(self, name, pose, normal)
        self.models[name] = ground
        self._emit('spawn', ground)
        return ground

    @property
    def bank(self):
        """The control.bank.ControlBank of this world's physics client: every robot's effort joints
        and position-controller PIDs (its robots' hardware made it: sim/pybullet_hw.py)."""
        return shared_bank(self.client)

    @property
    def ground_id(self):
        """pybullet body of the first ground plane (None without one)."""
        ground = next((m for m in self.models.values() if isinstance(m, GroundPlane)), None)
        return None if ground is None else ground.body_id

    # ------------------------------------------------------------------------------ events
    def subscribe(self, fn):
        """Call fn(event, robot) on 'spawn', 'delete', 'reset_simulation', 'reset_world'."""
        self._listeners.append(fn)

    def _emit(self, event, robot=None):
        if event in ('spawn', 'delete', 'reset_simulation'):
            self.dynamics_changed()
        for fn in list(self._listeners):
            fn(event, robot)

    # ------------------------------------------------------------------------------ models
    @property
    def time(self):
        """Simulation time (s) = steps * time_step (counted from the last time-step change)."""
        t0, k0 = self.time_base
        return t0 + (self.steps - k0) * self.time_step

    @property
    def time_ns(self):
        """Simulation time in integer nanoseconds (exact for steps of whole nanoseconds)."""
        t0, k0 = self.time_base
        return int(round(t0 * 1e9)) + (self.steps - k0) * int(round(self.time_step * 1e9))

    def set_time_step(self, time_step):
        """A new physics step from now on (time stays continuous). Callers rescale their
        schedules (Simulation.set_time_step)."""
        time_step = float(time_step)
        if not (time_step > 0 and math.isfinite(time_step)):
            raise GurdyError('time_step must be > 0, got %r' % (time_step,))
        self.time_base = (self.time, self.steps)
        self.time_step = time_step
        p.setPhysicsEngineParameter(fixedTimeStep=time_step, physicsClientId=self.client)

    def set_gravity(self, gravity):
        gravity = tuple(float(g) for g in gravity)
        if len(gravity) != 3 or not all(math.isfinite(g) for g in gravity):
            raise GurdyError('gravity must be 3 finite numbers, got %r' % (gravity,))
        self.gravity = gravity
        p.setGravity(*gravity, physicsClientId=self.client)

    def set_solver_iterations(self, iterations):
        iterations = int(iterations)
        if iterations < 1:
            raise GurdyError('solver iterations must be >= 1, got %d' % iterations)
        self.solver_iterations = iterations
        p.setPhysicsEngineParameter(numSolverIterations=iterations, physicsClientId=self.client)

    def spawn(self, name, urdf_xml, namespace=None, pose=None, joint_positions=None,
              static=False) -> Robot:
        """Load a URDF as model `name` at pose (xyz, rpy or quaternion xyzw) with initial joint
        positions; `namespace` (spawn_model -robot_namespace) is given to every plugin
        without a robotNamespace of its own; static: the root link is fixed in the world (SDF <static>).
        GurdyError on a duplicate name or a bad URDF."""
        if not name:
            raise GurdyError('model name is empty')
        if name in self.models:
            raise GurdyError("model name '%s' already exists" % name)
        parsed = prepare_for_pybullet(urdf_xml, model_name=name, robot_namespace=namespace)
        robot = Robot(self, name, parsed, pose, dict(joint_positions or {}), namespace,
                      static=static)
        robot.hw.urdf_xml = urdf_xml
        for message in robot.warnings:
            LOG.warning("model '%s': %s", name, message)
        self.models[name] = robot
        self._emit('spawn', robot)
        return robot

    def state_set(self, robot):
        """Robot's setters call this after changing its state."""
        if robot.dynamics is not None:
            robot.dynamics.stale()
        self._emit('set_state', robot)

    def state_restored(self, robot):
        """The guard calls this after putting a non-finite robot back (sim/guard.py)."""
        if robot.dynamics is not None:
            robot.dynamics.stale()
        self._emit('restore', robot)

    def dynamics_changed(self):
        """Re-list the models whose joint dynamics run before each step."""
        self._dynamics = [m.dynamics for m in self.models.values()
                          if m.dynamics is not None and m.dynamics.active]

    def model(self, name) -> Robot:
        try:
            return self.models[name]
        except KeyError:
            raise GurdyError("model '%s' does not exist" % name) from None

    def delete(self, name):
        """Remove model `name` (GurdyError when there is none)."""
        robot = self.model(name)
        robot.remove()
        robot.hw.release()
        del self.models[name]
        self._emit('delete', robot)

    # -------------------------------------------------------------------------------- time
    def step(self):
        """One physics step (after the joint springs and implicit dampers of the models that
        have them: sim/joint_dynamics.py)."""
        if self._dynamics:
            steps = self.steps
            for dynamics in self._dynamics:
                dynamics.before_step(steps)
        p.stepSimulation(physicsClientId=self.client)
        self.steps += 1

    def reset_simulation(self):
        """Time back to 0, every model at its spawn pose and joint positions with zero velocity,
        in a freshly built pybullet world (so runs after a reset repeat bit for bit). The caller
        resets its controllers."""
        p.resetSimulation(physicsClientId=self.client)
        self._setup()
        for robot in self.models.values():
            robot.load()
            robot.reset_to_spawn()
        self.steps = 0
        self.time_base = (0.0, 0)
        self._emit('reset_simulation')

    def reset_world(self):
        """Every model back to its spawn pose and joint positions (Gazebo's Model::Reset resets
        each link's pose), velocities zero; time keeps running, controllers keep running."""
        for robot in self.models.values():
            robot.reset_to_spawn()
        self._emit('reset_world')

    def close(self):
        """Disconnect the pybullet client (the World is unusable afterwards)."""
        if self.client is not None and self.client >= 0:
            release_shared_bank(self.client)
            try:
                p.disconnect(physicsClientId=self.client)
            except p.error:
                pass
            self.client = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def _libc_trim():
    try:
        return ctypes.CDLL(ctypes.util.find_library('c') or 'libc.so.6').malloc_trim
    except (OSError, AttributeError):       # not glibc: nothing to ask
        return None


_MALLOC_TRIM = _libc_trim()


def give_back_memory():
    """After a model is deleted: hand the freed heap back to the system. glibc keeps freed memory
    in its heap (a 20 MB URDF left the process +17 MiB after its model was deleted, +0 after
    this: test_sim_leaks.py); malloc_trim costs ~1 ms here."""
    if _MALLOC_TRIM is not None:
        _MALLOC_TRIM(0)
