#!/usr/bin/env python3
"""/gurdy/odom (the robot's libgazebo_ros_p3d.so block): nav_msgs/Odometry at 50 Hz sim, frames
world -> base_link, pose equal to /gazebo/get_model_state, twist equal to the pose's rate."""
import math
import time
import unittest

import rospy
import rostest
from gazebo_msgs import msg as gmsg, srv as gsrv
from nav_msgs.msg import Odometry

import sim_testing as st


def set_pose(x, y, z, yaw):
    state = gmsg.ModelState(model_name='gurdy')
    state.pose.position.x, state.pose.position.y, state.pose.position.z = x, y, z
    state.pose.orientation.z, state.pose.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
    resp = st.gazebo('set_model_state', gsrv.SetModelState)(state)
    assert resp.success, resp.status_message


class OdomSim(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('odom_sim_check')
        cls.rec = st.Recorder('/gurdy/odom', Odometry)
        cls.rec.wait(5)

    def test_rate_and_frames(self):
        self.rec.clear()
        msgs = self.rec.wait(51)
        stamps = [m.header.stamp.to_sec() for m in msgs]
        dts = [b - a for a, b in zip(stamps, stamps[1:])]
        rate = (len(stamps) - 1) / (stamps[-1] - stamps[0])
        print('odom: %d messages, %.2f Hz sim, dt %.4f .. %.4f s' % (len(msgs), rate, min(dts), max(dts)))
        self.assertAlmostEqual(rate, 50.0, delta=0.5)
        self.assertLess(max(abs(dt - 0.02) for dt in dts), 1e-6)
        self.assertEqual({(m.header.frame_id, m.child_frame_id) for m in msgs}, {('world', 'base_link')})

    def test_pose_matches_get_model_state(self):
        set_pose(0.3, -0.2, 0.14, 1.0)
        st.wait_sim(1.0)
        pause, unpause = st.gazebo('pause_physics'), st.gazebo('unpause_physics')
        pause()
        try:
            time.sleep(0.3)             # wall (sim time stands still): the last message arrives
            odom = self.rec.last()
            truth = st.model_state('gurdy')
        finally:
            unpause()
        self.assertTrue(truth.success, truth.status_message)
        p, q = odom.pose.pose.position, odom.pose.pose.orientation
        tp, tq = truth.pose.position, truth.pose.orientation
        err = math.sqrt((p.x - tp.x) ** 2 + (p.y - tp.y) ** 2 + (p.z - tp.z) ** 2)
        dot = abs(q.x * tq.x + q.y * tq.y + q.z * tq.z + q.w * tq.w)
        print('odom vs get_model_state: position %.2e m, quaternion |dot| %.9f, at (%.3f, %.3f, %.3f)'
              % (err, dot, p.x, p.y, p.z))
        self.assertLess(err, 1e-4)
        self.assertGreater(dot, 1 - 1e-6)
        self.assertAlmostEqual(p.x, 0.3, delta=0.01)
        self.assertAlmostEqual(p.y, -0.2, delta=0.01)
        self.assertAlmostEqual(2 * math.atan2(q.z, q.w), 1.0, delta=0.02)

    def test_twist_is_the_rate_of_the_pose(self):
        pause, unpause = st.gazebo('pause_physics'), st.gazebo('unpause_physics')
        pause()
        try:
            set_pose(0.0, 0.0, 1.0, 0.0)       # dropped from 1 m: free fall for ~0.4 s
            time.sleep(0.3)     # wall (sim time stands still): messages from before it arrive
            self.rec.clear()
        finally:
            unpause()
        msgs = self.rec.wait(12)[1:12]
        for a, b in zip(msgs, msgs[1:]):
            dt = b.header.stamp.to_sec() - a.header.stamp.to_sec()
            vz = (b.pose.pose.position.z - a.pose.pose.position.z) / dt
            mean = (a.twist.twist.linear.z + b.twist.twist.linear.z) / 2
            self.assertAlmostEqual(vz, mean, delta=0.01)
        self.assertLess(msgs[-1].twist.twist.linear.z, -0.5)
        set_pose(0.0, 0.0, 0.14, 0.0)
        st.wait_sim(1.0)


if __name__ == '__main__':
    rostest.rosrun('my_gurdy_description', 'odom_sim', OdomSim)
