#!/usr/bin/env python3
"""Fall recovery through ROS (gurdy_walk.launch, fast mode, stepped): standing Gurdy reads
upright; set upside down with /gazebo/set_model_state while cmd_vel asks it to walk, it reports
upside_down on /gurdy/fall_state and True on /gurdy/recovering within 1 s sim, is back upright
(tilt < 30 deg, fall_state upright, recovering False) within 10 s sim, stays so, and then walks
on cmd_vel again (the walking controller got the legs back). Then some of bench_fall's hardest
seeded trials (walking, legs anywhere, dropped on the side or upside down), replayed as
bench_fall_ros runs them: each back on its feet within 10 s sim."""
import math
import unittest

import rospy
import rostest
from std_msgs.msg import Bool, String

import sim_testing as st
from my_gurdy_description.bench.fall_ros import RosFallBench
from my_gurdy_description.bench.walk_ros import RosWalker
from my_gurdy_description.bench.ros_bench import SimDriver

LIMIT = 10.0        # s sim
# Among the slowest of bench_fall's 200 trials through ROS that the routine recovers, up at the
# third attempt (python3 -m my_gurdy_description.bench.fall_ros --mode fast --count 200
# --verbose: 7.0-7.2 s sim; --seed N --count 1 replays one): 123 upside down, standing; 49
# upside down while walking (mid-gait legs); 160 upside down while walking, legs anywhere,
# dropped from 0.29 m. Without ROS (bench.fall) 123 takes 7.2 s too, 49 and 160 are up sooner
# (4.9 s, 2.6 s): through ROS a trial starts from a slightly different walking state.
HARD_SEEDS = (123, 49, 160)


class FallRecoverySim(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('fall_recovery_check')
        cls.driver = SimDriver(stepped=True, controller='walk_controller')

    def test_upside_down_is_detected_and_recovered_then_it_walks(self):
        states = st.Recorder('/gurdy/fall_state', String)
        recovering = st.Recorder('/gurdy/recovering', Bool)
        walker = RosWalker(self.driver)
        walker.reset()
        self.assertEqual(states.wait()[-1].data, 'upright')
        self.assertFalse(recovering.wait()[-1].data)
        walker.bench.put(0.16, (math.pi, 0.0, 0.0))
        t0, seen = walker.bench.time, {}

        def look():
            t = walker.bench.time - t0
            if states.last().data == 'upside_down':
                seen.setdefault('detected', t)
            if recovering.last().data:
                seen.setdefault('recovering', t)
            if 'recovering' in seen and not recovering.last().data and \
                    states.last().data == 'upright':
                seen.setdefault('upright', t)
        while 'upright' not in seen and walker.bench.time - t0 < LIMIT:
            walker.send(0.03, 0.0, 0.0, 0.1, look)
        print('fall_recovery_sim: %s' % ', '.join('%s at %.2f s sim' % kv for kv in seen.items()))
        self.assertLess(seen.get('detected', math.inf), 1.0, seen)
        self.assertLess(seen.get('recovering', math.inf), 1.0, seen)
        self.assertIn('upright', seen, 'not back upright within %.0f s sim: %s' % (LIMIT, seen))
        self.assertLess(walker.pose()[3], 30.0)
        x0, y0, _, _ = walker.pose()
        walker.send(0.03, 0.0, 0.0, 3.0)
        self.assertEqual(states.last().data, 'upright')
        self.assertFalse(recovering.last().data)
        x1, y1, _, _ = walker.pose()
        self.assertGreater(math.hypot(x1 - x0, y1 - y0), 0.04, 'does not walk after recovering')

    def test_hardest_seeded_trials_are_recovered(self):
        bench = RosFallBench(self.driver)
        try:
            for seed in HARD_SEEDS:
                trial, = bench.trials(1, seed)
                result = bench.run_case(trial, LIMIT)
                print('fall_recovery_sim: seed %d %s: %s' % (
                    seed, trial.name, 'upright at %.1f s sim' % result.time if result.recovered
                    else 'not recovered, tilt %.0f deg' % result.final_tilt))
                self.assertTrue(result.recovered, 'seed %d (%s) not back on its feet within '
                                '%.0f s sim: %s' % (seed, trial.name, LIMIT, result))
        finally:
            bench.close()


if __name__ == '__main__':
    rostest.rosrun('my_gurdy_description', 'fall_recovery_sim', FallRecoverySim)
