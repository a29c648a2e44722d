#!/usr/bin/env python3
"""gurdy_walker with the real simulation (gurdy_walk.launch yaw_joints:=true, real time): after
the stand, linear.x 0.05 m/s for 10 s sim moves /gurdy/odom >= 0.12 m along the start heading
(+x of base_link at the start) within 15 deg (bench.walk --yaw-joints, 0 deg: 0.037 m/s, +0.0
deg over 30 s; this test: 0.225-0.349 m, -7.0..+3.0 deg in 3 runs. 6 s was too short: the start
from the stand and the course loop's 2 s window gave -16.4 deg once); then a zero command stops it,
and after walking again a cmd_vel that stops arriving stops it (the walker's timeout): the base
moves < 5 mm in the 2 s after the stop has settled."""
import math
import unittest

import rospy
import rostest
from geometry_msgs.msg import Twist

from my_gurdy_description.angles import normalize_angle

import sim_testing as st

SPEED = 0.05
WALK = 10.0             # s sim
MIN_DISTANCE = 0.12     # m
HEADING_TOLERANCE = 15.0  # deg, the walking goal
STILL = 0.005           # m


class WalkSim(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('walk_check')
        cls.odom, cls.cmd = st.walker_session()

    def pose(self):
        m = self.odom.last()
        p = m.pose.pose.position
        return p.x, p.y, st.yaw_of(m.pose.pose.orientation)

    def send_for(self, vx, seconds):
        msg = Twist()
        msg.linear.x = vx
        start = st.sim_now()
        while st.sim_now() < start + seconds:
            self.cmd.publish(msg)
            st.wait_sim(0.1)

    def assert_still(self, what):
        st.wait_sim(1.0)            # the stand pose reached
        x0, y0, _ = self.pose()
        st.wait_sim(2.0)
        x1, y1, _ = self.pose()
        moved = math.hypot(x1 - x0, y1 - y0)
        self.assertLess(moved, STILL, '%s: base moved %.4f m in 2 s after stopping' % (what, moved))

    def test_walks_forward_then_stops(self):
        x0, y0, yaw0 = self.pose()
        self.send_for(SPEED, WALK)
        x1, y1, _ = self.pose()
        distance = math.hypot(x1 - x0, y1 - y0)
        error = math.degrees(normalize_angle(math.atan2(y1 - y0, x1 - x0) - yaw0))
        rospy.loginfo('walk_sim: %.3f m in %.0f s sim, heading error %+.1f deg', distance, WALK,
                      error)
        self.assertGreaterEqual(distance, MIN_DISTANCE, 'walked only %.3f m' % distance)
        self.assertLessEqual(abs(error), HEADING_TOLERANCE,
                             'heading error %+.1f deg (walked %.3f m)' % (error, distance))
        self.send_for(0.0, 0.5)                # zero command
        self.assert_still('zero cmd_vel')
        self.send_for(SPEED, 2.0)
        x2, y2, _ = self.pose()
        st.wait_sim(0.5)                       # cmd_vel stops arriving: the walker's timeout
        self.assert_still('absent cmd_vel')
        x3, y3, _ = self.pose()
        self.assertGreater(math.hypot(x3 - x1, y3 - y1), 0.02, 'did not walk again')


if __name__ == '__main__':
    rostest.rosrun('my_gurdy_description', 'walk_sim', WalkSim)
