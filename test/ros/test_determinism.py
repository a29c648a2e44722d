#!/usr/bin/env python3
"""The same command script gives the same joint_states twice (at whatever real_time_factor the
.test file runs the world)."""
import unittest

import rospy
import rostest
from sensor_msgs.msg import JointState

import sim_testing as st


class Determinism(unittest.TestCase):

    def test_same_script_same_joint_states(self):
        rospy.init_node('test_determinism')
        st.Recorder('/gurdy/joint_states', JointState).wait(5)
        st.assert_same_script_same_joint_states(self, '/gurdy')


if __name__ == '__main__':
    rostest.rosrun('my_gurdy_description', 'determinism', Determinism)
