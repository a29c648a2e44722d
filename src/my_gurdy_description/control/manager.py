"""controller_manager::ControllerManager (ros_control noetic-devel), ROS-free.

Threads: load / unload / request_switch / list are called from service threads (serialise them,
as upstream's services lock does); update() runs in the simulator loop. As upstream, a switch is
validated in the caller's thread and carried out by the next update() (so starting() sees the
state the loop has just read), and switch() waits for it: with the simulation paused a switch
waits (timeout 0 = forever, as upstream). reset() (for /gazebo/reset_simulation) makes the next
update() restart every running controller first, as gazebo_ros_control's reset_controllers.
Messages carry upstream's texts and go to `log` (error/warn/info/debug methods).
"""
import math
import threading
import time as _time
from collections import OrderedDict
from typing import List, NamedTuple, Tuple

from ..errors import GurdyError
from .controllers import BASE_CLASS, RUNNING, STOPPED
from .types import ALL_TYPES

BEST_EFFORT, STRICT = 1, 2     # controller_manager_msgs/SwitchController


def legal_name(name):
    """A relative ROS graph name (rosgraph's rules): a controller's parameters and topics
    live under it."""
    import rosgraph.names
    return (isinstance(name, str) and bool(name) and rosgraph.names.is_legal_name(name)
            and not name.startswith(('/', '~')))
WAIT_SLICE = 0.05              # s, how often a waiting switch checks for close()


class ControllerInfo(NamedTuple):
    """controller_manager_msgs/ControllerState contents."""
    name: str
    state: str
    type: str
    claimed_resources: List[Tuple[str, List[str]]]


class RecordingLog:
    """A log that keeps (level, text) pairs; the default when no log is given."""

    def __init__(self):
        self.records = []

    def _add(self, level, text):
        self.records.append((level, text))

    def error(self, text):
        self._add('error', text)

    def warn(self, text):
        self._add('warn', text)

    def info(self, text):
        self._add('info', text)

    def debug(self, text):
        self._add('debug', text)

    def texts(self, level=None):
        return [t for lv, t in self.records if level is None or lv == level]


class SwitchRequest:
    """A validated switch waiting for the control loop."""

    def __init__(self, stop, start):
        self.stop = stop
        self.start = start
        self.done = threading.Event()
        self.cancelled = False


