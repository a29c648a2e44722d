#!/usr/bin/env python3
"""gurdy_joint_mover, init + 3 hops, in the real simulation (spawn_gurdy.launch, as fast as possible):
exit 0 (every move arrived), joint_states show the init poses and the hop's alternating targets
in order, Gurdy not upside down at the end."""
import subprocess
import unittest

import rospy
import rostest
from sensor_msgs.msg import JointState

import hop_checks as hc
import sim_testing as st

C = 0.4        # hop angle change: hop_1 = (-1.55, -2.35), hop_2 = (-1.15, -0.75), hop_3 = hop_1


class HopSim(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('hop_sim_check')
        st.Recorder('/gurdy/joint_states', JointState).wait(5)     # controllers running
        rec = st.Recorder('/gurdy/joint_states', JointState)
        proc = subprocess.run(['rosrun', 'my_gurdy_description', 'gurdy_joint_mover', '--mode', 'hop',
                               '--hops', '3', '--angle-change', str(C), '--seed', '1'],
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                              universal_newlines=True, timeout=180)
        cls.rc, cls.out = proc.returncode, proc.stdout
        st.wait_sim(0.3)
        rec.unregister()
        cls.msgs = list(rec.msgs)
        cls.final = st.model_state('gurdy')

    def test_every_move_arrived(self):
        self.assertEqual(self.rc, 0, self.out)
        for i, name in enumerate(['init_upper', 'init_lower', 'hop_1', 'hop_2', 'hop_3'], 1):
            self.assertIn('[%d/5] %s: arrived in ' % (i, name), self.out)

    def test_joint_states_show_init_then_alternating_hops(self):
        poses = hc.course_poses(C, 3)
        stamps = hc.reached_in_order(self.msgs, poses)
        self.assertEqual(len(stamps), len(poses), hc.describe(poses, stamps))
        print(hc.describe(poses, stamps))

    def test_not_upside_down_at_the_end(self):
        self.assertTrue(self.final.success, self.final.status_message)
        tilt = st.tilt_deg(self.final.pose.orientation)
        self.assertLess(tilt, 90.0, 'Gurdy ended upside down (tilt %.1f deg)' % tilt)


if __name__ == '__main__':
    rostest.rosrun('my_gurdy_description', 'hop_sim', HopSim)
