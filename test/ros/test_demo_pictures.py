#!/usr/bin/env python3
"""`make demo` end to end, short (init + 2 hops, fast, into a temp dir): exit 0, the summary, and
pictures that show something: a GIF with many distinct frames where Gurdy's orange head is seen
and moves, a still with the robot in it, a plot with both curves; demo.bag holds the run, and
--from-bag draws the same pictures from it. (The demo starts its own master.)"""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import numpy as np
import rostest
from PIL import Image

from my_gurdy_description.description.urdf_model import load_urdf
from my_gurdy_description.record.plot import COMMANDED, MEASURED
from my_gurdy_description.tools import image_check
from my_gurdy_description.tools.demo import DEFAULT_URDF, FILES
from my_gurdy_description.tools.urdf_visualize import hue_mask, link_colour

MIN_ROBOT_SHARE = 0.003       # of a frame's pixels in the head's colour


def gif_frames(path):
    with Image.open(path) as im:
        frames = []
        for i in range(im.n_frames):
            im.seek(i)
            frames.append(np.asarray(im.convert('RGB')))
    return frames


def hex_rgb(colour):
    return tuple(int(colour[i:i + 2], 16) for i in (1, 3, 5))


class DemoPictures(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        cls.out = tempfile.mkdtemp(prefix='gurdy_demo_')
        proc = subprocess.run([sys.executable, '-m', 'my_gurdy_description.tools.demo', '--hops', '2',
                               '--fast', '--seed', '1', '--angle-change', '0.4', '--out', cls.out],
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                              universal_newlines=True, timeout=240)
        cls.rc, cls.log = proc.returncode, proc.stdout
        cls.paths = {k: os.path.join(cls.out, v) for k, v in FILES.items()}
        cls.head = link_colour(load_urdf(DEFAULT_URDF))

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.out, ignore_errors=True)

    def test_exit_0_and_summary(self):
        self.assertEqual(self.rc, 0, self.log)
        self.assertIn('[4/4] hop_2: arrived in ', self.log)
        self.assertIn('=== Gurdy demo summary ===', self.log)
        self.assertIn('moves: 4 done, 4 arrived, 0 not arrived', self.log)
        for text in ('upright (tilt < 30 deg):', 'distance travelled (base xy):', 'real-time factor'):
            self.assertIn(text, self.log)
        for key in FILES:
            self.assertTrue(os.path.getsize(self.paths[key]) > 0, key)

    def test_gif_shows_the_robot_moving(self):
        frames = gif_frames(self.paths['gif'])
        self.assertGreater(len(frames), 20)
        distinct = {f.tobytes() for f in frames}
        self.assertGreater(len(distinct), len(frames) // 2)
        background = image_check.dominant_colour(frames[0])
        shares = []
        for frame in frames[::max(1, len(frames) // 8)]:
            self.assertFalse(image_check.is_blank(frame))
            robot = hue_mask(frame, self.head)
            shares.append(robot.mean())
            self.assertTrue(image_check.differs_mask(frame, background)[robot].all())
        self.assertGreater(min(shares), MIN_ROBOT_SHARE, shares)
        # the legs move: the frames differ where the robot is, not only in the caption
        self.assertGreater(np.abs(frames[0][40:].astype(int) - frames[-1][40:].astype(int)).max(), 60)

    def test_still_shows_the_robot(self):
        still = image_check.load_rgb(self.paths['still'])
        self.assertEqual(still.shape[:2], (480, 640))
        self.assertGreater(hue_mask(still, self.head).mean(), 4 * MIN_ROBOT_SHARE)

    def test_the_bag_holds_the_run(self):
        import rosbag
        with rosbag.Bag(self.paths['bag']) as bag:
            topics = bag.get_type_and_topic_info().topics
        for topic, kind in (('/clock', 'rosgraph_msgs/Clock'),
                            ('/gurdy/joint_states', 'sensor_msgs/JointState'),
                            ('/gurdy/imu/data', 'sensor_msgs/Imu'),
                            ('/gurdy/odom', 'nav_msgs/Odometry'), ('/tf', 'tf2_msgs/TFMessage'),
                            ('/gurdy/head_upperlegM1_joint_position_controller/command',
                             'std_msgs/Float64')):
            self.assertEqual(topics[topic].msg_type, kind)
            self.assertGreater(topics[topic].message_count, 0, topic)

    def test_from_bag_draws_the_same_pictures(self):
        again = tempfile.mkdtemp(prefix='gurdy_demo_again_')
        try:
            proc = subprocess.run([sys.executable, '-m', 'my_gurdy_description.tools.demo',
                                   '--from-bag', self.paths['bag'], '--out', again],
                                  capture_output=True, text=True, timeout=240)
            self.assertEqual(proc.returncode, 0, proc.stdout + proc.stderr)
            self.assertIn('moves: 4 done, 4 arrived, 0 not arrived', proc.stdout)
            for key in ('gif', 'still', 'plot'):
                with open(self.paths[key], 'rb') as a, open(os.path.join(again, FILES[key]),
                                                             'rb') as b:
                    self.assertEqual(a.read(), b.read(), key)
        finally:
            shutil.rmtree(again, ignore_errors=True)

    def test_plot_has_both_curves(self):
        plot = image_check.load_rgb(self.paths['plot'])
        self.assertFalse(image_check.is_blank(plot))
        for colour in (COMMANDED, MEASURED):
            self.assertGreater(image_check.near_mask(plot, hex_rgb(colour), 40).mean(), 0.002, colour)


if __name__ == '__main__':
    rostest.rosrun('my_gurdy_description', 'demo_pictures', DemoPictures)
