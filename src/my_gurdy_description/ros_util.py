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
