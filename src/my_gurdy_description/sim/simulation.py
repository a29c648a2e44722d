"""The lockstep loop: World + robots + their control and sensor hooks (no ROS, no wall clock).

One `step()` is (as gazebo_ros_control's Update for every robot, then the physics):
    for every robot with a due control hook:  hw.read(); fn(time, period) for each due hook
    world.bank.compute(): the position controllers of every robot whose controller manager
                          ran, in one vectorised update (control/bank.py)
    world.bank.saturate_all(); for every robot: hw.write()  (every step: efforts apply for one
                          physics step, as ODE forces)
then one physics step, the state guard (sim/guard.py: a model whose state turned NaN/inf or
unphysical is put back to its last good state), then every due sensor hook: fn(time, reading)
with the state after the step, stamped with the new time.

The hw.read() of a robot whose control is due at the next step happens right after the physics
step, before the guard (which tests the robot on the values read instead of reading its base
velocity), and serves that next control update unless a world event (a service setting a state,
a spawn, a reset, a restore) came in between: the same values a read at the next step would
give, with one pybullet call per robot and step fewer. State set behind the World's back (a
direct pybullet call) needs world.state_set(robot) to be seen by the next control update.

`time` given to a control hook is the sim time of the state it reads (steps * dt before the
step); `period` is the hook's period. Any period is taken (timing.py): a control hook runs every
ceil(period / dt) steps, as gazebo_ros_control's `sim_period >= control_period_` test, and gets
that elapsed time as its period; a hook given a `timing.SensorSchedule` (a Gazebo sensor's
<update_rate>) runs at the first step at or after each of its due times. A period shorter than
the step runs every step, with one warning line. A control hook with period None uses the
robot's gazebo_ros_control <controlPeriod>, else the physics step. Hooks run in the order they
were added. The simulation
server (gazebo/server.py) paces this loop against the wall clock; here it runs as fast as it can.
"""
import logging

from ..errors import GurdyError
from ..timing import SensorSchedule, check_period, faster_than_step, steps_after, steps_in
from .guard import FiniteGuard

LOG = logging.getLogger(__name__)


class Hook:
    """A due-by-steps callback: runs when steps >= next_step, then next_step += every (or, with
    a schedule, next_step = schedule.after(step))."""
    __slots__ = ('robot', 'fn', 'every', 'period', 'next_step', 'sensor', 'schedule', 'wanted')

    def __init__(self, robot, fn, period, time_step, sensor=None, schedule=False):
        self.robot = robot
        self.fn = fn
        self.sensor = sensor
        self.wanted = period            # the requested period (s), kept across set_time_step
        self.schedule = SensorSchedule(period, time_step) if schedule else None
        self.every = steps_after(period, time_step)
        self.period = self.every * time_step if self.schedule is None else period or time_step

    def start(self, step, now):
        """Due first at `step` (now=True) or one period after it."""
        if self.schedule is not None:
            self.next_step = step if now else self.schedule.first(step)
        else:
            self.next_step = step if now else step + self.every

    def advance(self, step):
        """The hook ran at `step`: when is it due next."""
        if self.schedule is None:
            self.next_step += self.every
        else:
            self.next_step = self.schedule.after(step)


NEVER = float('inf')


class _Entry:
    """A registered robot with its control hooks: `next_due`, the step at which one is due next;
    `fresh`, its joints were read right after the last step."""
    __slots__ = ('robot', 'hw', 'controls', 'next_due', 'fresh')

    def __init__(self, robot):
        self.robot = robot
        self.hw = robot.hw
        self.controls = []
        self.next_due = NEVER
        self.fresh = False

    def schedule(self):
        """Recompute next_due after its hooks changed."""
        self.next_due = min((h.next_step for h in self.controls), default=NEVER)


