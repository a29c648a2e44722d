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
step); `period` is the hook's period. Periods must be whole multiples of the physics step
(GurdyError otherwise); a control hook with period None uses the robot's gazebo_ros_control
<controlPeriod>, else the physics step. Hooks run in the order they were added. The simulation
server (gazebo/server.py) paces this loop against the wall clock; here it runs as fast as it can.
"""
from ..errors import GurdyError
from ..timing import steps_in, steps_per_period
from .guard import FiniteGuard


class Hook:
    """A due-by-steps callback: runs when steps >= next_step, then next_step += every."""
    __slots__ = ('robot', 'fn', 'every', 'period', 'next_step', 'sensor')

    def __init__(self, robot, fn, every, time_step, start_step, sensor=None):
        self.robot = robot
        self.fn = fn
        self.every = every
        self.period = every * time_step
        self.next_step = start_step
        self.sensor = sensor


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

    def add_control(self, robot, fn, period=None):
        """Call fn(time, period) every `period` s (see the module docstring); returns the hook."""
        entry = self.add_robot(robot)
        if period is None and robot.gazebo.control is not None:
            period = robot.gazebo.control.control_period
        every = steps_per_period(period, self.world.time_step, "model '%s' control" % robot.name)
        hook = Hook(robot, fn, every, self.world.time_step, self.world.steps)
        entry.controls.append(hook)
        entry.schedule()
        return hook

    def add_sensor(self, robot, sensor, fn=None):
        """Update `sensor` (with `steps_per_update`, `body_name`, `start(time, state)` and
        `update(time, state)` -> reading, e.g. sensors.imu.Imu) from robot.imu_body_state after
        every due step; fn(time, reading) gets each reading. Returns the hook."""
        self.add_robot(robot)
        hook = Hook(robot, fn, sensor.steps_per_update, self.world.time_step,
                    self.world.steps + sensor.steps_per_update, sensor)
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
                    hook.next_step = 0
                entry.schedule()
            for hook in self._sensors:
                hook.next_step = hook.every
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
                            hook.next_step += hook.every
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
                        hook.next_step += hook.every
                        ts = t0 + (k - k0) * dt
                        reading = hook.sensor.update(
                            ts, hook.robot.imu_body_state(hook.sensor.body_name))
                        if hook.fn is not None:
                            hook.fn(ts, reading)

    def set_time_step(self, time_step):
        """A new physics step (World.set_time_step): a hook that ran every step still does (as
        gazebo_ros_control with the default control period), the others keep their period in
        sim time (rounded to whole new steps, at least one); each hook is due at once."""
        self.world.set_time_step(time_step)
        hooks = [h for e in self._entry_list for h in e.controls] + self._sensors
        for hook in hooks:
            if hook.every > 1:
                hook.every = max(1, int(round(hook.period / time_step)))
            hook.period = hook.every * time_step
            hook.next_step = self.world.steps + (1 if hook.sensor is not None else 0)
        for entry in self._entry_list:
            entry.schedule()

    def run(self, seconds):
        """Step for `seconds` of sim time (rounded to whole steps)."""
        self.step(steps_in(seconds, self.world.time_step))
