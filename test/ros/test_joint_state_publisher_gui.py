#!/usr/bin/env python3
"""rostest: `rosrun my_gurdy_description joint_state_publisher_gui` on a private Xvfb display.

It must not crash (Debian's own program dies at once with a TypeError from QSlider.setValue), must
map its window, publish /joint_states with exactly the URDF's movable joints at their zero
positions, and keep running. Its screenshot is kept in build/artifacts/.
"""
import os
import tempfile
import time
import unittest

import rospy
import rostest
from sensor_msgs.msg import JointState

from my_gurdy_description.description.urdf_model import parse_urdf
from my_gurdy_description.tools import screenshot

ROOT = os.path.realpath(os.path.join(os.path.dirname(__file__), '..', '..'))
SHOT = os.path.join(ROOT, 'build', 'artifacts', 'joint_state_publisher_gui.png')
COMMAND = ['rosrun', 'my_gurdy_description', 'joint_state_publisher_gui']
UPSTREAM = ['/usr/lib/joint_state_publisher_gui/joint_state_publisher_gui']


class JointStatePublisherGuiTest(unittest.TestCase):

    def test_starts_shows_sliders_and_publishes_the_revolute_joints(self):
        model = parse_urdf(rospy.get_param('/robot_description'))
        with tempfile.TemporaryFile('w+') as log, screenshot.VirtualDisplay() as display:
            with screenshot.running(COMMAND, display, log=log) as proc:
                try:
                    shot = screenshot.shoot(proc, SHOT, 'Joint State Publisher', display, timeout=90)
                    msg = rospy.wait_for_message('/joint_states', JointState, timeout=30)
                    time.sleep(2.0)
                    alive = proc.poll() is None
                except Exception:
                    log.seek(0)
                    rospy.logerr('joint_state_publisher_gui output:\n%s', log.read())
                    raise
            log.seek(0)
            output = log.read()
        self.assertTrue(alive, output)
        self.assertNotIn('Traceback', output)
        self.assertIn('joint_state_publisher_gui', shot.window.title)
        self.assertGreater(shot.window.width * shot.window.height, 100 * 100)
        self.assertEqual(sorted(msg.name), sorted(model.movable_joints()))
        self.assertEqual(len(msg.name), 6)
        for name, position in zip(msg.name, msg.position):
            self.assertAlmostEqual(position, 0.0, delta=1e-3, msg=name)

    def test_debian_program_itself_crashes_here(self):
        """The control: the unpatched program dies on this display at once, so the test above
        would see the crash (if this fails, Debian fixed it and the wrapper can go)."""
        with tempfile.TemporaryFile('w+') as log, screenshot.VirtualDisplay() as display:
            with screenshot.running(UPSTREAM, display, log=log) as proc:
                code = proc.wait(timeout=60)
            log.seek(0)
            output = log.read()
        self.assertNotEqual(code, 0)
        self.assertIn("setValue(self, a0: int): argument 1 has unexpected type 'float'", output)


if __name__ == '__main__':
    rospy.init_node('test_joint_state_publisher_gui')
    rostest.rosrun('my_gurdy_description', 'jsp_gui_wrapper', JointStatePublisherGuiTest)
