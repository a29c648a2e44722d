#!/usr/bin/env python3
"""spawn_gurdy.launch: the course's topics, rates, joint order, IMU, commands, limits, standing."""
import math
import unittest

import rosgraph
import rospy
import rostest
from sensor_msgs.msg import Imu, JointState

import sim_testing as st
from my_gurdy_description.bench.ros_bench import SimDriver

UPPER = ['head_upperlegM%d_joint' % n for n in (1, 2, 3)]
LOWER = ['upperlegM%d_lowerlegM%d_joint' % (n, n) for n in (1, 2, 3)]
JOINTS = UPPER + LOWER


class SpawnGurdy(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_spawn_gurdy')
        st.Recorder('/gurdy/joint_states', JointState).wait(5)  # controllers running

    def test_01_topics_and_types(self):
        topics = dict(rosgraph.Master('/test').getTopicTypes())
        want = {'/gurdy/joint_states': 'sensor_msgs/JointState', '/gurdy/imu/data': 'sensor_msgs/Imu',
                '/clock': 'rosgraph_msgs/Clock', '/tf': 'tf2_msgs/TFMessage',
                '/gazebo/model_states': 'gazebo_msgs/ModelStates'}
        for j in JOINTS:
            want['/gurdy/%s_position_controller/command' % j] = 'std_msgs/Float64'
            want['/gurdy/%s_position_controller/state' % j] = 'control_msgs/JointControllerState'
        for topic, typ in want.items():
            self.assertEqual(topics.get(topic), typ, topic)

    def test_02_services(self):
        import rosservice
        want = {
            '/gazebo/spawn_urdf_model': 'gazebo_msgs/SpawnModel', '/gazebo/delete_model': 'gazebo_msgs/DeleteModel',
            '/gazebo/reset_simulation': 'std_srvs/Empty', '/gazebo/reset_world': 'std_srvs/Empty',
            '/gazebo/pause_physics': 'std_srvs/Empty', '/gazebo/unpause_physics': 'std_srvs/Empty',
            '/gazebo/get_model_state': 'gazebo_msgs/GetModelState',
            '/gazebo/set_model_state': 'gazebo_msgs/SetModelState',
            '/gazebo/set_model_configuration': 'gazebo_msgs/SetModelConfiguration',
            '/gurdy/imu/service': 'std_srvs/Empty',
        }
        for srv in ('list_controllers', 'list_controller_types', 'load_controller', 'unload_controller',
                    'switch_controller'):
            want['/gurdy/controller_manager/' + srv] = 'controller_manager_msgs/' + ''.join(
                w.capitalize() for w in srv.split('_'))
        for name, typ in want.items():
            self.assertEqual(rosservice.get_service_type(name), typ, name)

    def test_03_joint_states_rate_and_order(self):
        rec = st.Recorder('/gurdy/joint_states', JointState)
        msgs = rec.wait(60)
        rec.unregister()
        stamps = [m.header.stamp.to_sec() for m in msgs]
        rate = (len(stamps) - 1) / (stamps[-1] - stamps[0])
        self.assertAlmostEqual(rate, 50.0, delta=2.0)
        self.assertEqual(list(msgs[-1].name), sorted(JOINTS))
        for m in msgs:
            self.assertEqual(len(m.position), 6)
            self.assertEqual(len(m.velocity), 6)
            self.assertEqual(len(m.effort), 6)

    def test_04_imu_rate_and_frame(self):
        rec = st.Recorder('/gurdy/imu/data', Imu)
        msgs = rec.wait(11)
        rec.unregister()
        stamps = [m.header.stamp.to_sec() for m in msgs]
        self.assertAlmostEqual((len(stamps) - 1) / (stamps[-1] - stamps[0]), 10.0, delta=0.5)
        self.assertEqual(msgs[-1].header.frame_id, 'base_link')
        q = msgs[-1].orientation
        self.assertAlmostEqual(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w, 1.0, places=6)

    def test_05_stands_on_its_feet(self):
        s = st.model_state()
        self.assertTrue(s.success)
        self.assertLess(st.tilt_deg(s.pose.orientation), 10.0)
        self.assertGreater(s.pose.position.z, 0.05)

    def test_06_command_moves_and_holds(self):
        """From a reset, stepped (/gazebo/step_physics): every command sent while paused, so the
        0.5 s sim counts from when it takes effect and the run repeats bit for bit."""
        pubs = st.command_publishers(JOINTS)
        stepper = SimDriver(sync='joint_states')
        try:
            st.gazebo('reset_simulation')()
            stepper.steps(1000)                           # standing, settled
            stepper.send(pubs, {'head_upperlegM1_joint': -1.0})
            took = stepper.joints_at({'head_upperlegM1_joint': -1.0}, sim_timeout=0.5)
            self.assertLessEqual(took, 0.5)
            stepper.steps(1000)
            pos = stepper.joints()
            self.assertAlmostEqual(pos['head_upperlegM1_joint'], -1.0, delta=0.1)
            # the course's init pose: all upper legs to -1.55, then lower legs to -1.55
            init_upper = {**{j: -1.55 for j in UPPER}, **{j: 0.0 for j in LOWER}}
            stepper.send(pubs, init_upper)
            stepper.joints_at(init_upper, sim_timeout=0.5)
            stepper.send(pubs, {j: -1.55 for j in LOWER})
            print('init_lower: %.2f s sim' % stepper.joints_at({j: -1.55 for j in JOINTS},
                                                               sim_timeout=0.5))
        finally:
            stepper.close()

    def test_07_commands_clamped_to_limits(self):
        pubs = st.command_publishers(JOINTS)
        pubs['head_upperlegM2_joint'].publish(1.0)     # upper limit 0.0
        pubs['upperlegM2_lowerlegM2_joint'].publish(-5.0)  # lower limit -2.9
        st.wait_sim(1.0)
        state = rospy.wait_for_message('/gurdy/head_upperlegM2_joint_position_controller/state',
                                       __import__('control_msgs.msg', fromlist=['x']).JointControllerState,
                                       timeout=30)
        self.assertEqual(state.set_point, 0.0)
        state = rospy.wait_for_message('/gurdy/upperlegM2_lowerlegM2_joint_position_controller/state',
                                       __import__('control_msgs.msg', fromlist=['x']).JointControllerState,
                                       timeout=30)
        self.assertEqual(state.set_point, -2.9)
        pos, _ = st.joint_positions()
        self.assertLessEqual(pos['head_upperlegM2_joint'], 0.05)
        self.assertGreaterEqual(pos['upperlegM2_lowerlegM2_joint'], -2.95)
        self.assertTrue(all(math.isfinite(v) for v in pos.values()))


if __name__ == '__main__':
    rostest.rosrun('my_gurdy_description', 'spawn_gurdy', SpawnGurdy)
