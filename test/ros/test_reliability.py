#!/usr/bin/env python3
"""bench/soak.py --quick end to end (its own private master): exit 0, and its table has every
part with all checks passed."""
import os
import subprocess
import sys
import unittest

import rostest

PARTS = ('bad', 'spawn', 'soak standing', 'flood', 'faults')


class Reliability(unittest.TestCase):

    def test_the_short_reliability_run_passes(self):
        env = dict(os.environ)
        env.pop('ROS_MASTER_URI', None)
        out = subprocess.run([sys.executable, '-m', 'my_gurdy_description.bench.soak', '--quick'],
                             env=env, timeout=220, stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, text=True)
        print(out.stdout)
        table = [l for l in out.stdout.splitlines() if not l.startswith('soak:')]
        self.assertEqual(out.returncode, 0, out.stdout)
        self.assertRegex(table[-1], r'^\d+ checks, 0 failed$')
        for part in PARTS:
            self.assertTrue(any(l.startswith(part + ' ') for l in table), part)
        self.assertNotIn('Traceback', out.stdout)


if __name__ == '__main__':
    rostest.rosrun('my_gurdy_description', 'reliability', Reliability)
