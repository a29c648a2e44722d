#!/usr/bin/env python3
"""The base model turning on the spot through ROS (gurdy_walk.launch yaw_joints:=false, fast
mode, stepped): angular.z +0.3 then -0.3 rad/s for 6 s sim each turns /gurdy/odom's yaw in the
commanded sense at >= 0.6 of the rate (ROS-free: +0.20 / -0.20 at +-0.2), the base stays within
0.15 m, and a zero command stands."""
import math
import unittest

import rospy
import rostest

from my_gurdy_description.bench import walk as bench_walk
from my_gurdy_description.bench.walk_ros import RosWalker
from my_gurdy_description.bench.ros_bench import SimDriver

RATE, SECONDS = 0.3, 6.0


class TurnSim(unittest.TestCase):

    def test_turns_both_ways_then_stands(self):
        rospy.init_node('turn_check')
        walker = RosWalker(SimDriver(stepped=True, controller='walk_controller'))
        for rate in (RATE, -RATE):
            r = bench_walk.turn(walker, rate, SECONDS)
            rospy.loginfo('turn_base_sim: %s', bench_walk.report_turns([r])[0])
            self.assertGreaterEqual(r.achieved / rate, 0.6, r)
            self.assertLess(r.drift, 0.15, r)
        walker.send(0.0, 0.0, 0.0, 1.5)
        _, _, yaw0, _ = walker.pose()
        walker.send(0.0, 0.0, 0.0, 2.0)
        _, _, yaw1, _ = walker.pose()
        self.assertLess(abs(math.remainder(yaw1 - yaw0, 2 * math.pi)), 0.03)


if __name__ == '__main__':
    rostest.rosrun('my_gurdy_description', 'turn_base_sim', TurnSim)
