#!/usr/bin/env python3
"""spawn_gurdy.launch world_tf:=true: world -> base_link on /tf is the robot's true pose
(get_model_state), stamped in sim time, follows the robot, and joins robot_state_publisher's
tree, so rviz with fixed frame world can show every link."""
import time
import unittest

import rospy
import rostest
import tf2_ros
from gazebo_msgs import msg as gmsg, srv as gsrv
from sensor_msgs.msg import JointState

import sim_testing as st
from my_gurdy_description.sim_math import quaternion_from_rpy


class WorldTf(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_world_tf')
        st.Recorder('/gurdy/joint_states', JointState).wait(5)
        cls.buffer = tf2_ros.Buffer()
        cls.listener = tf2_ros.TransformListener(cls.buffer)

    def lookup(self, target, source='world'):
        return self.buffer.lookup_transform(source, target, rospy.Time(0), rospy.Duration(10.0))

    def assert_at(self, t, pos, q, places=3):
        tr, rot = t.transform.translation, t.transform.rotation
        for a, b in zip((tr.x, tr.y, tr.z), pos):
            self.assertAlmostEqual(a, b, places=places)
        sign = 1 if rot.w * q[3] >= 0 else -1
        for a, b in zip((rot.x, rot.y, rot.z, rot.w), q):
            self.assertAlmostEqual(a, sign * b, places=places)

    def test_world_to_base_link_is_the_ground_truth_and_follows_the_robot(self):
        st.gazebo('unpause_physics')()
        state = st.model_state()
        t = self.lookup('base_link')
        self.assertEqual((t.header.frame_id, t.child_frame_id), ('world', 'base_link'))
        self.assertLess(abs(t.header.stamp.to_sec() - st.sim_now()), 0.5)   # sim time, not wall
        p, o = state.pose.position, state.pose.orientation
        self.assert_at(t, (p.x, p.y, p.z), (o.x, o.y, o.z, o.w))

        # teleport: tf follows
        q = quaternion_from_rpy(0, 0, 1.0)
        ms = gmsg.ModelState(model_name='gurdy', reference_frame='world')
        ms.pose.position.x, ms.pose.position.y, ms.pose.position.z = 0.6, -0.4, 0.14
        ms.pose.orientation.x, ms.pose.orientation.y, ms.pose.orientation.z, ms.pose.orientation.w = q
        st.gazebo('pause_physics')()
        self.assertTrue(st.gazebo('set_model_state', gsrv.SetModelState)(ms).success)
        set_at = st.gazebo('get_world_properties', gsrv.GetWorldProperties)().sim_time
        st.gazebo('unpause_physics')()
        deadline = time.time() + st.WALL_TIMEOUT
        while True:
            t = self.lookup('base_link')
            if t.header.stamp.to_sec() > set_at + 0.02:
                break
            self.assertLess(time.time(), deadline)
            time.sleep(0.02)
        self.assert_at(t, (0.6, -0.4, 0.14), q, places=2)

        # the whole tree hangs from world (robot_state_publisher's links under base_link)
        foot = self.lookup('footM1_link')
        self.assertLess(foot.transform.translation.z, 0.14)
        self.assertAlmostEqual(foot.transform.translation.x, 0.6, delta=0.2)


if __name__ == '__main__':
    rostest.rosrun('my_gurdy_description', 'test_world_tf', WorldTf)
