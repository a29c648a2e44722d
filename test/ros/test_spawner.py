#!/usr/bin/env python3
"""rostest: `rosrun my_gurdy_description spawner` as controller_manager's spawner behaves."""
import signal
import subprocess
import time
import unittest

import rosgraph
import rospy
import rostest
from controller_manager_msgs import srv as cm

from sim_testing import rosrun, service

NS = '/gurdy'
JSC = 'joint_state_controller'
HIP = 'head_upperlegM1_joint_position_controller'
WALL = 60.0


def spawner(*args):
    return subprocess.Popen(rosrun('my_gurdy_description', 'spawner') + list(args),
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


def states():
    lst = service(NS + '/controller_manager/list_controllers', cm.ListControllers)
    return {c.name: c.state for c in lst().controller}


def wait_states(expected, what):
    deadline = time.time() + WALL
    while time.time() < deadline:
        if states() == expected:
            return
        time.sleep(0.1)
    raise AssertionError('%s: controllers %s, wanted %s' % (what, states(), expected))


def clock_spawners():
    """The spawner nodes (anonymous: /spawner_<id>) among /clock's subscribers."""
    _, subscribers, _ = rosgraph.Master(rospy.get_name()).getSystemState()
    return [n for topic, nodes in subscribers if topic == '/clock' for n in nodes
            if n.startswith('/spawner_')]


class SpawnerTest(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_spawner')
        service(NS + '/controller_manager/list_controllers', cm.ListControllers)

    def test_no_controller_manager(self):
        p = spawner('--namespace', '/nobody', '--timeout', '1', JSC)
        out, _ = p.communicate(timeout=WALL)
        self.assertEqual(p.returncode, 1, out)
        self.assertIn("Controller Spawner couldn't find the expected controller_manager ROS "
                      "interface.", out)

    def test_bad_config(self):
        p = spawner('--namespace', NS, '--config', '/nonexistent.yaml')
        out, _ = p.communicate(timeout=WALL)
        self.assertEqual(p.returncode, 1, out)
        self.assertIn('cannot read controller configuration /nonexistent.yaml', out)

    def test_no_controllers_is_a_usage_error(self):
        p = spawner('--namespace', NS)
        out, _ = p.communicate(timeout=WALL)
        self.assertEqual(p.returncode, 2, out)
        self.assertIn('the following arguments are required', out)

    def test_start_then_shutdown_unloads(self):
        p = spawner('--namespace', NS, JSC, HIP)
        try:
            wait_states({JSC: 'running', HIP: 'running'}, 'after spawning')
            # started, it only waits: no longer one of the simulation's /clock subscribers
            deadline = time.time() + WALL
            while clock_spawners() and time.time() < deadline:
                time.sleep(0.1)
            self.assertEqual(clock_spawners(), [])
            time.sleep(1.0)
            p.send_signal(signal.SIGINT)
            out, _ = p.communicate(timeout=WALL)
        finally:
            if p.poll() is None:
                p.kill()
        self.assertEqual(states(), {}, out)
        self.assertIn('Unloading all loaded controllers', out)

    def test_restarted_after_kill_9_exits_1_in_one_line(self):
        first = spawner('--namespace', NS, JSC, HIP)
        try:
            wait_states({JSC: 'running', HIP: 'running'}, 'after spawning')
        finally:
            first.kill()                  # -9: it never unloads them
            first.communicate(timeout=WALL)
        again = spawner('--namespace', NS, JSC, HIP)
        out, _ = again.communicate(timeout=WALL)
        self.assertEqual(again.returncode, 1, out)
        errors = [l for l in out.splitlines() if '[ERROR]' in l]
        self.assertEqual(len(errors), 1, out)
        self.assertIn('Controller Spawner: none of the controllers loaded (%s, %s): %s, %s already '
                      'loaded (by an earlier spawner?); exiting' % (JSC, HIP, JSC, HIP), errors[0])
        self.assertNotIn('Traceback', out)
        self.assertEqual(states(), {JSC: 'running', HIP: 'running'})   # left as they were
        switch = service(NS + '/controller_manager/switch_controller', cm.SwitchController)
        unload = service(NS + '/controller_manager/unload_controller', cm.UnloadController)
        self.assertTrue(switch([], [JSC, HIP], 2, False, 0.0).ok)
        self.assertTrue(unload(JSC).ok and unload(HIP).ok)

    def test_stopped_loads_only(self):
        p = spawner('--stopped', '--namespace', NS, HIP)
        try:
            wait_states({HIP: 'initialized'}, 'with --stopped')
            time.sleep(1.0)   # let it finish starting up (SIGINT while a service call is under
            p.send_signal(signal.SIGINT)   # way can leave rospy hanging in its shutdown)
            p.communicate(timeout=WALL)
        finally:
            if p.poll() is None:
                p.kill()
        self.assertEqual(states(), {})


if __name__ == '__main__':
    rostest.rosrun('my_gurdy_description', 'spawner', SpawnerTest)
