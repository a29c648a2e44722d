"""Small rospy helpers shared by the simulator's ROS adapters."""
import contextlib
import logging
import queue
import re
import threading
import time
import warnings

import rospy

_PART = re.compile(r'^[A-Za-z][A-Za-z0-9_]*$')


def check_ros_name(name, what, private=False):
    """GurdyError unless `name` is a legal ROS graph name (letters, digits, _ and /, every part
    starting with a letter; a private ~name only if `private`). rospy would take an illegal one
    and the master refuse it later, in another thread: checked first, the refusal is one clear
    line."""
    import rosgraph.names
    from .errors import GurdyError
    parts = name[1 if private and name.startswith('~') else 0:].split('/') \
        if isinstance(name, str) else ['']
    # rosgraph's check looks at the first character only: '/1st' would pass it
    if not isinstance(name, str) or not rosgraph.names.is_legal_name(name) or \
            not all(_PART.match(p) for p in parts if p):
        raise GurdyError("%s '%s' is not a legal ROS name (letters, digits, _ and /, each part "
                         "starting with a letter)" % (what, name))
    return name


# characters of a model name: a file name's limit (NAME_MAX); the name becomes a namespace, tf
# frames and log and bag file names
MODEL_NAME_MAX = 255


def check_model_name(name):
    """GurdyError unless `name` can name a model: not empty, no whitespace or control
    characters, no '/' (it may become the robot's namespace) and no '::' (Gazebo's scope
    separator: 'model::link' names a link in reference frames)."""
    from .errors import GurdyError
    if not isinstance(name, str) or not name:
        raise GurdyError('model name is empty')
    if len(name) > MODEL_NAME_MAX:
        raise GurdyError('model name is %d characters long: at most %d'
                         % (len(name), MODEL_NAME_MAX))
    bad = [c for c in name if c.isspace() or not c.isprintable() or c == '/']
    if bad or '::' in name:
        raise GurdyError("model name %r: no whitespace, control characters, '/' or '::' allowed"
                         % name)
    return name


class _ShutdownRace(logging.Filter):
    """Drops rospy's traceback of a subscriber thread reading a socket its own shutdown has just
    closed (`OSError: [Errno 9] Bad file descriptor` in receive_once): a race inside rospy's
    signal_shutdown, harmless, that left a traceback in a node's log on some exits."""

    def filter(self, record):
        return not (record.levelno >= logging.ERROR and rospy.core.is_shutdown()
                    and 'Bad file descriptor' in record.getMessage())


def init_node(name, **kwargs):
    """rospy.init_node, with rospy's shutdown race kept out of the node's log."""
    rospy.init_node(name, **kwargs)
    logger = logging.getLogger('rospy.internal')
    if not any(isinstance(f, _ShutdownRace) for f in logger.filters):
        logger.addFilter(_ShutdownRace())
    _cache_rosout_flag()


# rospy reads this parameter for every log line it sends to /rosout (rospy/impl/rosout.py) through
# its parameter cache, but an unset parameter is never cached (an empty value raises KeyError), so
# each rospy.loginfo asked the master: with the master stopped, a log line in the simulation
# loop's lock (a spawn's "Spawned model") stopped the loop. Set to rosout's own default (false)
# where nobody set it, rospy caches it at the first log line, and a value set later still reaches
# the cache (rospy subscribes to the parameter).
ROSOUT_FLAG = '/rosout_disable_topics_generation'


def _cache_rosout_flag():
    """ROSOUT_FLAG set (false) on the master unless it is set, then read through rospy's cache
    (two master calls at start, none per log line)."""
    try:
        if not rospy.has_param(ROSOUT_FLAG):
            rospy.set_param(ROSOUT_FLAG, False)
        rospy.get_param_cached(ROSOUT_FLAG)
    except (KeyError, OSError):
        pass


def sim_publisher(topic, msg_type, latch=False):
    """A synchronous rospy Publisher (queue_size=None) for the simulation loop's topics
    (GurdyError for an illegal topic name, see check_ros_name).

    rospy's queued publishers hand every message to a writer thread per subscriber and then
    `time.sleep(0)` to let it run: ~100 us of GIL hand-over per subscriber and message, which at
    1 kHz (/clock) or in fast mode costs more than the physics. Writing synchronously from the
    loop costs ~10 us per subscriber (local TCP, small messages; a subscriber that stops reading
    would block the loop once the kernel's socket buffer is full, i.e. after seconds). Inside
    endpoints_after(), a Later made after the lock."""
    check_ros_name(topic, 'topic', private=True)

    def make():
        with warnings.catch_warnings():
            warnings.simplefilter('ignore')   # rospy warns about queue_size=None
            return rospy.Publisher(topic, msg_type, queue_size=None, latch=latch)
    return _endpoint(make, topic)


def leave_clock():
    """Unsubscribe this node from /clock (rospy subscribes every node when /use_sim_time is set;
    its rospy time stays at the last /clock it got). rospy has no call for it, so this reaches
    into rospy.impl.simtime. The spawner does it once its controllers started: it only waits on
    the wall clock then, and a Ctrl-C while its /clock subscription took 1000 messages a second
    (fast mode) could leave rospy's shutdown hanging (rostest spawner, test_stopped_loads_only)."""
    from rospy.impl import simtime
    sub = getattr(simtime, '_clock_sub', None)
    if sub is not None:
        sub.unregister()
        simtime._clock_sub = None


