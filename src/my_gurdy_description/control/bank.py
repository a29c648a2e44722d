"""The effort joints of every robot of a world and their position-controller PIDs, in flat arrays,
updated together (ROS-free).

`ControlBank` holds, for every effort joint of every robot in a World, the state read from the
simulator, the command and the applied effort (a robot's effort joints are one contiguous range
of columns), and for every effort_controllers/JointPositionController bound to it (a "slot") the
target, the control_toolbox gains and the PID state. Once per physics step, after every robot's
control hooks ran, `compute()` makes ONE call that updates every running slot of every robot whose
control update was due: the controller's error (shortest_angular_distance_with_large_limits for
revolute joints, shortest_angular_distance for continuous ones, linear for prismatic ones), then
Pid::computeCommand (the rate form when a velocity target is given), then the joint's command.
`saturate()` applies gazebo_ros_control's effort saturation and limit gating to one robot's
columns, `saturate_all()` to every robot's (the stepping loop calls it every step).

The kernels are plain Python loops over the arrays, compiled by numba (pinned in
requirements.txt), with the float operations of pid.Pid and angles in the same order, so their
results are bit-identical to the scalar reference (backends.ScalarBackend: the position
controller's backend on a hardware without a bank; test_bank.py checks it on random inputs and
on whole simulated trajectories) and the Python and the compiled kernels give the same bits.
The first ControlBank compiles them (or loads numba's cache) before it returns;
`load_compiled_kernels(background=True, delay=...)` does it in a thread instead, the Python
kernels running until it is done, and waits until the first controller starts (or the delay has
passed): the simulation server starts so, since importing numba and loading its cache cost
~0.5 s of CPU, which the spawn and the controllers' loading would otherwise share two cores with.
Without numba the kernels run as Python (correct, slower).

Threads: targets and gains are written by rospy callback threads; those writes take `lock`, and
so does the loop around the kernel, so a group command or a gain change is seen whole or not at
all.
"""
import logging
import math
import threading
import types

import numpy as np

from .pid import Gains, Pid
from .position_law import CONTINUOUS, REVOLUTE, STATE_EVERY

TWO_PI = 2.0 * math.pi
PI = math.pi

# slot float rows
(TGT_POS, TGT_VEL, P, I, D, IMAX, IMIN, LOWER, UPPER, P_ERR_LAST, P_ERR, I_ERR, D_ERR, CMD,
 ERROR, EFFORT, SNAP_TIME, SNAP_POS, SNAP_VEL, SNAP_DT, SNAP_P, SNAP_I, SNAP_D, SNAP_IMAX,
 SNAP_ERR, SNAP_EFFORT, SNAP_SET) = range(27)
SLOT_F = 27
# slot int rows
ACTIVE, JOINT, ROBOT, KIND, HAS_VEL, ANTIWINDUP, LOOPS, SNAP_AW = range(8)
SLOT_I = 8
# joint rows (one column per effort joint)
J_POS, J_VEL, J_CMD, J_EFFORT, J_LOWER, J_UPPER, J_EFFORT_LIMIT, J_VEL_LIMIT = range(8)
JOINT_F = 8
# robot rows
R_TIME, R_DT = range(2)



