#!/usr/bin/env python3
"""The /gazebo services as Gazebo answers them, on a spawned Gurdy."""
import math
import subprocess
import time
import unittest

import rospy
import rostest
from gazebo_msgs import msg as gmsg, srv as gsrv
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import Imu, JointState

import sim_testing as st
from my_gurdy_description.description.namespaces import with_robot_namespace
from my_gurdy_description.sim_math import quaternion_from_rpy, rpy_from_quaternion


class WorldServices(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_world_services')
        st.Recorder('/gurdy/joint_states', JointState).wait(5)

    def test_pause_stops_clock_and_joint_states(self):
        st.gazebo('pause_physics')()
        time.sleep(0.3)
        clock = st.Recorder('/clock', Clock)
        joints = st.Recorder('/gurdy/joint_states', JointState)
        time.sleep(1.0)
        stamps = {m.clock.to_sec() for m in clock.msgs}
        self.assertLessEqual(len(stamps), 1, 'clock advanced while paused')
        self.assertEqual(joints.msgs, [])
        self.assertTrue(st.model_state().success)  # services still answer
        st.gazebo('unpause_physics')()
        joints.wait(3)
        clock.unregister()
        joints.unregister()

    def test_reset_simulation_restores_time_pose_joints_controllers(self):
        pubs = st.command_publishers(['head_upperlegM1_joint'])
        pubs['head_upperlegM1_joint'].publish(-1.2)
        st.wait_joints_at({'head_upperlegM1_joint': -1.2})
        st.wait_sim(2.0)
        before = st.sim_now()
        st.gazebo('reset_simulation')()
        after = st.sim_now()
        self.assertLess(after, min(before, 1.0))
        pos, _ = st.joint_positions()
        self.assertLess(abs(pos['head_upperlegM1_joint']), 0.1)   # joints back to spawn
        st.wait_sim(1.0)  # and the controller holds the spawn position, not the old -1.2 command
        pos, _ = st.joint_positions()
        self.assertLess(abs(pos['head_upperlegM1_joint']), 0.1)
        pubs['head_upperlegM1_joint'].unregister()

    def test_reset_world_keeps_time_restores_pose(self):
        set_state = st.gazebo('set_model_state', gsrv.SetModelState)
        ms = gmsg.ModelState(model_name='gurdy')
        ms.pose.position.x, ms.pose.position.y, ms.pose.position.z = 0.5, -0.3, 0.2
        ms.pose.orientation.w = 1.0
        self.assertTrue(set_state(ms).success)
        s = st.model_state()
        self.assertAlmostEqual(s.pose.position.x, 0.5, delta=0.02)
        t0 = st.sim_now()
        st.gazebo('reset_world')()
        self.assertGreaterEqual(st.sim_now(), t0)
        s = st.model_state()
        self.assertLess(math.hypot(s.pose.position.x, s.pose.position.y), 0.02)

    def test_imu_follows_pose(self):
        st.gazebo('pause_physics')()
        st.gazebo('reset_simulation')()   # joints still and held: nothing turns the body in the air
        set_state = st.gazebo('set_model_state', gsrv.SetModelState)
        ms = gmsg.ModelState(model_name='gurdy')
        ms.pose.position.z = 1.5      # in free fall, no twist: the orientation stays as set
        q = quaternion_from_rpy(0.4, -0.3, 0.0)
        ms.pose.orientation.x, ms.pose.orientation.y, ms.pose.orientation.z, ms.pose.orientation.w = q
        self.assertTrue(set_state(ms).success)
        imu = st.Recorder('/gurdy/imu/data', Imu)
        imu.wait_connected()
        st.gazebo('unpause_physics')()
        first = imu.wait(1)[0]
        st.gazebo('pause_physics')()
        o = first.orientation
        roll, pitch, _ = rpy_from_quaternion((o.x, o.y, o.z, o.w))
        self.assertAlmostEqual(roll, 0.4, delta=0.05)
        self.assertAlmostEqual(pitch, -0.3, delta=0.05)
        imu.unregister()
        st.gazebo('reset_world')()
        st.gazebo('unpause_physics')()

    def test_get_model_state_errors(self):
        r = st.gazebo('get_model_state', gsrv.GetModelState)('nobody', '')
        self.assertFalse(r.success)
        self.assertIn('nobody', r.status_message)

    def test_absurd_states_are_refused_and_change_nothing(self):
        before = st.model_state()
        set_state = st.gazebo('set_model_state', gsrv.SetModelState)
        ms = gmsg.ModelState(model_name='gurdy')
        ms.pose.position.z, ms.pose.orientation.w = 0.3, 1.0
        ms.twist.linear.x = 1.0e300
        r = set_state(ms)
        self.assertFalse(r.success)
        self.assertIn("linear velocity x = 1e+300 m/s is beyond the simulator's bound", r.status_message)
        configure = st.gazebo('set_model_configuration', gsrv.SetModelConfiguration)
        r = configure('gurdy', '', ['head_upperlegM1_joint'], [100.0])
        self.assertFalse(r.success)
        self.assertIn("position 100 is outside its limits [-1.55, 0]", r.status_message)
        ground = gmsg.ModelState(model_name='ground_plane')
        ground.pose.position.z, ground.pose.orientation.w = 1.0, 1.0
        r = set_state(ground)
        self.assertEqual((r.success, r.status_message), (False, 'SetModelState: model '
                         '[ground_plane] is static: it cannot be moved'))
        r = st.gazebo('spawn_urdf_model', gsrv.SpawnModel)('g' * 10000, '<robot/>', '',
                                                           gmsg.ModelState().pose, '')
        self.assertEqual((r.success, r.status_message), (False, 'SpawnModel: Failure - model '
                         'name is 10000 characters long: at most 255.'))
        st.wait_sim(0.5)
        after = st.model_state()
        self.assertLess(abs(after.pose.position.z - before.pose.position.z), 0.01)
        pos, _ = st.joint_positions()
        self.assertTrue(all(math.isfinite(v) for v in pos.values()), pos)
        self.assertLess(abs(pos['head_upperlegM1_joint']), 0.1)

    def test_duplicate_spawn_and_double_delete(self):
        spawn = st.gazebo('spawn_urdf_model', gsrv.SpawnModel)
        xml = rospy.get_param('/robot_description')
        r = spawn('gurdy', xml, '/gurdy', gmsg.ModelState().pose, '')
        self.assertFalse(r.success)
        self.assertIn('already exists', r.status_message)
        r = spawn('broken', '<robot name="x"><link', '', gmsg.ModelState().pose, '')
        self.assertFalse(r.success)
        r = spawn('nopkg', xml.replace('package://my_gurdy_description', 'package://no_such_pkg'),
                  '/nopkg', gmsg.ModelState().pose, '')
        self.assertFalse(r.success)
        self.assertIn('no_such_pkg', r.status_message)
        # a second robot (its plugins in its own namespace), then delete it twice
        r = spawn('gurdy2', with_robot_namespace(xml, '/gurdy2'), '', gmsg.ModelState().pose, '')
        self.assertTrue(r.success, r.status_message)
        delete = st.gazebo('delete_model', gsrv.DeleteModel)
        self.assertTrue(delete('gurdy2').success)
        r = delete('gurdy2')
        self.assertFalse(r.success)
        self.assertIn('does not exist', r.status_message)
        self.assertTrue(st.model_state().success)  # the first robot is untouched
        st.Recorder('/gurdy/joint_states', JointState).wait(3)

    def test_dynamic_reconfigure_changes_gain_live(self):
        ctrl = '/gurdy/head_upperlegM3_joint_position_controller'
        out = subprocess.run(['rosrun', 'dynamic_reconfigure', 'dynparam', 'set', ctrl + '/pid', 'p', '7.5'],
                             capture_output=True, text=True, timeout=60)
        self.assertEqual(out.returncode, 0, out.stderr)
        from control_msgs.msg import JointControllerState
        deadline = time.time() + 30
        while time.time() < deadline:
            s = rospy.wait_for_message(ctrl + '/state', JointControllerState, timeout=30)
            if s.p == 7.5:
                break
        self.assertEqual(s.p, 7.5)
        from dynamic_reconfigure.client import Client
        client = Client(ctrl + '/pid', timeout=30)
        answer = client.update_configuration({'p': float('nan'), 'd': float('inf')})
        self.assertEqual((answer['p'], answer['d']), (7.5, 0.0))     # refused: as they were
        answer = client.update_configuration({'p': 1e300})            # not clamped to 100000
        self.assertEqual(answer['p'], 7.5)
        st.wait_sim(0.1)
        s = rospy.wait_for_message(ctrl + '/state', JointControllerState, timeout=30)
        self.assertEqual((s.p, s.d), (7.5, 0.0))
        self.assertTrue(math.isfinite(s.command))
        client.close()


if __name__ == '__main__':
    rostest.rosrun('my_gurdy_description', 'world_services', WorldServices)
