#!/usr/bin/env python3
"""The course's own joint mover (../shared/course/course_joint_mover.py beside the checkout, run
unchanged; skipped where that folder is absent) against the
real simulation: it completes its init sequence and keeps hopping (the poses it commands are
reached, in order, within a time budget), joint_states always carry all six joints and none reads
exactly 0.0 (the script takes 0.0 for "no data" and crashes). It loops forever: stopped at the end.

The script draws its angle change with an unseeded random.uniform(0.2, 0.7); above c = 0.675 the
hop's knee target b - 2c lies beyond the limit (-2.9), the controller clamps it and the script
waits forever (the course's bug, not the simulator's). It is started through runpy with
random.seed(SEED) so that the run is reproducible; the file itself is not changed.
"""
import os
import signal
import subprocess
import sys
import time
import unittest

import rospy
import rostest
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64

import hop_checks as hc
import sim_testing as st

ROOT = os.path.realpath(os.path.join(os.path.dirname(os.path.realpath(__file__)), '..', '..'))
SCRIPT = os.path.join(os.path.dirname(ROOT), 'shared', 'course', 'course_joint_mover.py')
SEED = 9                      # c = 0.4315 (the middle of the course range)
HOPS = 4                      # hop moves to see after the init sequence
WALL_BUDGET = 120.0           # s
SIM_BUDGET = 30.0             # s of sim time for init + HOPS hops
KNEE = '/gurdy/upperlegM1_lowerlegM1_joint_position_controller/command'


def course_process():
    code = ('import random, runpy, sys; random.seed(%d); sys.argv = [%r]; '
            'runpy.run_path(%r, run_name="__main__")' % (SEED, SCRIPT, SCRIPT))
    return subprocess.Popen([sys.executable, '-c', code], stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, universal_newlines=True)


def distinct(values):
    return [v for i, v in enumerate(values) if i == 0 or v != values[i - 1]]


class CourseMoverSim(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        if not os.path.exists(SCRIPT):
            raise unittest.SkipTest("the course's script ../shared/course/course_joint_mover.py "
                                    'is not beside this checkout (%s)' % SCRIPT)
        rospy.init_node('course_mover_check')
        st.Recorder('/gurdy/joint_states', JointState).wait(5)     # controllers running
        knee = []
        sub = rospy.Subscriber(KNEE, Float64, lambda m: knee.append(m.data))
        rec = st.Recorder('/gurdy/joint_states', JointState)
        start = st.sim_now()
        proc = course_process()
        deadline = time.time() + WALL_BUDGET
        try:
            # init (0, -1.55), then hop knee targets: a new one is sent only once the last arrived
            while len(distinct(knee)) < 2 + HOPS + 1 and time.time() < deadline and proc.poll() is None:
                time.sleep(0.05)
            cls.alive = proc.poll() is None
            cls.sim_elapsed = st.sim_now() - start
        finally:
            if proc.poll() is None:
                proc.send_signal(signal.SIGINT)
            try:
                cls.out = proc.communicate(timeout=20)[0]
            except subprocess.TimeoutExpired:
                proc.kill()
                cls.out = proc.communicate()[0]
            sub.unregister()
            rec.unregister()
        cls.knee = distinct(knee)
        cls.msgs = list(rec.msgs)

    def test_init_then_keeps_hopping_within_budget(self):
        self.assertTrue(self.alive, 'the course script exited:\n%s' % self.out[-3000:])
        self.assertGreaterEqual(len(self.knee), 2 + HOPS + 1,
                                'knee commands %s within %.0f s wall:\n%s'
                                % (self.knee, WALL_BUDGET, self.out[-3000:]))
        self.assertEqual([round(v, 6) for v in self.knee[:2]], [0.0, -1.55])
        self.assertLessEqual(self.sim_elapsed, SIM_BUDGET)

    def test_commanded_poses_reached_in_order(self):
        c = (hc.BASIC - self.knee[2]) / 2.0           # first hop: knee at b - 2c
        self.assertTrue(0.2 <= c <= 0.7, c)
        poses = hc.course_poses(c, HOPS)
        stamps = hc.reached_in_order(self.msgs, poses)
        self.assertEqual(len(stamps), len(poses), hc.describe(poses, stamps))

    def test_joint_states_complete_and_never_exactly_zero(self):
        self.assertTrue(self.msgs)
        for msg in self.msgs:
            self.assertEqual(sorted(msg.name), sorted(hc.UPPER + hc.LOWER))
            self.assertNotIn(0.0, list(msg.position), msg)


if __name__ == '__main__':
    rostest.rosrun('my_gurdy_description', 'course_mover_sim', CourseMoverSim)