def _slot_update(S, SI, J, k, time, dt):
    """One controller update of slot k (backends.ScalarBackend.update, operation for
    operation): sets the joint's command; returns whether it was a state snapshot update."""
    j = SI[JOINT, k]
    current = J[J_POS, j]
    position = S[TGT_POS, k]
    kind = SI[KIND, k]
    if kind == REVOLUTE:   # angles.shortest_angular_distance_with_large_limits(...)[1]
        lo = S[LOWER, k]
        hi = S[UPPER, k]
        delta = np.fmod(position - current + PI, TWO_PI)
        delta = delta + PI if delta <= 0.0 else delta - PI
        comp = delta
        if comp > TWO_PI or comp < -TWO_PI:
            comp = np.fmod(comp, TWO_PI)
        if comp < 0:
            comp = TWO_PI + comp
        elif comp > 0:
            comp = -TWO_PI + comp
        else:
            comp = TWO_PI
        if abs(delta) > abs(comp):
            delta, comp = comp, delta
        error = delta
        if lo <= hi:
            if lo <= current + delta <= hi:
                error = delta
            elif lo <= current + comp <= hi:
                error = comp
    elif kind == CONTINUOUS:   # angles.shortest_angular_distance
        error = np.fmod(position - current + PI, TWO_PI)
        error = error + PI if error <= 0.0 else error - PI
    else:
        error = position - current
    # Pid.compute_command / compute_command_with_rate
    effort = 0.0
    if SI[HAS_VEL, k]:
        error_dot = S[TGT_VEL, k] - J[J_VEL, j]
        run = True
    elif dt == 0.0 or not -np.inf < error < np.inf:
        run = False
    else:
        error_dot = S[D_ERR, k]
        if dt > 0.0:
            error_dot = (error - S[P_ERR_LAST, k]) / dt
            S[P_ERR_LAST, k] = error
        run = True
    if run:
        S[P_ERR, k] = error
        S[D_ERR, k] = error_dot
        if dt != 0.0 and -np.inf < error < np.inf and -np.inf < error_dot < np.inf:
            i = S[I, k]
            i_max = S[IMAX, k]
            i_min = S[IMIN, k]
            S[I_ERR, k] += dt * error
            if SI[ANTIWINDUP, k]:
                if i != 0.0:
                    low = i_min / i
                    high = i_max / i
                    if high < low:
                        low, high = high, low
                    ie = S[I_ERR, k]
                    if ie < low:
                        ie = low
                    elif high < ie:
                        ie = high
                    S[I_ERR, k] = ie
                i_term = i * S[I_ERR, k]
            else:
                i_term = i * S[I_ERR, k]
                if i_term < i_min:
                    i_term = i_min
                elif i_max < i_term:
                    i_term = i_max
            effort = S[P, k] * error + i_term + S[D, k] * error_dot
            S[CMD, k] = effort
    J[J_CMD, j] = effort
    S[ERROR, k] = error
    S[EFFORT, k] = effort
    loops = SI[LOOPS, k]
    SI[LOOPS, k] = loops + 1
    if loops % STATE_EVERY == 0:
        S[SNAP_TIME, k] = time
        S[SNAP_SET, k] = position
        S[SNAP_POS, k] = current
        S[SNAP_VEL, k] = J[J_VEL, j]
        S[SNAP_ERR, k] = error
        S[SNAP_DT, k] = dt
        S[SNAP_EFFORT, k] = effort
        S[SNAP_P, k] = S[P, k]
        S[SNAP_I, k] = S[I, k]
        S[SNAP_D, k] = S[D, k]
        S[SNAP_IMAX, k] = S[IMAX, k]
        SI[SNAP_AW, k] = SI[ANTIWINDUP, k]
        return True
    return False


def _compute(S, SI, J, R, due, n_slots, snaps):
    """Every running slot of a due robot, in slot order; clears the due flags. Returns the number
    of slots whose state snapshot is due, their indices in snaps[:n]."""
    n = 0
    for k in range(n_slots):
        if SI[ACTIVE, k]:
            r = SI[ROBOT, k]
            if due[r]:
                if _slot_update(S, SI, J, k, R[R_TIME, r], R[R_DT, r]):
                    snaps[n] = k
                    n += 1
    due[:] = 0
    return n


def _saturate(J, start, stop):
    """gazebo_ros_control's EffortJointSaturationHandle on columns start..stop-1: the applied
    effort in J_EFFORT (sim/pybullet_hw.py: PybulletHW.write documents the rules)."""
    for c in range(start, stop):
        hi = J[J_EFFORT_LIMIT, c]
        lo = -hi
        pos = J[J_POS, c]
        if pos < J[J_LOWER, c]:
            lo = 0.0
        elif pos > J[J_UPPER, c]:
            hi = 0.0
        vel = J[J_VEL, c]
        vmax = J[J_VEL_LIMIT, c]
        if vel < -vmax:
            lo = 0.0
        elif vel > vmax:
            hi = 0.0
        cmd = J[J_CMD, c]
        if cmd < lo:
            cmd = lo
        elif cmd > hi:
            cmd = hi
        elif cmd != cmd:
            cmd = 0.0
        J[J_EFFORT, c] = cmd


def read_states(J, start, states, n):
    """Positions and velocities of pybullet.getJointStates' first n entries into columns
    start..start+n-1; returns the sum of the squared velocities, NaN when any value is not
    finite (the stepping loop's guard tests it: sim/guard.py). Plain Python: numba's typing of
    the nested tuples cost more (4.8 against 3.6 us for six joints)."""
    pos, vel = J[J_POS], J[J_VEL]
    total, squares = 0.0, 0.0
    for m in range(n):
        s = states[m]
        x, v = s[0], s[1]
        pos[start + m] = x
        vel[start + m] = v
        total += x
        squares += v * v
    return squares + 0.0 * total      # 0 * inf and 0 * NaN are NaN