def wait_for_service(service, timeout=None, poll=0.02):
    """rospy.wait_for_service, polling the master every `poll` s instead of every 0.3 s (a node
    waiting for a service that appears while it waits went on 0.15 s late on average).

    timeout in s (None: forever); raises rospy.ROSException on timeout, ROSInterruptException
    on shutdown, as rospy's."""
    import rosgraph
    resolved = rospy.resolve_name(service)
    master = rosgraph.Master(rospy.get_name())
    deadline = None if timeout is None else time.monotonic() + timeout
    while not rospy.is_shutdown():
        try:
            master.lookupService(resolved)
        except (rosgraph.MasterError, OSError):
            pass
        else:    # registered: rospy's own wait probes the connection, at once this time
            left = None if deadline is None else max(deadline - time.monotonic(), poll)
            rospy.wait_for_service(resolved, timeout=left)
            return
        if deadline is not None and time.monotonic() >= deadline:
            raise rospy.ROSException('timeout exceeded while waiting for service %s' % resolved)
        time.sleep(poll)
    raise rospy.ROSInterruptException('rospy shutdown')


# ------------------------------------------------------------ ROS endpoints after a lock
# rospy tells the master about a publisher, subscriber or service when it is made (and when it
# is unregistered), synchronously, retrying while the master does not answer. A thread inside
# endpoints_after(lock) gets a Later in their place: the endpoint is made (or unregistered) by
# one thread after the lock is released, in the order the locks ended, with rospy's public calls.
_COLLECTING = threading.local()
_BATCHES = queue.Queue()        # Batches, in the order their locks ended
_WORKER = []                    # the one thread that runs them
_WORKER_LOCK = threading.Lock()


class Batch:
    """The endpoint work of one endpoints_after() block: `errors` (one line each) once done."""

    def __init__(self):
        self.work = []
        self.errors = []
        self.done = threading.Event()

    def run(self):
        for call, what in self.work:
            try:
                call()
            except Exception as exc:        # reported to the block's thread
                self.errors.append('%s%s: %s' % (what, type(exc).__name__, exc))
        self.done.set()


class Later:
    """A rospy Publisher, Subscriber or Service made after the lock (see endpoints_after): until
    then it has no connections and what is published on it goes nowhere (nobody can be connected
    to an endpoint the master does not know; nor is a latched message kept); then every call is
    the rospy object's."""

    def __init__(self, make, name, batch):
        self._make, self._real, self.name, self._batch = make, None, name, batch

    def _made(self):
        if self._make is not None:
            self._real, self._make = self._make(), None

    def publish(self, *args, **kwargs):
        real = self._real
        if real is not None:
            real.publish(*args, **kwargs)

    def get_num_connections(self):
        real = self._real
        return 0 if real is None else real.get_num_connections()

    def _end(self, method, *args):
        batch = getattr(_COLLECTING, 'batch', None)
        if batch is not None and batch is self._batch:     # ended in the block that made it
            self._make = None
            return

        def call():         # after the work of the block that made it (batches run in order)
            if self._real is not None:
                getattr(self._real, method)(*args)
            self._make = None
        if batch is None:
            call()
        else:
            batch.work.append((call, '%s %s: ' % (method, self.name)))

    def unregister(self):
        self._end('unregister')

    def shutdown(self, reason=''):
        self._end('shutdown', reason)

    def __getattr__(self, name):
        if name.startswith('_') or self._real is None:
            raise AttributeError(name)
        return getattr(self._real, name)


def _endpoint(make, name):
    """make() now, or a Later for it in a thread inside endpoints_after()."""
    batch = getattr(_COLLECTING, 'batch', None)
    if batch is None:
        return make()
    later = Later(make, name, batch)
    batch.work.append((later._made, ''))
    return later


def after_lock(call, what):
    """call() now, or, in a thread inside endpoints_after(), after the lock with the block's
    endpoints, in the order given (a parameter read: the master's answer)."""
    batch = getattr(_COLLECTING, 'batch', None)
    if batch is None:
        call()
    else:
        batch.work.append((call, what + ': '))


def sim_service(name, service_class, handler):
    """rospy.Service(name, service_class, handler), made after the lock inside
    endpoints_after() (GurdyError for an illegal name, see check_ros_name)."""
    check_ros_name(name, 'service', private=True)
    return _endpoint(lambda: rospy.Service(name, service_class, handler), name)


def sim_subscriber(topic, msg_type, callback, **kwargs):
    """rospy.Subscriber(topic, msg_type, callback, **kwargs), made after the lock inside
    endpoints_after() (GurdyError for an illegal name)."""
    check_ros_name(topic, 'topic', private=True)
    return _endpoint(lambda: rospy.Subscriber(topic, msg_type, callback, **kwargs), topic)


def _make_endpoints():
    while True:
        _BATCHES.get().run()


@contextlib.contextmanager
def endpoints_after(lock):
    """Hold `lock` for the body; the ROS endpoints the body makes (sim_publisher, sim_service,
    sim_subscriber) or unregisters (of those), and its after_lock() calls, are made after it is
    released, by one thread in the order the locks ended, and waited for before the block ends.
    Yields the Batch: its `errors` say what failed. So a spawn or delete holds the simulation's
    lock only for the simulation's part: a master that does not answer (stopped, busy) delays
    that call's reply, never the loop nor the other services."""
    with _WORKER_LOCK:
        if not _WORKER:
            _WORKER.append(threading.Thread(target=_make_endpoints, name='ros_endpoints',
                                            daemon=True))
            _WORKER[0].start()
    batch = Batch()
    with lock:
        _COLLECTING.batch = batch
        try:
            yield batch
        finally:
            _COLLECTING.batch = None
            if batch.work:
                _BATCHES.put(batch)
            else:
                batch.done.set()
    while not batch.done.wait(0.1) and not rospy.is_shutdown():
        pass
