#!/usr/bin/env python3
"""gurdy_walker turning on the spot in the real simulation (gurdy_walk.launch): angular.z
+~rate then -~rate on /gurdy/cmd_vel, each for ~seconds s sim; /gurdy/odom's yaw turns in the
commanded sense by at least ~min_share of rate x seconds, the base stays within ~max_drift m,
and a zero command stops the turning. The base model turns with gait/spin.py (closed-loop on
odom; bench.walk: +-0.2 rad/s commanded -> +0.2 / -0.18 rad/s), the yaw variant with its gait."""
import math
import unittest

import rospy
import rostest
from geometry_msgs.msg import Twist

from my_gurdy_description.angles import shortest_angular_distance

import sim_testing as st


class TurnSim(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('turn_check')
        cls.rate = float(rospy.get_param('~rate', 0.3))
        cls.seconds = float(rospy.get_param('~seconds', 6.0))
        cls.min_share = float(rospy.get_param('~min_share', 0.5))
        cls.max_drift = float(rospy.get_param('~max_drift', 0.15))
        cls.odom, cls.cmd = st.walker_session()

    def state(self):
        m = self.odom.last()
        return m.pose.pose.position, st.yaw_of(m.pose.pose.orientation)

    def turn_for(self, wz, seconds):
        """Unwrapped yaw change (rad) while sending angular.z = wz for `seconds` s sim."""
        msg = Twist()
        msg.angular.z = wz
        _, last = self.state()
        total, start = 0.0, st.sim_now()
        while st.sim_now() < start + seconds:
            self.cmd.publish(msg)
            st.wait_sim(0.05)
            _, yaw = self.state()
            total += shortest_angular_distance(last, yaw)
            last = yaw
        return total

    def test_turns_both_ways_then_stops(self):
        p0, _ = self.state()
        for sense in (1, -1):
            turned = self.turn_for(sense * self.rate, self.seconds)
            rospy.loginfo('turn_sim: angular.z %+.2f for %.0f s sim: turned %+.2f rad', sense * self.rate,
                          self.seconds, turned)
            self.assertGreaterEqual(sense * turned, self.min_share * self.rate * self.seconds,
                                    'angular.z %+.2f for %.0f s turned only %+.2f rad'
                                    % (sense * self.rate, self.seconds, turned))
        p1, _ = self.state()
        drift = math.hypot(p1.x - p0.x, p1.y - p0.y)
        rospy.loginfo('turn_sim: the base moved %.3f m while turning', drift)
        self.assertLess(drift, self.max_drift, 'the base drifted %.3f m while turning' % drift)
        self.turn_for(0.0, 1.5)                         # zero command: stand
        still = self.turn_for(0.0, 2.0)
        self.assertLess(abs(still), 0.03, 'still turning (%.3f rad in 2 s) after a zero command' % still)


if __name__ == '__main__':
    rostest.rosrun('my_gurdy_description', 'turn_sim', TurnSim)