class _Kernels:
    """The kernels in use: the Python functions above until the compiled ones are loaded."""
    slot_update = staticmethod(_slot_update)
    compute = staticmethod(_compute)
    saturate = staticmethod(_saturate)
    compiled = False


KERNELS = _Kernels()
_loading = {'thread': None, 'done': threading.Event(), 'go': threading.Event(),
            'delayed': False, 'cancel': False}
_loading_lock = threading.Lock()


def _compile():
    """Compile (or load from numba's cache) the kernels, run each once on empty arrays of the
    types the bank uses so the work is done here, then put them in KERNELS."""
    try:
        from numba import njit
    except ImportError:                       # pragma: no cover - numba is in requirements.txt
        return
    slot_update = njit(cache=True)(_slot_update)
    scope = dict(globals(), _slot_update=slot_update)   # _compute calls the compiled one
    compute = njit(cache=True)(types.FunctionType(_compute.__code__, scope, '_compute'))
    saturate = njit(cache=True)(_saturate)
    S, SI = np.zeros((SLOT_F, 1)), np.zeros((SLOT_I, 1), np.int64)
    J, R = np.zeros((JOINT_F, 1)), np.zeros((2, 1))
    slot_update(S, SI, J, 0, 0.0, 0.0)
    compute(S, SI, J, R, np.zeros(1, np.uint8), 0, np.zeros(1, np.int64))
    saturate(J, 0, 0)
    KERNELS.slot_update, KERNELS.compute, KERNELS.saturate = slot_update, compute, saturate
    KERNELS.compiled = True


def _compile_logged(delay=None):
    try:
        if delay is not None:
            _loading['go'].wait(delay)
            if _loading['cancel']:
                return
        _compile()
    except Exception:                         # pragma: no cover - the Python kernels stay
        logging.getLogger(__name__).exception('compiling the control kernels failed; the '
                                              'Python kernels stay in use')
    finally:
        _loading['done'].set()


def load_compiled_kernels(background=False, delay=None):
    """Compile the kernels once per process: now, or (background) in a daemon thread while the
    Python kernels serve, after `delay` s of wall time or as soon as a slot is started
    (ControlBank.set_active), whichever comes first. Later calls do nothing (a foreground call
    after a background one does not wait: see wait_compiled)."""
    with _loading_lock:
        if _loading['thread'] is not None:
            return
        _loading['thread'] = threading.Thread(target=_compile_logged, args=(delay,),
                                              name='control kernels', daemon=True)
        _loading['delayed'] = background and delay is not None
        if background:
            _loading['thread'].start()
            return
    _compile_logged()


def compile_soon():
    """A background load still waiting for its delay starts now."""
    _loading['go'].set()


def wait_compiled(timeout=None):
    """Until a started compilation has finished (True), or timeout s (False); a background load
    still waiting for its delay is called off (it never starts)."""
    if _loading['thread'] is None:
        return True
    if _loading['delayed'] and not _loading['go'].is_set():
        _loading['cancel'] = True
        _loading['go'].set()
    return _loading['done'].wait(timeout)


def _grow(array, size):
    out = np.zeros((array.shape[0], size), array.dtype)
    out[:, :array.shape[1]] = array
    return out


class RobotColumns:
    """One robot's place in the bank: row, its effort joints' columns start..stop."""
    __slots__ = ('bank', 'row', 'start', 'stop', 'joints', 'column')

    def __init__(self, bank, row, start, joints):
        self.bank, self.row, self.start, self.stop = bank, row, start, start + len(joints)
        self.joints = joints
        self.column = {j.name: start + n for n, j in enumerate(joints)}