class ControllerManager:
    """Loads controllers by name from parameters (`<ns>/<name>/type` and the controller's own
    params, through `get_params(namespace) -> dict or None`), switches them and updates the
    running ones. `on_load(controller)` / `on_unload(controller)` hooks attach and remove ROS I/O;
    on_load may raise GurdyError to fail the load."""

    def __init__(self, hw, namespace='/', get_params=None, log=None, types=None):
        self.hw = hw
        self.namespace = '/'.join(p for p in namespace.split('/') if p)
        self.get_params = get_params or (lambda ns: None)
        self.log = log if log is not None else RecordingLog()
        self.types = ALL_TYPES if types is None else dict(types)
        self.on_load = None
        self.on_unload = None
        self._controllers = OrderedDict()
        self._lock = threading.RLock()
        self._switch_lock = threading.Lock()
        self._active = ()
        self._calls = ()           # the running controllers that the bank does not update
        self._bank = getattr(hw, 'bank', None)
        self._bank_row = hw.bank_columns.row if self._bank is not None else None
        self._pending = None
        self._reset_requested = False
        self._closed = False

    # -- queries -----------------------------------------------------------------------------
    def controller_namespace(self, name):
        return '/%s/%s' % (self.namespace, name) if self.namespace else '/' + name

    def controller(self, name):
        return self._controllers.get(name)

    def list_types(self):
        """[(type, base_class)], as list_controller_types."""
        return [(t, BASE_CLASS) for t in sorted(self.types)]

    def list(self):
        with self._lock:
            return [ControllerInfo(n, c.state, c.TYPE, c.claimed_resources)
                    for n, c in self._controllers.items()]

    # -- load / unload -----------------------------------------------------------------------
    def load(self, name):
        with self._lock:
            if name in self._controllers:
                return self._fail("A controller named '%s' was already loaded inside the "
                                  "controller manager" % name)
            if not legal_name(name):
                return self._fail("Could not load controller '%s' because its name is not a "
                                  "legal ROS name (letters, digits, _ and /, each part starting "
                                  "with a letter)" % name)
            ns = self.controller_namespace(name)
            params = self.get_params(ns)
            type_name = params.get('type') if isinstance(params, dict) else None
            if not isinstance(type_name, str):
                return self._fail(
                    "Could not load controller '%s' because the type was not specified. Did you "
                    "load the controller configuration on the parameter server (namespace: '%s')?"
                    % (name, ns))
            cls = self.types.get(type_name)
            if cls is None:
                self.log.error("Could not load controller '%s' because controller type '%s' does "
                               "not exist." % (name, type_name))
                return self._fail("Use 'rosservice call controller_manager/list_controller_types' "
                                  "to get the available types")
            controller = cls()
            try:
                controller.init(name, params, self.hw, ns)
                if self.on_load is not None:
                    self.on_load(controller)
            except GurdyError as exc:
                self.log.error(str(exc))
                return self._fail("Initializing controller '%s' failed" % name)
            self._controllers[name] = controller
            self.log.debug("Successfully load controller '%s'" % name)
            return True

    def unload(self, name):
        with self._lock:
            controller = self._controllers.get(name)
            if controller is None:
                return self._fail("Could not unload controller with name '%s' because no "
                                  "controller with this name exists" % name)
            if controller.state == RUNNING:
                return self._fail("Could not unload controller with name '%s' because it is "
                                  "still running" % name)
            del self._controllers[name]
            controller.release()
            if self.on_unload is not None:
                self.on_unload(controller)
            return True

    # -- switch ------------------------------------------------------------------------------
    def request_switch(self, start, stop, strictness=STRICT, start_asap=False):
        """Validate a switch (upstream's checks and texts); None if refused, else the queued
        SwitchRequest that the next update() carries out. start_asap changes nothing here
        (no hardware interface switching)."""
        if strictness == 0:
            self.log.warn("Controller Manager: To switch controllers you need to specify a "
                          "strictness level of controller_manager_msgs::SwitchController::STRICT "
                          "(%d) or ::BEST_EFFORT (%d). Defaulting to ::BEST_EFFORT."
                          % (STRICT, BEST_EFFORT))
            strictness = BEST_EFFORT
        if strictness not in (BEST_EFFORT, STRICT):
            return self._fail('Controller Manager: strictness must be %d (BEST_EFFORT) or %d '
                              '(STRICT), got %r; nothing was switched'
                              % (BEST_EFFORT, STRICT, strictness), None)
        strict = strictness == STRICT
        with self._lock:
            stop_req = self._lookup(stop, 'stop', strict)
            start_req = self._lookup(start, 'start', strict) if stop_req is not None else None
            if start_req is None:
                return None
            claimed = []
            for c in self._controllers.values():
                in_stop, in_start, running = c in stop_req, c in start_req, c.state == RUNNING
                if not running and in_stop:
                    if strict:
                        return self._fail("Could not stop controller '%s' since it is not "
                                          "running" % c.name, None)
                    in_stop = False
                if running and not in_stop and in_start:
                    if strict:
                        return self._fail("Controller '%s' is already running" % c.name, None)
                    in_start = False
                if in_start or (running and not in_stop):
                    claimed.append(c)
            if self._conflict(claimed):
                return self._fail('Could not switch controllers, due to resource conflict', None)
            request = SwitchRequest(stop_req, start_req)
            self._pending = request
            return request

    def switch(self, start, stop, strictness=STRICT, start_asap=False, timeout=0.0):
        """request_switch, then wait (wall time; 0 = forever) for the loop to carry it out.
        A NaN or infinite timeout is refused (upstream's ros::Duration makes no sense of it)."""
        if not isinstance(timeout, (int, float)) or not math.isfinite(timeout):
            return self._fail('Controller Manager: switch timeout must be a finite number of '
                              'seconds (0 waits forever), got %r; nothing was switched'
                              % (timeout,))
        request = self.request_switch(start, stop, strictness, start_asap)
        return request is not None and self.wait(request, timeout)

    def wait(self, request, timeout=0.0):
        deadline = _time.monotonic() + timeout if timeout > 0 else None
        while not request.done.wait(WAIT_SLICE):
            if self._closed or (deadline is not None and _time.monotonic() > deadline):
                with self._switch_lock:
                    if request.done.is_set():
                        return True
                    request.cancelled = True
                    if self._pending is request:
                        self._pending = None
                self.log.debug('Time Out while Switching the controllers. Exiting cleanly')
                if self._closed:
                    self.log.error('Controller Manager: switch not done: the controller manager '
                                   'shut down')
                else:
                    self.log.error('Controller Manager: switch timed out after %g s: no control '
                                   'update ran to carry it out (is the simulation paused?); '
                                   'nothing was switched' % timeout)
                return False
        return True

    def reset(self, time=None):
        """Restart every running controller (stopping + starting) at the next update()."""
        self._reset_requested = True

    def restart_now(self, time):
        """Restart every running controller at once (the caller holds the loop still and has
        read the hardware): they hold the current positions, PIDs zeroed. A command that
        arrives afterwards, before the next update(), is kept."""
        self._reset_requested = False
        for c in self._active:
            c.stopping(time)
            c.starting(time)

    def reload_libraries(self, force_kill, timeout=0.0):
        """reload_controller_libraries: refuses while controllers are loaded unless force_kill."""
        with self._lock:
            names = list(self._controllers)
            if names and not force_kill:
                return self._fail("Controller manager: Cannot reload controller libraries because "
                                  "there are still %i controllers running" % len(names))
            if names:
                self.log.info('Controller manager: Killing all running controllers')
                if not self.switch([], names, BEST_EFFORT, timeout=timeout):
                    return self._fail('Controller manager: Cannot reload controller libraries '
                                      'because failed to stop running controllers')
                for name in names:
                    self.unload(name)
            self.log.info("Controller manager: reloaded controller libraries for "
                          "'controller_interface'")
            return True

    def close(self):
        """Release any thread waiting for a switch (the loop is going away)."""
        self._closed = True

    # -- the control loop --------------------------------------------------------------------
    def update(self, time, period):
        """Called every control period by the simulator loop (sim time and period in s)."""
        if self._reset_requested:
            self._reset_requested = False
            for c in self._active:
                c.stopping(time)
                c.starting(time)
        for c in self._calls:
            c.update(time, period)
        bank = self._bank
        if bank is not None:
            # the bank updates the vectorised controllers after every robot's hooks ran; a
            # switch is carried out after that, as upstream does after the updates
            bank.mark_due(self._bank_row, time, period)
            if self._pending is not None:
                bank.after_compute.append(lambda: self._apply_switch(time))
        elif self._pending is not None:
            self._apply_switch(time)

    def switch_now(self, start, stop, time, strictness=STRICT):
        """request_switch carried out at once (the caller holds the loop still); True when done."""
        request = self.request_switch(start, stop, strictness)
        if request is None:
            return False
        self._apply_switch(time)
        return request.done.is_set()

    def _apply_switch(self, time):
        with self._switch_lock:
            request, self._pending = self._pending, None
            if request is None or request.cancelled:
                return
            for c in request.stop:
                if c.state == RUNNING:
                    c.stopping(time)
                    c.state = STOPPED
            for c in request.start:
                c.starting(time)
                c.state = RUNNING
            self._active = tuple(c for c in self._controllers.values() if c.state == RUNNING)
            self._calls = tuple(c for c in self._active if not c.vectorised)
            request.done.set()

    # -- helpers -----------------------------------------------------------------------------
    def _fail(self, text, result=False):
        self.log.error(text)
        return result

    def _lookup(self, names, verb, strict):
        found = []
        for name in names:
            c = self._controllers.get(name)
            if c is not None:
                found.append(c)
                continue
            text = ("Could not %s controller with name '%s' because no controller with this name "
                    "exists" % (verb, name))
            if strict:
                return self._fail(text, None)
            self.log.debug(text)
        return found

    def _conflict(self, controllers):
        """hardware_interface::RobotHW::checkForConflict: a resource claimed twice."""
        owners = OrderedDict()
        for c in controllers:
            for _iface, resources in c.claimed_resources:
                for r in resources:
                    owners.setdefault(r, []).append(c.name)
        conflict = False
        for resource in sorted(owners):
            if len(owners[resource]) > 1:
                self.log.warn('Resource conflict on [%s].  Controllers = [%s]'
                              % (resource, ''.join(n + ', ' for n in owners[resource])))
                conflict = True
        return conflict
