#!/usr/bin/env python3
"""gurdy_jumper with the real simulation (gurdy_jump.launch, 2 jumps): per jump /gurdy/odom's
base height rises above 0.137 m + 0.02 (with straight legs the feet touch the ground at 0.137: any
higher means airborne) and >= 0.10 m above the crouch height at the push-off; after the jumps the
base is upright (tilt < 30 deg), every value finite, and the joints are within 0.1 rad of the
landing targets (controllers still tracking)."""
import math
import unittest

import rospy
import rostest
from nav_msgs.msg import Odometry
from std_msgs.msg import String

import sim_testing as st

STRAIGHT_LEGS_Z = 0.137     # m: base height with the legs straight down, feet on the ground
GAIN_GOAL = 0.10            # m, the goal; bench.jump measures 0.142-0.145 m


class PushTimes:
    """Sim time of each 'jump k extend' on /gurdy/jump_phase, and every phase message."""

    def __init__(self):
        self.times, self.phases = [], []
        rospy.Subscriber('/gurdy/jump_phase', String, self._cb, queue_size=10)

    def _cb(self, msg):
        self.phases.append(msg.data)
        if msg.data.endswith(' extend'):
            self.times.append(rospy.get_time())


class JumpSim(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('jump_check')
        cls.odom = st.Recorder('/gurdy/odom', Odometry)
        cls.pushes = PushTimes()

    def test_jumps_leave_the_ground_and_land_upright(self):
        for _ in range(int(st.WALL_TIMEOUT * 3 / 0.05)):
            if 'done' in self.pushes.phases:
                break
            rospy.sleep(0.05)
        self.assertIn('done', self.pushes.phases)
        st.wait_sim(0.2)
        pushes = list(self.pushes.times)
        self.assertEqual(len(pushes), 2, self.pushes.phases)
        zs = [(m.header.stamp.to_sec(), m.pose.pose.position.z) for m in self.odom.msgs]
        self.assertTrue(all(math.isfinite(z) for _, z in zs))
        crouches, apexes = [], []
        for k, t0 in enumerate(pushes):
            t1 = pushes[k + 1] if k + 1 < len(pushes) else float('inf')
            before = [z for t, z in zs if t0 - 0.3 <= t <= t0]
            during = [z for t, z in zs if t0 <= t < t1]
            self.assertTrue(before and during, 'no odometry around the push-off at %.2f s' % t0)
            crouches.append(before[-1])
            apexes.append(max(during))
        gains = [a - c for a, c in zip(apexes, crouches)]
        final = st.model_state('gurdy')
        tilt = st.tilt_deg(final.pose.orientation)
        print('crouch z %s, apex z %s, gains %s m, tilt after landing %.1f deg' % (
            ['%.3f' % z for z in crouches], ['%.3f' % z for z in apexes],
            ['%.3f' % g for g in gains], tilt))
        for a, g in zip(apexes, gains):
            self.assertGreater(a, STRAIGHT_LEGS_Z + 0.02)       # left the ground
            self.assertGreaterEqual(g, GAIN_GOAL)
        self.assertLess(tilt, 30.0)
        self.assertTrue(all(math.isfinite(v) for v in st.joint_positions()[0].values()))
        st.wait_joints_at({j: -1.55 for j in st.JOINTS}, tolerance=0.1, sim_timeout=0.5)


if __name__ == '__main__':
    rostest.rosrun('my_gurdy_description', 'jump_sim', JumpSim)
