#!/usr/bin/env python3
"""The jump controller through ROS (gurdy_jump.launch, 2 jumps, fast mode, stepped from
/gazebo/reset_simulation): per jump /gurdy/odom's base height rises >= 0.10 m above its crouch
height at the push-off and 0.02 m above the leg map's standing height (the legs straight down,
the feet touching: higher is airborne); /gurdy/jump_phase says each phase and then 'done'; after the jumps the base
is upright (tilt < 30 deg), every value finite, and the joints within 0.1 rad of the landing
targets (tracking)."""
import math
import unittest

import rospy
import rostest
from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState
from std_msgs.msg import String

import sim_testing as st
from my_gurdy_description.gait.jump import load_jump_config
from my_gurdy_description.gait.legs import LegMap
from my_gurdy_description.bench.ros_bench import SimDriver

GAIN_GOAL = 0.10            # m


class JumpSim(unittest.TestCase):

    def test_jumps_leave_the_ground_and_land_upright(self):
        rospy.init_node('jump_check')
        standing = LegMap.from_urdf(rospy.get_param('/robot_description')).standing_height()
        driver = SimDriver(stepped=True, controller='jump_controller')
        phases = st.Recorder('/gurdy/jump_phase', String)
        phases.wait_connected()
        odom = st.Recorder('/gurdy/odom', Odometry)
        odom.wait_connected()
        joints = st.Recorder('/gurdy/joint_states', JointState)
        joints.wait_connected()
        config = load_jump_config()
        driver.restart()                        # the jump controller starts again at 0
        odom.clear()
        phases.clear()
        driver.advance(2 * config.cycle() + 0.3, chunk=0.02)
        seen = [m.data for m in phases.msgs]
        self.assertEqual(seen[-1], 'done', seen)
        self.assertEqual(sum(p.endswith(' extend') for p in seen), 2, seen)
        zs = [(m.header.stamp.to_sec(), m.pose.pose.position.z) for m in odom.msgs]
        self.assertTrue(all(math.isfinite(z) for _, z in zs))
        push = config.phases[0].duration
        for k in range(2):
            t0 = k * config.cycle() + push
            crouch = [z for t, z in zs if t0 - 0.1 <= t <= t0][-1]
            apex = max(z for t, z in zs if t0 <= t < t0 + config.cycle() - push)
            print('jump %d: crouch z %.3f, apex z %.3f, gain %.3f m' % (k + 1, crouch, apex,
                                                                       apex - crouch))
            self.assertGreater(apex, standing + 0.02)
            self.assertGreaterEqual(apex - crouch, GAIN_GOAL)
        tilt = st.tilt_deg(odom.last().pose.pose.orientation)
        self.assertLess(tilt, 30.0)
        positions = dict(zip(joints.last().name, joints.last().position))
        self.assertTrue(all(math.isfinite(v) for v in positions.values()))
        for joint in st.JOINTS:
            self.assertLess(abs(positions[joint] + 1.55), 0.1, joint)


if __name__ == '__main__':
    rostest.rosrun('my_gurdy_description', 'jump_sim', JumpSim)
