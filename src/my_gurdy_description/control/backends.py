"""Where an effort_controllers/JointPositionController keeps its target, gains and PID state, and
computes its update: chosen once per controller by `position_backend(controller, hw, pid)`.

  ScalarBackend  pid.Pid and position_law.position_error, in plain floats: the reference, used on
                 any RobotHW without a ControlBank.
  BankBackend    a slot of the hardware's control.bank.ControlBank (`hw.bank`, `hw.bank_columns`):
                 the bank updates every running slot of every robot in one kernel call per step
                 (the controller is `vectorised`); its kernel performs the reference's float
                 operations in the same order (test_bank.py checks the bits).

Both have one interface: set_target((position, velocity, has_velocity)), target(), start(hold)
(hold the position, PID reset, running), stop(), release(), update(time, period) -> a
JointStateSnapshot on every STATE_EVERY-th update else None, snapshot (the last one), and pid
(gains, set_gains, reset and the error terms: a pid.Pid or a bank.BankPid).
The group backends do the same for effort_controllers/JointGroupPositionController: all targets
of one command change together.
"""
from .bank import BankPid
from .position_law import STATE_EVERY, JointStateSnapshot, position_error


class ScalarBackend:
    """The reference: pid.Pid and position_error, computed when the controller updates."""
    vectorised = False

    def __init__(self, joint, kind, pid, command):
        self.joint = joint
        self.kind = kind
        self.pid = pid
        self.command = command       # one swap: position and velocity target together
        self.loop_count = 0
        self.snapshot = None

    def set_target(self, command):
        self.command = command

    def target(self):
        return self.command[0]

    def start(self, hold):
        self.command = (hold, 0.0, False)
        self.pid.reset()

    def stop(self):
        pass

    def release(self):
        pass

    def update(self, time, period):
        position, velocity, has_velocity = self.command
        joint = self.joint
        current = joint.position
        error = position_error(self.kind, current, position, joint.lower, joint.upper)
        if has_velocity:
            effort = self.pid.compute_command_with_rate(error, velocity - joint.velocity, period)
        else:
            effort = self.pid.compute_command(error, period)
        joint.command = effort
        loops = self.loop_count
        self.loop_count = loops + 1
        if loops % STATE_EVERY == 0:
            g = self.pid.gains
            self.snapshot = JointStateSnapshot(time, position, current, joint.velocity, error,
                                               period, effort, g.p, g.i, g.d, g.i_max,
                                               g.antiwindup)
            return self.snapshot
        return None


class BankBackend:
    """A slot of a ControlBank: the target, gains and PID state in its arrays; the bank's compute()
    updates it in the stepping loop and calls the controller's state_updated() on snapshot
    updates (update() here is a direct call outside that loop)."""
    vectorised = True

    def __init__(self, controller, joint, kind, pid, command, bank, columns):
        self.bank = bank
        self.slot = bank.add_slot(controller, columns, joint, kind, pid.gains)
        self.pid = BankPid(bank, self.slot)
        self._snapshot = None
        self._snapped = False
        self.set_target(command)

    def set_target(self, command):
        position, velocity, has_velocity = command
        self.bank.set_target(self.slot, position, velocity if has_velocity else None)

    def target(self):
        return self.bank.target(self.slot)

    def start(self, hold):
        self.bank.set_target(self.slot, hold)
        self.pid.reset()
        self.bank.set_active(self.slot, True)

    def stop(self):
        self.bank.set_active(self.slot, False)

    def release(self):
        self.bank.remove_slot(self.slot)

    def snapped(self):
        """The bank made a snapshot update: the snapshot is read from its arrays when asked."""
        self._snapshot = None
        self._snapped = True

    @property
    def snapshot(self):
        if self._snapshot is None and self._snapped:
            self._snapshot = JointStateSnapshot(*self.bank.snapshot_values(self.slot))
        return self._snapshot

    def update(self, time, period):
        if self.bank.update_slot(self.slot, time, period):
            self.snapped()
            return self.snapshot
        return None


class ScalarGroupBackend:
    """The members' commands as one tuple (upstream's realtime buffer): an update sees a whole
    group command or none of it; each member computes with its share."""
    vectorised = False

    def __init__(self, members):
        self.members = members
        self.start()

    def set_targets(self, commands):
        self.commands = tuple(commands)

    def targets(self):
        return [c[0] for c in self.commands]

    def start(self):
        self.commands = tuple(m.backend.command for m in self.members)

    def update(self, time, period):
        for member, command in zip(self.members, self.commands):
            member.update_with(command, time, period)


class BankGroupBackend:
    """The members' slots, written together under the bank's lock (the loop sees all targets or
    none); the bank updates them."""
    vectorised = True

    def __init__(self, members):
        self.members = members
        self.bank = members[0].backend.bank
        self.slots = [m.backend.slot for m in members]

    def set_targets(self, commands):
        self.bank.set_targets(self.slots, [c[0] for c in commands])

    def targets(self):
        return [m.command for m in self.members]

    def start(self):
        pass

    def update(self, time, period):
        for member in self.members:
            member.update(time, period)


def position_backend(controller, hw, kind, pid, command):
    """The backend of `controller` (driving controller.joint, of error `kind`, with the reset `pid`
    and the first target `command`): a BankBackend when `hw` has a ControlBank (`hw.bank`), else
    a ScalarBackend."""
    bank = getattr(hw, 'bank', None)
    if bank is None:
        return ScalarBackend(controller.joint, kind, pid, command)
    return BankBackend(controller, controller.joint, kind, pid, command, bank, hw.bank_columns)


def group_backend(members):
    """The group backend of the members' kind (all on the same hardware)."""
    return (BankGroupBackend if members[0].backend.vectorised else ScalarGroupBackend)(members)
