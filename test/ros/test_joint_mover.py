#!/usr/bin/env python3
"""gurdy_joint_mover as a user runs it (rosrun), against the real simulation: exit codes, a line
per move, the summary, the joints named on a timeout, clear messages when nothing is there."""
import contextlib
import subprocess
import time
import unittest

import rospy
import rostest
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64
from std_srvs.srv import Empty

import sim_testing as st

PKG = 'my_gurdy_description'
STUCK = '/gurdy/upperlegM2_lowerlegM2_joint_position_controller/pid'


def dynparam(ctrl_pid, p):
    subprocess.run(st.rosrun('dynamic_reconfigure', 'dynparam') + ['set', ctrl_pid, 'p', str(p)],
                   check=True, timeout=60)


def mover(*args, timeout=120):
    proc = subprocess.run(st.rosrun(PKG, 'gurdy_joint_mover') + list(args), stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, universal_newlines=True, timeout=timeout)
    return proc.returncode, proc.stdout


@contextlib.contextmanager
def paused():
    st.gazebo('pause_physics')()
    try:
        yield
    finally:
        st.gazebo('unpause_physics')()


class JointMover(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_joint_mover')
        rospy.wait_for_message('/gurdy/joint_states', JointState, timeout=30)

    def test_hop_runs_init_then_hops_and_exits_0(self):
        commands = []
        sub = rospy.Subscriber('/gurdy/upperlegM1_lowerlegM1_joint_position_controller/command',
                               Float64, lambda m: commands.append(m.data))
        rc, out = mover('--mode', 'hop', '--hops', '3', '--angle-change', '0.5')
        sub.unregister()
        self.assertEqual(rc, 0, out)
        for i, name in enumerate(['init_upper', 'init_lower', 'hop_1', 'hop_2', 'hop_3'], 1):
            self.assertIn('[%d/5] %s: arrived in ' % (i, name), out)
        self.assertIn('hop angle change c = 0.5000 rad', out)
        self.assertIn('summary: moves: 5 done, 5 arrived, 0 timed out', out)
        self.assertIn('6 joints under /gurdy', out)
        # the knee saw the course's values in order: 0, -1.55, b - 2c, b + 2c, b - 2c
        distinct = [v for i, v in enumerate(commands) if i == 0 or v != commands[i - 1]]
        self.assertEqual([round(v, 6) for v in distinct], [0.0, -1.55, -2.55, -0.55, -2.55])

    def test_pose_and_seeded_random(self):
        rc, out = mover('--mode', 'pose', '--pose', 'lift_m1')
        self.assertEqual(rc, 0, out)
        self.assertIn('[1/1] pose_lift_m1: arrived in ', out)
        rc, out = mover('--mode', 'random', '--moves', '2', '--seed', '4')
        self.assertEqual(rc, 0, out)
        self.assertIn('seed 4', out)
        self.assertIn('[2/2] random_2: arrived in ', out)

    def test_stuck_joint_is_named_and_exit_1(self):
        # at init's first pose, then p = 0.001: the knee's effort (< 0.002 N m) never beats the
        # joint friction, so that knee is stuck at 0
        pubs = st.command_publishers(st.JOINTS)
        for joint in st.JOINTS:
            pubs[joint].publish(-1.55 if joint.startswith('head_') else 0.0)
        st.wait_joints_at({j: (-1.55 if j.startswith('head_') else 0.0) for j in st.JOINTS},
                          sim_timeout=2.0)
        dynparam(STUCK, 0.001)
        try:
            rc, out = mover('--mode', 'init', '--timeout', '1.5')
        finally:
            dynparam(STUCK, 3.0)
        self.assertEqual(rc, 1, out)
        self.assertIn('[1/2] init_upper: arrived', out)
        self.assertIn('[2/2] init_lower: NOT ARRIVED after 1.5', out)
        self.assertIn('upperlegM2_lowerlegM2_joint off by ', out)
        self.assertIn('summary: moves: 2 done, 1 arrived, 1 timed out', out)
        # the stuck knee is named first (worst first); a leg it leaves carrying more weight
        # may be named after it
        report = out.split('init_lower: NOT ARRIVED', 1)[1]
        self.assertRegex(report, r'^[^:]*: upperlegM2_lowerlegM2_joint off by ')

    def test_nothing_publishing_joint_states(self):
        with st.world_rate(1000.0):        # real time: the mover waits in wall time
            rc, out = mover('--namespace', '/nobody/gurdy', '--wait-timeout', '6')
        self.assertEqual(rc, 1, out)
        self.assertIn('still waiting for /nobody/gurdy/joint_states', out)
        self.assertIn('gave up waiting for /nobody/gurdy/joint_states after 6 s: nothing published on '
                      '/nobody/gurdy/joint_states (is joint_state_controller running?)', out)

    def test_simulation_paused_mid_session_is_an_error_with_the_summary(self):
        rospy.wait_for_service('/gazebo/pause_physics', 30)
        pause = rospy.ServiceProxy('/gazebo/pause_physics', Empty)
        unpause = rospy.ServiceProxy('/gazebo/unpause_physics', Empty)
        proc = subprocess.Popen(st.rosrun(PKG, 'gurdy_joint_mover') + ['--hops', '15', '--wait-timeout', '2'],
                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
        try:
            out = ''
            while '[2/17]' not in out and proc.poll() is None:     # pause once it is moving
                out += proc.stdout.readline()
            pause()
            out += proc.communicate(timeout=60)[0]
        finally:
            unpause()
            if proc.poll() is None:
                proc.kill()
        self.assertEqual(proc.returncode, 1, out)
        self.assertIn('[1/17] init_upper: arrived', out)
        self.assertIn('sim time has stood still at ', out)
        self.assertIn('(is the simulation paused?)', out)
        self.assertRegex(out, r'summary: moves: \d+ done, \d+ arrived, 0 timed out')
        self.assertNotIn('[17/17]', out)

    def test_pauses_while_the_robot_recovers(self):
        from std_msgs.msg import Bool
        recovering = rospy.Publisher('/gurdy/recovering', Bool, queue_size=1, latch=True)
        recovering.publish(Bool(True))
        sent = []
        sub = rospy.Subscriber('/gurdy/head_upperlegM1_joint_position_controller/command',
                               Float64, lambda m: sent.append(m.data))
        proc = subprocess.Popen(st.rosrun(PKG, 'gurdy_joint_mover') + ['--mode', 'init', '--timeout', '1.0'],
                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
        try:
            deadline = time.time() + 60
            while recovering.get_num_connections() == 0 and time.time() < deadline:
                time.sleep(0.05)          # the mover is up and has heard "recovering"
            time.sleep(1.0)
            st.wait_sim(3.0)              # three timeouts' worth of sim time pass, paused
            self.assertIsNone(proc.poll())
            self.assertEqual(sent, [])
            recovering.publish(Bool(False))
            out = proc.communicate(timeout=120)[0]
        finally:
            if proc.poll() is None:
                proc.kill()
            sub.unregister()
            recovering.unregister()
        self.assertEqual(proc.returncode, 0, out)
        self.assertIn('paused while the robot recovers', out)
        self.assertIn('summary: moves: 2 done, 2 arrived', out)
        self.assertTrue(sent)

    def test_no_controller_params(self):
        with paused():                     # found out before any sim time is needed
            rc, out = mover('--namespace', '/none', '--wait-timeout', '1')
        self.assertEqual(rc, 1, out)
        self.assertIn('no parameters under /none', out)

    def test_bad_options(self):
        with paused():                     # refused before waiting for the robot
            rc, out = mover('--mode', 'hop', '--angle-change', '0.9')
            self.assertEqual(rc, 1, out)
            self.assertIn('angle change 0.9 is outside 0.2..0.7', out)
            rc, out = mover('--mode', 'pose', '--pose', 'nope')
        self.assertEqual(rc, 1, out)
        self.assertIn('unknown pose nope', out)


if __name__ == '__main__':
    rostest.rosrun(PKG, 'joint_mover', JointMover)
