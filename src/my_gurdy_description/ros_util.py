"""Small rospy helpers shared by the simulator's ROS adapters."""
import warnings

import rospy


def sim_publisher(topic, msg_type, latch=False):
    """A synchronous rospy Publisher (queue_size=None) for the simulation loop's topics.

    rospy's queued publishers hand every message to a writer thread per subscriber and then
    `time.sleep(0)` to let it run: ~100 us of GIL hand-over per subscriber and message, which at
    1 kHz (/clock) or in fast mode costs more than the physics. Writing synchronously from the
    loop costs ~10 us per subscriber (local TCP, small messages; a subscriber that stops reading
    would block the loop once the kernel's socket buffer is full, i.e. after seconds)."""
    with warnings.catch_warnings():
        warnings.simplefilter('ignore')   # rospy warns about queue_size=None
        return rospy.Publisher(topic, msg_type, queue_size=None, latch=latch)


def run_timer_node(node_name, make, default_rate=50.0):
    """init_node, build the node object with make() (GurdyError -> one logged line, exit 1),
    then call its tick() at ~rate Hz (ROS time) until shutdown. Returns the exit code."""
    from .errors import GurdyError
    rospy.init_node(node_name)
    try:
        rate = float(rospy.get_param('~rate', default_rate))
        if not rate > 0:
            raise GurdyError('~rate must be > 0, got %r' % rate)
        node = make()
    except GurdyError as exc:
        rospy.logerr('%s: %s', node_name, exc)
        return 1
    rospy.Timer(rospy.Duration(1.0 / rate), node.tick)
    rospy.spin()
    return 0


def wait_for_service(service, timeout=None, poll=0.02):
    """rospy.wait_for_service, polling the master every `poll` s instead of every 0.3 s (a node
    waiting for a service that appears while it waits went on 0.15 s late on average).

    timeout in s (None: forever); raises rospy.ROSException on timeout, ROSInterruptException
    on shutdown, as rospy's."""
    import time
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
