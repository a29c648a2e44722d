#!/usr/bin/env python3
"""gurdy_fall_monitor with the real simulation: standing Gurdy reads upright; set upside down with
/gazebo/set_model_state it reports upside_down, raises /gurdy/recovering, and is back upright
(model state tilt < 30 deg, fall_state upright, recovering False) within 10 s sim."""
import math
import time
import unittest

import rospy
import rostest
from gazebo_msgs import msg as gmsg, srv as gsrv
from std_msgs.msg import Bool, String

import sim_testing as st

LIMIT = 10.0        # s sim


class FallRecoverySim(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('fall_recovery_check')
        cls.states = st.Recorder('/gurdy/fall_state', String)
        cls.recovering = st.Recorder('/gurdy/recovering', Bool)
        cls.states.wait(1)

    def wait_for(self, what, check, sim_limit):
        start = st.sim_now()
        deadline = time.time() + st.WALL_TIMEOUT * 3
        while time.time() < deadline:
            if check():
                return st.sim_now() - start
            if st.sim_now() - start > sim_limit:
                break
            time.sleep(0.01)
        self.fail('%s: not within %.1f s sim' % (what, sim_limit))

    def test_upside_down_is_detected_and_recovered(self):
        self.assertEqual(self.states.last().data, 'upright')
        self.assertFalse(self.recovering.last().data)
        self.states.clear()
        self.recovering.clear()
        state = gmsg.ModelState(model_name='gurdy')
        state.pose.position.z = 0.16
        state.pose.orientation.x, state.pose.orientation.w = 1.0, 0.0   # roll 180 deg
        t0 = st.sim_now()
        resp = st.gazebo('set_model_state', gsrv.SetModelState)(state)
        self.assertTrue(resp.success, resp.status_message)
        detect = self.wait_for('fall_state upside_down',
                               lambda: any(m.data == 'upside_down' for m in self.states.msgs), 2.0)
        self.wait_for('recovering True', lambda: any(m.data for m in self.recovering.msgs), 1.0)

        def recovered():
            last_r, last_s = self.recovering.last(), self.states.last()
            return (last_r is not None and not last_r.data and
                    any(m.data for m in self.recovering.msgs) and last_s.data == 'upright')
        self.wait_for('back upright', recovered, LIMIT)
        took = st.sim_now() - t0
        final = st.model_state('gurdy')
        tilt = st.tilt_deg(final.pose.orientation)
        print('detected after %.2f s, upright again after %.2f s sim, tilt %.1f deg'
              % (detect, took, tilt))
        self.assertLess(took, LIMIT)
        self.assertLess(tilt, 30.0)
        st.wait_sim(1.0)
        self.assertEqual(self.states.last().data, 'upright')       # and it stays on its feet
        self.assertFalse(self.recovering.last().data)


if __name__ == '__main__':
    rostest.rosrun('my_gurdy_description', 'fall_recovery_sim', FallRecoverySim)