class Simulation:
    """World + robots + hooks stepped in lockstep (see the module docstring)."""

    def __init__(self, world):
        self.world = world
        self._entries = {}          # robot name -> _Entry (insertion order = stepping order)
        self._entry_list = []
        self._sensors = []
        world.subscribe(self._on_world_event)
        self.guard = FiniteGuard(world)
        self._tested = set()        # robots found plausible by the read after a step (reused)
        self._suspects = set()      # ... and those found not so (sim/guard.py examines them)

    # ------------------------------------------------------------------------ registration
    def add_robot(self, robot):
        """Register a robot: its hw.write() runs every step (zero commands until a control
        hook sets them). Idempotent."""
        if robot.name not in self._entries:
            if self.world.models.get(robot.name) is not robot:
                raise GurdyError("model '%s' is not in this world" % robot.name)
            self._entries[robot.name] = _Entry(robot)
            self._entry_list = list(self._entries.values())
        return self._entries[robot.name]

    def remove_robot(self, robot):
        """Forget a robot and all its hooks (World.delete does this too)."""
        name = robot if isinstance(robot, str) else robot.name
        self._entries.pop(name, None)
        self._entry_list = list(self._entries.values())
        self._sensors = [h for h in self._sensors if h.robot.name != name]

    def _hook(self, robot, fn, period, what, sensor=None, schedule=False):
        dt = self.world.time_step
        period = check_period(period, "model '%s' %s" % (robot.name, what))
        warning = faster_than_step(period, dt, "model '%s' %s" % (robot.name, what))
        if warning:
            LOG.warning(warning)
        return Hook(robot, fn, period, dt, sensor, schedule)

    def add_control(self, robot, fn, period=None, schedule=False, what='control'):
        """Call fn(time, period) every `period` s (see the module docstring; schedule=True: at
        a Gazebo sensor's due times, the first one period from now); returns the hook."""
        entry = self.add_robot(robot)
        if period is None and robot.gazebo.control is not None:
            period = robot.gazebo.control.control_period
        hook = self._hook(robot, fn, period, what, schedule=schedule)
        hook.start(self.world.steps, now=not schedule)
        entry.controls.append(hook)
        entry.schedule()
        return hook

    def add_sensor(self, robot, sensor, fn=None):
        """Update `sensor` (with `update_period` (s), `sensor_schedule` (True: Sensor.cc's due
        times, False: a plugin's elapsed-time throttle), `body_name`, `start(time, state)` and
        `update(time, state)` -> reading, e.g. sensors.imu.Imu) from robot.imu_body_state after
        every due step, the first one period from now; fn(time, reading) gets each reading.
        Returns the hook."""
        self.add_robot(robot)
        hook = self._hook(robot, fn, sensor.update_period, 'sensor %s' % sensor.body_name,
                          sensor, sensor.sensor_schedule)
        hook.start(self.world.steps, now=False)
        sensor.start(self.world.time, robot.imu_body_state(sensor.body_name))
        self._sensors.append(hook)
        return hook

    def remove_hook(self, hook):
        """Remove a hook returned by add_control / add_sensor."""
        entry = self._entries.get(hook.robot.name)
        if entry is not None and hook in entry.controls:
            entry.controls.remove(hook)
            entry.schedule()
        if hook in self._sensors:
            self._sensors.remove(hook)

    def _on_world_event(self, event, robot):
        for entry in self._entry_list:
            entry.fresh = False     # the state may have been set: read it again
        if event == 'delete':
            self.remove_robot(robot)
        elif event == 'reset_simulation':
            for entry in self._entry_list:
                for hook in entry.controls:
                    hook.start(0, now=hook.schedule is None)
                entry.schedule()
            for hook in self._sensors:
                hook.start(0, now=False)
                hook.sensor.start(0.0, hook.robot.imu_body_state(hook.sensor.body_name))

    # ---------------------------------------------------------------------------- stepping
    def step(self, n=1):
        """Run n lockstep iterations (read -> control -> write -> physics -> sensors)."""
        world = self.world
        dt = world.time_step
        t0, k0 = world.time_base
        bank = world.bank
        guard_check = self.guard.check
        tested, suspects = self._tested, self._suspects
        for _ in range(n):
            k = world.steps
            t = t0 + (k - k0) * dt
            entries = self._entry_list
            for entry in entries:
                if entry.next_due <= k:
                    read = entry.fresh
                    next_due = None
                    for hook in entry.controls:
                        if k >= hook.next_step:
                            if not read:
                                entry.hw.read()
                                read = True
                            hook.fn(t, hook.period)
                            if hook.schedule is None:
                                hook.next_step += hook.every
                            else:
                                hook.next_step = hook.schedule.after(k)
                        if next_due is None or hook.next_step < next_due:
                            next_due = hook.next_step
                    entry.next_due = NEVER if next_due is None else next_due
                entry.fresh = False
            bank.compute()          # every due position controller of every robot at once
            bank.saturate_all()     # gazebo_ros_control's effort limits, every robot at once
            for entry in entries:
                entry.hw.write(True)
            world.step()
            # The robots whose control is due at the next step read their joints now: the read
            # the next step's control uses (nothing changes the state in between; anything that
            # does between two step() calls is a world event, which drops these reads) and the
            # guard's test of them (a non-finite value anywhere reaches every joint velocity).
            k += 1
            tested.clear()
            if suspects:
                suspects.clear()
            for entry in entries:
                if entry.next_due <= k:
                    plausible = entry.hw.read()
                    if plausible:
                        entry.fresh = True
                        tested.add(entry.robot.name)
                    elif plausible is not None:
                        suspects.add(entry.robot.name)
            guard_check(tested, suspects)
            if self._sensors:
                for hook in self._sensors:
                    if k >= hook.next_step:
                        hook.advance(k)
                        ts = t0 + (k - k0) * dt
                        reading = hook.sensor.update(
                            ts, hook.robot.imu_body_state(hook.sensor.body_name))
                        if hook.fn is not None:
                            hook.fn(ts, reading)

    def set_time_step(self, time_step):
        """A new physics step (World.set_time_step): a hook that ran every step still does (as
        gazebo_ros_control with the default control period), the others keep their requested
        period in sim time under the new step's rule; each hook is due at once."""
        self.world.set_time_step(time_step)
        hooks = [h for e in self._entry_list for h in e.controls] + self._sensors
        for hook in hooks:
            fresh = Hook(hook.robot, hook.fn, hook.wanted, time_step, hook.sensor,
                         hook.schedule is not None)
            hook.every, hook.period, hook.schedule = fresh.every, fresh.period, fresh.schedule
            step = self.world.steps + (1 if hook.sensor is not None else 0)
            hook.next_step = step
            if hook.schedule is not None:
                hook.schedule.due = step
        for entry in self._entry_list:
            entry.schedule()

    def run(self, seconds):
        """Step for `seconds` of sim time (rounded to whole steps)."""
        self.step(steps_in(seconds, self.world.time_step))
