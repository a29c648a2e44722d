#!/usr/bin/env python3
"""The policy controller through ROS (gurdy_policy.launch, base model, fast mode, stepped): it
owns the six leg joints while the position controllers on them are stopped, and a stepped
cmd_vel script gives /gurdy/odom the trajectory the environment gives for the same policy file
and commands (rl/replay.py), from the environment's start state (set with /gazebo services after
/gazebo/reset_simulation)."""
import unittest

import numpy as np
import rospy
import rostest
from controller_manager_msgs.srv import ListControllers
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry

import sim_testing as st
from my_gurdy_description.bench import policy_ros
from my_gurdy_description.bench.ros_bench import SimDriver
from my_gurdy_description.control.cmd_vel import axis_limits
from my_gurdy_description.control.policy_controller import narrow_to_training
from my_gurdy_description.rl import replay
from my_gurdy_description.rl.env import GurdyWalkEnv
from my_gurdy_description.rl.policy import LinearPolicy

NS = '/gurdy/policy_controller'
TICKS = 40                     # policy ticks compared: 0.8 s at 50 Hz after the settle
SCRIPT = [(0.0, (0.03, 0.0, 0.0)), (0.5, (-0.01, 0.02, 0.0)), (0.8, (0.0, -0.03, 0.0))]
CHUNK = 0.1                    # s sim per /gazebo/step_physics; the script changes on chunks


class PolicySim(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('policy_check')
        cls.driver = SimDriver(stepped=True, controller='policy_controller')

    def test_a_the_policy_controller_owns_the_legs(self):
        states = st.service('/gurdy/controller_manager/list_controllers', ListControllers)()
        by_name = {c.name: c for c in states.controller}
        policy = by_name['policy_controller']
        self.assertEqual((policy.state, policy.type),
                         ('running', 'my_gurdy_description/PolicyController'))
        legs = [r for r in policy.claimed_resources][0].resources
        self.assertEqual(len(legs), 6)
        for joint in legs:
            self.assertEqual(by_name[joint + '_position_controller'].state, 'stopped', joint)

    def test_b_odom_follows_the_env_trajectory(self):
        params = rospy.get_param(NS)
        policy = LinearPolicy.load(params['policy'])
        env = GurdyWalkEnv('base', config=policy.env_config, randomisation={'enabled': False})
        try:
            limits = narrow_to_training(axis_limits(params, NS), env.config, 'base')
            commands = replay.limited_commands(limits, SCRIPT, env.config, TICKS)
            _, _, expected, states = replay.run(env, policy, commands)
            spawn = env.harness.robot
            pose, joints = spawn.spawn_pose, spawn.spawn_joints
        finally:
            env.close()
        self.assertEqual(set(states), {'upright'})
        odom = self.run_ros(pose, joints, env.config['settle_seconds'] + TICKS * env.dt)
        stamps = [round(env.config['settle_seconds'] + (k + 1) * env.dt, 6) for k in range(TICKS)]
        got = np.array([odom[t] for t in stamps])
        moved = np.hypot(*(expected - expected[0])[:, :2].T).max()   # the furthest it went
        diff = np.abs(got - expected).max()
        rospy.loginfo('policy_sim: odom vs env over %d ticks: max |diff| %.3g m (moved %.4f m)',
                      TICKS, diff, moved)
        self.assertGreater(moved, 0.002)
        # the same numbers: the env's positions are doubles of the same physics, odom carries
        # them as float64 (p3d without noise)
        self.assertEqual(diff, 0.0, 'max |odom - env| %.3g m' % diff)

    def test_c_an_evaluation_episode_through_ros(self):
        """An evaluation episode through ROS (bench/policy_ros.py) on this launch: from the env's
        start state, the command held, the figures of rl/metrics.py from /gurdy/odom."""
        policy = LinearPolicy.load(rospy.get_param(NS + '/policy'))
        runner = policy_ros.RosPolicyRunner(self.driver, policy.env_config['settle_seconds'],
                                            policy_ros.env_start(policy))
        row = runner.episode((0.02, 0.0, 0.0), 1.0)
        self.assertFalse(row['fell'])
        self.assertAlmostEqual(row['duration'], 1.0, places=6)
        self.assertTrue(0.0 < row['speed_error'] < 10.0 and row['heading_drift'] < 0.5, row)
        self.assertGreater(abs(row['speed_along']) + abs(row['velocity'][1]), 1e-4, row)

    def test_d_the_committed_policy_walks_where_it_is_told(self):
        """The committed base-model policy swapped in as a user would (stop and unload the
        controller, set its policy param, load and start it): forward and backward commands
        move Gurdy that way."""
        from controller_manager_msgs.srv import LoadController, SwitchController, UnloadController
        from my_gurdy_description.resources import resource
        cm = '/gurdy/controller_manager/'
        switch = st.service(cm + 'switch_controller', SwitchController)
        path = str(resource('config', 'policy', 'base.npz'))
        self.driver.unpause()          # a switch is done by the control loop, which steps
        try:
            self.assertTrue(switch([], ['policy_controller'], 2, False, 0.0).ok)
            unload = st.service(cm + 'unload_controller', UnloadController)
            self.assertTrue(unload('policy_controller').ok)
            rospy.set_param(NS + '/policy', path)
            self.assertTrue(st.service(cm + 'load_controller', LoadController)('policy_controller').ok)
            self.assertTrue(switch(['policy_controller'], [], 2, False, 0.0).ok)
        finally:
            self.driver.pause()
        policy = LinearPolicy.load(path)
        runner = policy_ros.RosPolicyRunner(self.driver, policy.env_config['settle_seconds'],
                                            policy_ros.env_start(policy))
        for command in ((0.025, 0.0, 0.0), (-0.025, 0.0, 0.0)):
            row = runner.episode(command, 4.0)
            rospy.loginfo('policy_sim: committed policy, command %s: %.4f m/s along it',
                          command, row['speed_along'])
            self.assertFalse(row['fell'], command)
            self.assertGreater(row['speed_along'], 0.002, (command, row))

    def run_ros(self, pose, joints, seconds):
        """{stamp: base position} of /gurdy/odom over the script from the env's start state."""
        d = self.driver
        recorder = st.Recorder('/gurdy/odom', Odometry)
        pub = rospy.Publisher('/gurdy/cmd_vel', Twist, queue_size=1)
        d.subscriber_ready(pub)
        d.restart()
        policy_ros.RosPolicyRunner(d, 0.0).put(pose, joints)   # GurdyError if refused
        recorder.clear()
        sent = [None]

        def publish():
            command = replay.command_at(SCRIPT, d.time)
            msg = Twist()
            msg.linear.x, msg.linear.y, msg.angular.z = command
            pub.publish(msg)
            changed, sent[0] = sent[0] != command, command
            return changed
        d.advance(seconds + CHUNK, publish, chunk=CHUNK)   # odom at `seconds` comes after it
        recorder.unregister()
        return {round(m.header.stamp.to_sec(), 6): (m.pose.pose.position.x, m.pose.pose.position.y,
                                                   m.pose.pose.position.z)
                for m in recorder.msgs}


if __name__ == '__main__':
    rostest.rosrun('my_gurdy_description', 'policy_sim', PolicySim)
