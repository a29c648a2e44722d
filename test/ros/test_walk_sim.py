#!/usr/bin/env python3
"""The walking controller through ROS (gurdy_walk.launch, fast mode, stepped): it owns the nine
leg joints while the position controllers on them are stopped; cmd_vel 0.03 m/s walks
/gurdy/odom at 0.03 m/s within 20 % and 15 deg (the controller closes the loop on the base
state); a zero command and a command that stops arriving (cmd_vel_timeout, sim time) stand;
angular.z +-0.4 turns at >= 0.2 rad/s both ways; NaN is ignored with a warning; a stepped script
of cmd_vel commands gives bit-identical /gurdy/odom in two runs."""
import math
import unittest

import rospy
import rostest
from controller_manager_msgs.srv import ListControllers
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Log

import sim_testing as st
from my_gurdy_description.bench import walk as bench_walk
from my_gurdy_description.bench.walk_ros import RosWalker
from my_gurdy_description.bench.ros_bench import SimDriver

LEGS = [j for n in (1, 2, 3) for j in ('head_upperlegM%d_yaw_joint' % n, 'head_upperlegM%d_joint' % n,
                                       'upperlegM%d_lowerlegM%d_joint' % (n, n))]


class WalkSim(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('walk_check')
        cls.rosout = st.Recorder('/rosout', Log)
        cls.driver = SimDriver(stepped=True, controller='walk_controller')
        cls.walker = RosWalker(cls.driver)

    def still(self, seconds=1.5):
        x0, y0, _, _ = self.walker.pose()
        self.driver.advance(seconds)
        x1, y1, _, _ = self.walker.pose()
        return math.hypot(x1 - x0, y1 - y0)

    def test_a_the_walking_controller_owns_the_legs(self):
        states = st.service('/gurdy/controller_manager/list_controllers', ListControllers)()
        by_name = {c.name: c for c in states.controller}
        walk = by_name['walk_controller']
        self.assertEqual(walk.state, 'running')
        self.assertEqual(walk.type, 'my_gurdy_description/WalkController')
        self.assertEqual([(r.hardware_interface, list(r.resources)) for r in walk.claimed_resources],
                         [('hardware_interface::EffortJointInterface', LEGS)])
        for joint in LEGS:
            self.assertEqual(by_name[joint + '_position_controller'].state, 'stopped', joint)
        self.assertEqual(by_name['joint_state_controller'].state, 'running')

    def test_b_walks_at_the_commanded_velocity(self):
        r = bench_walk.walk(self.walker, 0.03, 0.0, 10.0)
        rospy.loginfo('walk_sim: %s', bench_walk.report([r])[0])
        self.assertLessEqual(abs(r.speed - 0.03), 0.2 * 0.03, bench_walk.report([r])[0])
        self.assertLessEqual(abs(r.heading_error), 15.0, bench_walk.report([r])[0])

    def test_c_zero_and_missing_commands_stand(self):
        self.walker.reset()
        self.walker.send(0.03, 0.0, 0.0, 2.0)
        self.walker.send(0.0, 0.0, 0.0, 1.0)
        self.assertLess(self.still(2.0), 0.005, 'zero cmd_vel')
        self.walker.send(0.03, 0.0, 0.0, 2.0)
        x, y, _, _ = self.walker.pose()
        self.assertGreater(math.hypot(x, y), 0.02, 'did not walk again')
        self.driver.advance(1.5)                       # nothing sent for longer than the timeout
        self.assertLess(self.still(2.0), 0.005, 'absent cmd_vel')

    def test_d_turns_both_ways(self):
        for rate in (0.4, -0.4):
            r = bench_walk.turn(self.walker, rate, 5.0)
            rospy.loginfo('walk_sim: %s', bench_walk.report_turns([r])[0])
            self.assertGreater(r.achieved * rate, 0, r)
            self.assertGreaterEqual(abs(r.achieved), 0.2, r)

    def test_e_nan_is_ignored_and_it_keeps_standing(self):
        self.walker.reset()
        self.walker.send(math.nan, 0.0, 0.0, 2.0)
        self.assertLess(self.still(), 0.005)
        self.assertTrue(any('/gurdy/cmd_vel: ignoring a non-finite command' in m.msg
                            for m in self.rosout.wait()), 'no warning on /rosout')

    def script(self):
        """reset, then cmd_vel changes between steps; every /gurdy/odom message of the run."""
        odom = st.Recorder('/gurdy/odom', Odometry)
        odom.wait_connected()
        self.walker.reset()
        for command, seconds in (((0.03, 0.0, 0.0), 2.0), ((0.0, 0.02, 0.3), 1.5),
                                 ((0.0, 0.0, 0.0), 0.5)):
            self.walker.send(*command, seconds)
        odom.unregister()
        return [(m.header.stamp.to_nsec(), m.pose.pose, m.twist.twist) for m in odom.msgs]

    def test_f_a_stepped_script_repeats_bit_for_bit(self):
        first, second = self.script(), self.script()
        self.assertGreater(len(first), 150)           # 50 Hz over 5.5 s sim
        self.assertEqual(first, second)
        moved = math.hypot(first[-1][1].position.x - first[0][1].position.x,
                           first[-1][1].position.y - first[0][1].position.y)
        self.assertGreater(moved, 0.01)              # it walked: standing drifts < 1 mm


if __name__ == '__main__':
    rostest.rosrun('my_gurdy_description', 'walk_sim', WalkSim)