class ControlBank:
    """See the module docstring. One per physics client (shared_bank); robots join at spawn,
    leave at delete."""

    def __init__(self, capacity=8):
        load_compiled_kernels()
        self.lock = threading.Lock()
        self.S = np.zeros((SLOT_F, capacity))
        self.SI = np.zeros((SLOT_I, capacity), np.int64)
        self.J = np.zeros((JOINT_F, capacity))
        self.R = np.zeros((2, capacity))
        self.due = np.zeros(capacity, np.uint8)
        self.snaps = np.zeros(capacity, np.int64)
        self.n_slots = 0
        self.n_joints = 0
        self.n_robots = 0
        self._free = []                # (row, start, joints) of deleted robots
        self.controllers = []          # slot -> controller (None: free)
        self.after_compute = []        # callables run once after the next compute()
        self.any_due = False

    # -- robots ---------------------------------------------------------------------------------
    def add_robot(self, effort_joints):
        """Columns for a robot's effort joints (JointData, in the order of its motor write):
        those of a deleted robot with as many joints when there are (so spawn/delete cycles do
        not grow the bank), else new ones."""
        free = next((f for f in self._free if f[2] == len(effort_joints)), None)
        if free is not None:
            self._free.remove(free)
            row, start, _n = free
            self.R[:, row] = 0.0
            self.due[row] = 0
            cols = RobotColumns(self, row, start, list(effort_joints))
            self._fill_columns(cols, effort_joints)
            return cols
        start = self.n_joints
        need = start + len(effort_joints)
        if need > self.J.shape[1]:
            self.J = _grow(self.J, max(need, 2 * self.J.shape[1]))
        if self.n_robots >= self.R.shape[1]:
            self.R = _grow(self.R, 2 * self.R.shape[1])
            self.due = np.zeros(self.R.shape[1], np.uint8)
        cols = RobotColumns(self, self.n_robots, start, list(effort_joints))
        self._fill_columns(cols, effort_joints)
        self.n_joints = need
        self.n_robots += 1
        return cols

    def _fill_columns(self, cols, effort_joints):
        start = cols.start
        for n, j in enumerate(effort_joints):
            c = start + n
            J = self.J
            J[J_LOWER, c], J[J_UPPER, c] = j.lower, j.upper
            J[J_EFFORT_LIMIT, c], J[J_VEL_LIMIT, c] = j.effort_limit, j.velocity_limit
            J[J_POS, c], J[J_VEL, c], J[J_CMD, c], J[J_EFFORT, c] = (
                j.position, j.velocity, j.command, j.effort)

    def remove_robot(self, cols):
        """Stop every slot of a robot; its row and columns go to the next robot added with as
        many effort joints."""
        for k, c in enumerate(self.controllers):
            if c is not None and self.SI[ROBOT, k] == cols.row:
                self.remove_slot(k)
        self._free.append((cols.row, cols.start, len(cols.joints)))

    # -- slots ----------------------------------------------------------------------------------
    def add_slot(self, controller, cols, joint, kind, gains):
        """A stopped slot for `controller` driving `joint` (columns `cols`); returns its index."""
        with self.lock:
            k = next((n for n, c in enumerate(self.controllers) if c is None), self.n_slots)
            if k == self.n_slots:
                if k >= self.S.shape[1]:
                    size = 2 * self.S.shape[1]
                    self.S, self.SI = _grow(self.S, size), _grow(self.SI, size)
                    self.snaps = np.zeros(size, np.int64)
                self.n_slots += 1
                self.controllers.append(controller)
            else:
                self.controllers[k] = controller
            self.S[:, k] = 0.0
            self.SI[:, k] = 0
            self.S[LOWER, k], self.S[UPPER, k] = joint.lower, joint.upper
            self.SI[JOINT, k] = cols.column[joint.name]
            self.SI[ROBOT, k] = cols.row
            self.SI[KIND, k] = kind
            self._set_gains(k, gains)
        return k

    def remove_slot(self, k):
        with self.lock:
            self.SI[ACTIVE, k] = 0
            self.controllers[k] = None

    def set_active(self, k, active):
        self.SI[ACTIVE, k] = 1 if active else 0
        if active and not KERNELS.compiled:
            compile_soon()

    def set_target(self, k, position, velocity=None):
        with self.lock:
            self._set_target(k, position, velocity)

    def set_targets(self, slots, positions):
        """Several targets at once (a group command): the loop sees all of them or none."""
        with self.lock:
            for k, value in zip(slots, positions):
                self._set_target(k, value, None)

    def _set_target(self, k, position, velocity):
        self.S[TGT_POS, k] = position
        if velocity is None:
            self.S[TGT_VEL, k] = 0.0
            self.SI[HAS_VEL, k] = 0
        else:
            self.S[TGT_VEL, k] = velocity
            self.SI[HAS_VEL, k] = 1

    def target(self, k):
        return float(self.S[TGT_POS, k])

    def gains(self, k):
        S = self.S
        return Gains(float(S[P, k]), float(S[I, k]), float(S[D, k]), float(S[IMAX, k]),
                     float(S[IMIN, k]), bool(self.SI[ANTIWINDUP, k]))

    def set_gains(self, k, gains):
        with self.lock:
            self._set_gains(k, gains)

    def _set_gains(self, k, gains):
        S = self.S
        S[P, k], S[I, k], S[D, k], S[IMAX, k], S[IMIN, k] = gains[:5]
        self.SI[ANTIWINDUP, k] = 1 if gains[5] else 0

    def reset_pid(self, k):
        S = self.S
        S[P_ERR_LAST, k] = S[P_ERR, k] = S[I_ERR, k] = S[D_ERR, k] = S[CMD, k] = 0.0

    # -- the loop -------------------------------------------------------------------------------
    def mark_due(self, row, time, period):
        """A robot's control update ran at `time` with `period`: its running slots update in the
        next compute()."""
        self.R[R_TIME, row] = time
        self.R[R_DT, row] = period
        self.due[row] = 1
        self.any_due = True

    def compute(self):
        """Update every running slot of every due robot (one kernel call); then each updated
        controller's state callback (every 10th update) and the queued after_compute calls."""
        if self.any_due:
            self.any_due = False
            with self.lock:
                n = KERNELS.compute(self.S, self.SI, self.J, self.R, self.due, self.n_slots,
                                    self.snaps)
            if n:
                controllers = self.controllers
                for k in self.snaps[:n].tolist():
                    c = controllers[k]
                    if c is not None:
                        c.state_updated()
        if self.after_compute:
            calls, self.after_compute = self.after_compute, []
            for fn in calls:
                fn()

    def update_slot(self, k, time, period):
        """One slot's update now (a controller's update() called outside the stepping loop)."""
        with self.lock:
            return KERNELS.slot_update(self.S, self.SI, self.J, k, time, period)

    def saturate(self, cols):
        KERNELS.saturate(self.J, cols.start, cols.stop)

    def saturate_all(self):
        """saturate() of every robot's columns, in one kernel call (the stepping loop's, every
        step, before the robots' motor writes)."""
        KERNELS.saturate(self.J, 0, self.n_joints)

    def snapshot_values(self, k):
        """(time, set_point, process_value, process_value_dot, error, time_step, command, p, i, d,
        i_clamp, antiwindup) of slot k's last snapshot update."""
        S = self.S
        values = S[[SNAP_TIME, SNAP_SET, SNAP_POS, SNAP_VEL, SNAP_ERR, SNAP_DT, SNAP_EFFORT,
                    SNAP_P, SNAP_I, SNAP_D, SNAP_IMAX], k].tolist()
        return values + [bool(self.SI[SNAP_AW, k])]


