"""The ROS graph a reliability run works on (bench/soak.py): a launch file of this package on the
current master, its nodes' pids and memory, kill -9 and a restart with the very command line
roslaunch gave the node, sim time, and topic watchers that check every float for NaN / inf.
"""
import math
import os
import signal
import subprocess
import threading
import time
import xmlrpc.client

from ..errors import GurdyError
from ..resources import artifacts_dir, resource
from .speed import ClockWatch
from ..tools.screenshot import stop_process_group

CALLER = '/gurdy_soak'
_STARTED = time.monotonic()


def say(text):
    """A progress line, with the wall seconds since the run started."""
    print('soak: [%5.1f s] %s' % (time.monotonic() - _STARTED, text), flush=True)


def wait_for(what, check, timeout, poll=0.05):
    """check()'s first true value within `timeout` wall s, else GurdyError naming `what`."""
    deadline = time.monotonic() + timeout
    while True:
        value = check()
        if value:
            return value
        if time.monotonic() > deadline:
            raise GurdyError('%s: not within %.0f s' % (what, timeout))
        time.sleep(poll)


def wait_for_or_none(check, timeout, poll=0.05):
    """check()'s first true value within `timeout` wall s, else None."""
    try:
        return wait_for('', check, timeout, poll)
    except GurdyError:
        return None


def artifacts_log(name):
    path = artifacts_dir(name)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    open(path, 'w').close()
    return path


def node_uri(name):
    """The XML-RPC URI of node `name`, or None."""
    import rosgraph
    try:
        return rosgraph.Master(CALLER).lookupNode(name)
    except (rosgraph.MasterError, OSError):
        return None


def node_pid(name, timeout=2.0):
    """The pid of node `name` (its getPid over XML-RPC), or None when it does not answer."""
    uri = node_uri(name)
    if uri is None:
        return None
    import socket
    previous = socket.getdefaulttimeout()
    socket.setdefaulttimeout(timeout)
    try:
        code, _, pid = xmlrpc.client.ServerProxy(uri).getPid(CALLER)
        return pid if code == 1 else None
    except (OSError, xmlrpc.client.Error):
        return None
    finally:
        socket.setdefaulttimeout(previous)


def rss(pid):
    """Resident memory of a process in bytes."""
    import psutil
    return psutil.Process(pid).memory_info().rss


def graph_names(prefix):
    """Topics, services and parameters whose name starts with `prefix` (the master's view)."""
    import rosgraph
    master = rosgraph.Master(CALLER)
    pubs, subs, srvs = master.getSystemState()
    names = {n for group in (pubs, subs, srvs) for n, nodes in group if nodes}
    names |= set(master.getParamNames())
    return sorted(n for n in names if n == prefix or n.startswith(prefix + '/'))


class LaunchedGraph:
    """`roslaunch my_gurdy_description <launch> <args>` in its own process group; `command(node)`
    is the command line roslaunch runs the node with (from the same launch configuration, or
    from `extra`, another (launch, args) whose nodes may be started alone)."""

    def __init__(self, launch, args, log_path, extra=None):
        self.launch, self.args, self.log_path = launch, list(args), log_path
        self.extra = extra
        self.proc = None
        self.restarted = []
        self._config = None
        self._lock = threading.Lock()

    def start(self):
        log = open(self.log_path, 'a')
        try:
            self.proc = subprocess.Popen(['roslaunch', 'my_gurdy_description', self.launch]
                                         + self.args, stdout=log, stderr=subprocess.STDOUT,
                                         start_new_session=True)
        finally:
            log.close()
        return self

    def _nodes(self):
        with self._lock:
            if self._config is None:
                import roslaunch.config
                self._config = [roslaunch.config.load_config_default(
                    [(resource('launch', launch), list(args))], None)
                    for launch, args in [(self.launch, self.args)] + ([self.extra] if self.extra
                                                                      else [])]
        return [n for config in self._config for n in config.nodes]

    def full_name(self, name):
        """The node's graph name (/ns/name) of launch node `name`."""
        for node in self._nodes():
            if node.name == name:
                return (node.namespace.rstrip('/') + '/' + node.name) if node.namespace \
                    else '/' + node.name
        raise GurdyError('no node %s in %s' % (name, self.launch))

    def command(self, name):
        import roslaunch.node_args
        for node in self._nodes():
            if node.name == name:
                args = roslaunch.node_args.create_local_process_args(node, node.machine)
                if node.namespace and node.namespace != '/':
                    args.append('__ns:=' + node.namespace.rstrip('/'))
                return args
        raise GurdyError('no node %s in %s' % (name, self.launch))

    def run(self, name, log_path=None, more_args=()):
        """Start launch node `name` again, alone (output to log_path, else the launch's log),
        with `more_args` after its own."""
        log = open(log_path or self.log_path, 'a')
        try:
            proc = subprocess.Popen(self.command(name) + list(more_args), stdout=log,
                                    stderr=subprocess.STDOUT,
                                    start_new_session=True)
        finally:
            log.close()
        self.restarted.append(proc)
        return proc

    def kill9(self, name):
        """kill -9 the running node `name` (a launch node name); returns its pid."""
        pid = wait_for('pid of %s' % name, lambda: node_pid(self.full_name(name)), 10.0)
        os.kill(pid, signal.SIGKILL)
        wait_for('%s gone' % name, lambda: not alive(pid), 10.0)
        return pid

    def stop(self):
        for proc in self.restarted + ([self.proc] if self.proc else []):
            stop_process_group(proc, grace=15.0)
        self.restarted = []


