#!/usr/bin/env python3
"""bench/walk_ros.py end to end (its own private master, gurdy_walk.launch in fast mode,
stepped; cmd_vel in, /gurdy/odom out): 0.03 m/s in 2 directions and the two turns, 5 s sim each,
exit 0, one report line per direction and turn with the figures a walking robot gives (>= 0.02
m/s, turns in the commanded sense), the summary lines, the speed line and the paths plot."""
import os
import re
import subprocess
import sys
import unittest

import rostest


class BenchWalkRos(unittest.TestCase):

    def test_reports_walking_measured_on_odom(self):
        env = dict(os.environ)
        env.pop('ROS_MASTER_URI', None)
        run = subprocess.run([sys.executable, '-m', 'my_gurdy_description.bench.walk_ros',
                              '--seconds', '5', '--directions', '2', '--speeds', '0.03'],
                             env=env, timeout=240, stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, text=True)
        out = run.stdout
        self.assertEqual(run.returncode, 0, out)
        speeds = [float(v) for v in re.findall(r'^walk 0.030 m/s dir +\d+ deg: ([0-9.]+) m/s', out,
                                               re.M)]
        self.assertEqual(len(speeds), 2, out)
        for speed in speeds:
            self.assertGreaterEqual(speed, 0.02, out)
        turns = re.findall(r'^turn ([+-][0-9.]+) rad/s: achieved ([+-][0-9.]+)', out, re.M)
        self.assertEqual(len(turns), 2, out)
        for commanded, achieved in turns:
            self.assertGreater(float(commanded) * float(achieved), 0, out)
        self.assertRegex(out, r'walk 0.030 m/s: \d/2 directions within 20 %')
        self.assertRegex(out, r'walking through ROS, fast mode \(stepped\)')
        self.assertRegex(out, r'bench: \d+ s sim in \d+ s wall: [0-9.]+x real time')
        self.assertIn('walk_paths_ros_fast.png', out)


if __name__ == '__main__':
    rostest.rosrun('my_gurdy_description', 'bench_walk_ros', BenchWalkRos)