_shared = {}                       # key (a physics client) -> its ControlBank
_shared_lock = threading.Lock()


def shared_bank(key):
    """The ControlBank of every robot hardware of `key` (a pybullet physics client: its robots'
    controllers update together), made by the first that asks."""
    with _shared_lock:
        bank = _shared.get(key)
        if bank is None:
            bank = _shared[key] = ControlBank()
        return bank


def release_shared_bank(key):
    """The physics client `key` is gone: forget its bank (pybullet reuses client ids)."""
    with _shared_lock:
        _shared.pop(key, None)


class BankPid:
    """The Pid of a bank slot: the same interface as pid.Pid (gains, set_gains, reset, the error
    terms), its state in the bank's arrays."""
    __slots__ = ('bank', 'slot')
    _ROWS = {'p_error_last': P_ERR_LAST, 'p_error': P_ERR, 'i_error': I_ERR, 'd_error': D_ERR,
             'cmd': CMD}

    def __init__(self, bank, slot):
        object.__setattr__(self, 'bank', bank)
        object.__setattr__(self, 'slot', slot)

    @property
    def gains(self):
        return self.bank.gains(self.slot)

    def set_gains(self, p, i, d, i_max, i_min, antiwindup=False):
        self.bank.set_gains(self.slot, Gains(float(p), float(i), float(d), float(i_max),
                                             float(i_min), bool(antiwindup)))

    def reset(self):
        self.bank.reset_pid(self.slot)

    def __getattr__(self, name):
        row = BankPid._ROWS.get(name)
        if row is None:
            raise AttributeError(name)
        return float(self.bank.S[row, self.slot])

    def __setattr__(self, name, value):
        row = BankPid._ROWS.get(name)
        if row is None:
            raise AttributeError(name)
        self.bank.S[row, self.slot] = value

    def _as_pid(self):
        pid = Pid(*self.gains)
        for name in BankPid._ROWS:
            setattr(pid, name, getattr(self, name))
        return pid

    def _store(self, pid):
        for name in BankPid._ROWS:
            setattr(self, name, getattr(pid, name))

    def compute_command(self, error, dt):
        pid = self._as_pid()
        out = pid.compute_command(error, dt)
        self._store(pid)
        return out

    def compute_command_with_rate(self, error, error_dot, dt):
        pid = self._as_pid()
        out = pid.compute_command_with_rate(error, error_dot, dt)
        self._store(pid)
        return out
