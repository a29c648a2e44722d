"""Tools that run a launch file on a private master: start it, wait for sim time and Gurdy.

Used by `make demo` (tools/demo.py) and the ROS-level walking benchmark (bench/walk_ros.py).
"""
import subprocess
import time

from my_gurdy_description.errors import GurdyError

READY_TIMEOUT = 120.0       # wall s for the simulation to publish joint_states


def start_launch(launch_file, args, log_path, say=print):
    """`roslaunch my_gurdy_description <launch_file> <args>` in its own process group, output
    in log_path."""
    command = ['roslaunch', 'my_gurdy_description', launch_file] + list(args)
    say('starting the simulation: %s (output in %s)' % (' '.join(command), log_path))
    log = open(log_path, 'w')
    try:
        return subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
    finally:
        log.close()


def _check_running(proc, log_path):
    if proc.poll() is not None:
        raise GurdyError('the simulation exited with code %d; see %s' % (proc.returncode, log_path))


def wait_sim_time_param(proc, log_path, timeout=READY_TIMEOUT):
    """Wait until the launch has set /use_sim_time (a node started before it runs on wall time)."""
    import rosgraph
    master, started = rosgraph.Master('/gurdy_tool'), time.monotonic()
    while not master.hasParam('/use_sim_time'):
        _check_running(proc, log_path)
        if time.monotonic() - started > timeout:
            raise GurdyError('/use_sim_time not set within %.0f s; see %s' % (timeout, log_path))
        time.sleep(0.1)


def wait_ready(proc, log_path, timeout=READY_TIMEOUT, say=print):
    """Wait until /gurdy/joint_states comes (the robot is spawned, its controllers run)."""
    import rospy
    from sensor_msgs.msg import JointState
    started = time.monotonic()
    while time.monotonic() - started < timeout:
        _check_running(proc, log_path)
        try:
            rospy.wait_for_message('/gurdy/joint_states', JointState, timeout=1.0)
            say('Gurdy is spawned and its controllers run (%.1f s wall)' % (time.monotonic() - started))
            return
        except rospy.ROSException:
            continue
    raise GurdyError('no /gurdy/joint_states within %.0f s; see %s' % (timeout, log_path))
