#!/usr/bin/env python3
"""/gazebo/step_physics: while paused, N steps advance the sim time by exactly N x 1 ms (reply,
/clock, joint_states) with the controllers running; refused while running and for N <= 0 with a
clear status_message, the world left as it was."""
import time
import unittest

import rospy
import rostest
from gazebo_msgs.srv import GetWorldProperties
from gurdy_msgs.srv import StepPhysics
from sensor_msgs.msg import JointState

import sim_testing as st


class StepPhysicsSim(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('step_physics_check')
        st.joint_positions()                            # spawned, controllers running
        cls.step = st.gazebo('step_physics', StepPhysics)
        cls.world = st.gazebo('get_world_properties', GetWorldProperties)

    def sim_ns(self):
        return int(round(self.world().sim_time * 1e9))

    def test_steps_while_paused(self):
        st.gazebo('pause_physics')()
        try:
            t0 = self.sim_ns()
            time.sleep(0.2)
            self.assertEqual(self.sim_ns(), t0, 'paused: time stands still')
            states = st.Recorder('/gurdy/joint_states', JointState)
            states.wait_connected()
            reply = self.step(250)
            self.assertTrue(reply.success, reply.status_message)
            self.assertEqual(reply.steps_done, 250)
            self.assertEqual(reply.sim_time.to_nsec(), t0 + 250 * 1000000)
            self.assertEqual(self.sim_ns(), t0 + 250 * 1000000)
            time.sleep(0.3)
            self.assertEqual(rospy.get_rostime().to_nsec(), t0 + 250 * 1000000, '/clock')
            stamps = [m.header.stamp.to_nsec() for m in states.msgs]
            self.assertGreaterEqual(len(stamps), 12)            # 50 Hz over 0.25 s
            self.assertLessEqual(stamps[-1], t0 + 250 * 1000000)
            for n in (1, 7):
                before = self.sim_ns()
                self.assertEqual(self.step(n).sim_time.to_nsec(), before + n * 1000000)
            for bad in (0, -3):
                before = self.sim_ns()
                reply = self.step(bad)
                self.assertFalse(reply.success)
                self.assertEqual(reply.status_message,
                                 'StepPhysics: steps must be > 0, got %d' % bad)
                self.assertEqual(reply.steps_done, 0)
                self.assertEqual(self.sim_ns(), before)
        finally:
            st.gazebo('unpause_physics')()

    def test_refused_while_running(self):
        st.gazebo('unpause_physics')()
        reply = self.step(10)
        self.assertFalse(reply.success)
        self.assertEqual(reply.steps_done, 0)
        self.assertEqual(reply.status_message, 'StepPhysics: the simulation is running: pause it '
                         'first (/gazebo/pause_physics)')


if __name__ == '__main__':
    rostest.rosrun('my_gurdy_description', 'step_physics', StepPhysicsSim)