def alive(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    try:            # a zombie is gone for our purposes
        with open('/proc/%d/stat' % pid) as f:
            return f.read().split(') ', 1)[1][0] != 'Z'
    except OSError:
        return False


# ------------------------------------------------------------------------------ watching topics
def _float_checker(msg_class):
    """A function msg -> list of non-finite field paths, for one message class."""
    plan = []
    for slot, kind in zip(msg_class.__slots__, msg_class._slot_types):
        base = kind.split('[')[0]
        is_array = kind.endswith(']')
        if base in ('float64', 'float32'):
            plan.append((slot, 'floats' if is_array else 'float', None))
        elif '/' in base or base in ('Header', 'time', 'duration'):
            if base in ('time', 'duration') or base == 'Header':
                continue
            import roslib.message
            sub = roslib.message.get_message_class(base)
            if sub is not None:
                plan.append((slot, 'msgs' if is_array else 'msg', _float_checker(sub)))

    def check(msg, prefix=''):
        bad = []
        for slot, how, sub in plan:
            value = getattr(msg, slot)
            if how == 'float':
                if not math.isfinite(value):
                    bad.append(prefix + slot)
            elif how == 'floats':
                if value and not math.isfinite(math.fsum(value)):
                    bad.append(prefix + slot)
            elif how == 'msg':
                bad += sub(value, prefix + slot + '.')
            else:
                for k, item in enumerate(value):
                    bad += sub(item, '%s%s[%d].' % (prefix, slot, k))
        return bad
    return check


class TopicWatch:
    """Every message of one topic: count, arrival wall times, and the non-finite values seen."""

    def __init__(self, topic, msg_class, keep_times=False):
        import rospy
        self.topic = topic
        self.count = 0
        self.nonfinite = []          # (field paths) of messages with NaN / inf, first 10
        self.nonfinite_count = 0
        self.last = None
        self.times = [] if keep_times else None
        self._check = _float_checker(msg_class)
        self._lock = threading.Lock()
        self.sub = rospy.Subscriber(topic, msg_class, self._on_msg, queue_size=100)

    def _on_msg(self, msg):
        bad = self._check(msg)
        with self._lock:
            self.count += 1
            self.last = msg
            if self.times is not None:
                self.times.append(time.monotonic())
            if bad:
                self.nonfinite_count += 1
                if len(self.nonfinite) < 10:
                    self.nonfinite.append(bad)

    def rate(self, since):
        """Messages per wall second since monotonic time `since`."""
        with self._lock:
            n = sum(1 for t in self.times if t >= since)
        return n / max(1e-9, time.monotonic() - since)

    def close(self):
        self.sub.unregister()


def watch_all_topics(exclude=()):
    """A TopicWatch on every topic the master lists (types from the master), but `exclude`."""
    import rosgraph
    import roslib.message
    watches = []
    for topic, kind in rosgraph.Master(CALLER).getTopicTypes():
        if topic in exclude:
            continue
        cls = roslib.message.get_message_class(kind)
        if cls is not None:
            watches.append(TopicWatch(topic, cls))
    return watches


class SimClock(ClockWatch):
    """The latest /clock (sim seconds), and waiting for sim time to pass."""

    @property
    def now(self):
        return self.sim

    def wait_advance(self, seconds, timeout):
        """Until sim time advanced `seconds` from now (GurdyError after `timeout` wall s)."""
        wait_for('/clock', lambda: self.now is not None, timeout)
        start = self.now
        wait_for('%g s of sim time' % seconds, lambda: self.now - start >= seconds, timeout)
