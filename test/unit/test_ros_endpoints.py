"""ros_util.endpoints_after: the ROS endpoints a block makes under a lock are made after the lock
is released (rospy's public calls, one thread, the blocks' order); until then they have no
connections and publish nowhere; what cannot be made is one line in the block's errors; an
endpoint made and ended in one block is never made. No master: rospy makes publishers without
one."""
import threading

from std_msgs.msg import Float64

from my_gurdy_description import ros_util


def test_made_after_the_lock_then_the_rospy_object():
    lock = threading.Lock()
    with ros_util.endpoints_after(lock) as batch:
        pub = ros_util.sim_publisher('/endpoints_test/a', Float64)
        assert lock.locked() and isinstance(pub, ros_util.Later)
        assert pub.get_num_connections() == 0
        pub.publish(Float64(1.0))                    # nowhere, and no error
    assert not lock.locked() and batch.errors == []
    assert pub.resolved_name == '/endpoints_test/a'  # the rospy Publisher's, made
    with ros_util.endpoints_after(lock) as batch:
        pub.unregister()
        assert pub.impl is not None                  # still registered under the lock
    assert pub.impl is None and batch.errors == []   # unregistered after it


def test_made_and_ended_in_one_block_is_never_made():
    with ros_util.endpoints_after(threading.Lock()) as batch:
        pub = ros_util.sim_publisher('/endpoints_test/never', Float64)
        pub.unregister()
    assert batch.errors == [] and pub._real is None


def test_what_cannot_be_made_is_one_line():
    def refused():
        raise ValueError('no such thing')
    with ros_util.endpoints_after(threading.Lock()) as batch:
        later = ros_util._endpoint(refused, 'x')
        ros_util.sim_publisher('/endpoints_test/b', Float64)
    assert batch.errors == ['ValueError: no such thing'] and later._real is None


def test_outside_a_block_the_rospy_object_at_once():
    pub = ros_util.sim_publisher('/endpoints_test/c', Float64)
    assert not isinstance(pub, ros_util.Later)
    pub.unregister()
