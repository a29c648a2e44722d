#!/usr/bin/env python3
"""rostest: the controller manager's ROS API, on the real simulation."""
import subprocess
import time
import unittest

import rosgraph
import rospy
import rosservice
import rostest
from control_msgs.msg import JointControllerState
from controller_manager_msgs import srv as cm
from dynamic_reconfigure.client import Client
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64

from sim_testing import Recorder, service

NS = '/gurdy'
CM = NS + '/controller_manager/'
JOINTS = sorted(['head_upperlegM%d_joint' % n for n in (1, 2, 3)] +
                ['upperlegM%d_lowerlegM%d_joint' % (n, n) for n in (1, 2, 3)])
HIP = 'head_upperlegM1_joint_position_controller'
KNEE = 'upperlegM2_lowerlegM2_joint_position_controller'
SERVICES = {'list_controllers': 'ListControllers', 'list_controller_types': 'ListControllerTypes',
            'load_controller': 'LoadController', 'unload_controller': 'UnloadController',
            'switch_controller': 'SwitchController',
            'reload_controller_libraries': 'ReloadControllerLibraries'}
WALL = 60.0


def controllers():
    return {c.name: c for c in service(CM + 'list_controllers', cm.ListControllers)().controller}


def wait_until(predicate, what, timeout=WALL):
    deadline = time.time() + timeout
    while time.time() < deadline:
        if predicate():
            return
        time.sleep(0.05)
    raise AssertionError('timed out waiting for ' + what)


def state_after(ctrl, predicate, what):
    rec = Recorder('%s/%s/state' % (NS, ctrl), JointControllerState)
    try:
        deadline = time.time() + WALL
        while time.time() < deadline:
            last = rec.last()
            if last is not None and predicate(last):
                return last
            time.sleep(0.02)
        raise AssertionError('%s: %s (last state: %s)' % (ctrl, what, rec.last()))
    finally:
        rec.unregister()


class ControllerManagerTest(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_controller_manager')
        wait_until(lambda: len(controllers()) == 7 and
                   all(c.state == 'running' for c in controllers().values()),
                   'the spawner to start 7 controllers')

    def test_services_and_types(self):
        for name, srv in SERVICES.items():
            self.assertEqual(rosservice.get_service_type(CM + name),
                             'controller_manager_msgs/' + srv)
        types = service(CM + 'list_controller_types', cm.ListControllerTypes)()
        self.assertIn('effort_controllers/JointPositionController', types.types)
        self.assertEqual(set(types.base_classes), {'controller_interface::ControllerBase'})

    def test_controllers_listed_as_upstream(self):
        c = controllers()
        self.assertEqual(c['joint_state_controller'].type,
                         'joint_state_controller/JointStateController')
        res = c[HIP].claimed_resources
        self.assertEqual([(r.hardware_interface, r.resources) for r in res],
                         [('hardware_interface::EffortJointInterface', ['head_upperlegM1_joint'])])

    def test_joint_states_alphabetical_at_50_hz_sim_time(self):
        rec = Recorder(NS + '/joint_states', JointState)
        msgs = rec.wait(20)
        rec.unregister()
        self.assertEqual(list(msgs[-1].name), JOINTS)
        stamps = [m.header.stamp.to_nsec() for m in msgs]
        self.assertEqual({b - a for a, b in zip(stamps, stamps[1:])}, {20000000})

    def test_command_state_and_clamp(self):
        pub = rospy.Publisher('%s/%s/command' % (NS, HIP), Float64, queue_size=1)
        wait_until(lambda: pub.get_num_connections() > 0, 'the command subscriber')
        pub.publish(Float64(-0.8))
        s = state_after(HIP, lambda s: abs(s.process_value + 0.8) < 0.05, 'reaches -0.8')
        self.assertEqual(s.set_point, -0.8)
        pub.publish(Float64(-3.0))
        s = state_after(HIP, lambda s: s.set_point == -1.55, 'clamps -3.0 to the lower limit')
        pub.publish(Float64(float('nan')))
        time.sleep(0.3)
        s = state_after(HIP, lambda s: True, 'a state')
        self.assertEqual(s.set_point, -1.55)

    def test_state_every_tenth_update(self):
        rec = Recorder('%s/%s/state' % (NS, KNEE), JointControllerState)
        msgs = rec.wait(10)
        rec.unregister()
        stamps = [m.header.stamp.to_nsec() for m in msgs]
        self.assertEqual({b - a for a, b in zip(stamps, stamps[1:])}, {10000000})
        last = msgs[-1]
        self.assertEqual((last.p, last.i, last.d, last.i_clamp), (3.0, 1.0, 0.0, 0.0))

    def test_pid_gains_live_via_dynparam(self):
        ctrl = 'upperlegM3_lowerlegM3_joint_position_controller'
        subprocess.run(['rosrun', 'dynamic_reconfigure', 'dynparam', 'set',
                        '%s/%s/pid' % (NS, ctrl), 'p', '7.5'], check=True, timeout=WALL)
        state_after(ctrl, lambda s: s.p == 7.5, 'p becomes 7.5')
        Client('%s/%s/pid' % (NS, ctrl), timeout=WALL).update_configuration(
            {'i_clamp_min': -0.2, 'i_clamp_max': 0.4})
        s = state_after(ctrl, lambda s: s.i_clamp == 0.4, 'i_clamp becomes 0.4')
        self.assertEqual((s.p, s.i), (7.5, 1.0))
        self.assertEqual(rospy.get_param('%s/%s/pid/p' % (NS, ctrl)), 7.5)

    def test_load_errors_and_unload(self):
        load = service(CM + 'load_controller', cm.LoadController)
        unload = service(CM + 'unload_controller', cm.UnloadController)
        switch = service(CM + 'switch_controller', cm.SwitchController)
        self.assertFalse(load('no_such_controller').ok)
        self.assertFalse(load(HIP).ok)                       # already loaded
        ctrl = 'head_upperlegM3_joint_position_controller'
        self.assertFalse(unload(ctrl).ok)                    # running
        self.assertTrue(switch([], [ctrl], 2, False, 0.0).ok)
        self.assertEqual(controllers()[ctrl].state, 'stopped')
        self.assertTrue(unload(ctrl).ok)
        self.assertNotIn(ctrl, controllers())
        master = rosgraph.Master('/test_controller_manager')
        wait_until(lambda: not any(t == '%s/%s/command' % (NS, ctrl)
                                   for t, _ in master.getSystemState()[1]),
                   'the command topic to go away')
        self.assertTrue(load(ctrl).ok)                       # and back, from the parameters
        self.assertTrue(switch([ctrl], [], 2, False, 0.0).ok)
        self.assertEqual(controllers()[ctrl].state, 'running')

    def test_resource_conflict_refused(self):
        rospy.set_param(NS + '/hip_twin/type', 'effort_controllers/JointPositionController')
        rospy.set_param(NS + '/hip_twin/joint', 'head_upperlegM1_joint')
        rospy.set_param(NS + '/hip_twin/pid', {'p': 1.0})
        self.assertTrue(service(CM + 'load_controller', cm.LoadController)('hip_twin').ok)
        switch = service(CM + 'switch_controller', cm.SwitchController)
        self.assertFalse(switch(['hip_twin'], [], 2, False, 0.0).ok)
        self.assertEqual(controllers()['hip_twin'].state, 'initialized')
        self.assertTrue(service(CM + 'unload_controller', cm.UnloadController)('hip_twin').ok)


if __name__ == '__main__':
    rostest.rosrun('my_gurdy_description', 'controller_manager', ControllerManagerTest)
