#!/usr/bin/env python3
"""rostest: the course's URDF tool on gurdy.urdf, as a person would run it, on a private Xvfb.

The screenshot (build/artifacts/urdf_visualize.png, the launch's output next to it) must show the
robot in rviz's 3D view: enough pixels that are neither background nor grid, and the head's colour.
"""
import os
import unittest

import rosgraph
import rospy
import rostest
import tf2_ros
from sensor_msgs.msg import JointState

from my_gurdy_description.description.urdf_model import load_urdf
from my_gurdy_description.tools import urdf_visualize

ROOT = os.path.realpath(os.path.join(os.path.dirname(__file__), '..', '..'))
URDF = os.path.join(ROOT, 'urdf', 'gurdy.urdf')
COURSE_MODEL_ARG = '$(find my_gurdy_description)/urdf/gurdy.urdf'
ARTEFACTS = os.path.dirname(urdf_visualize.DEFAULT_OUT)
SHOT = os.path.join(ARTEFACTS, 'urdf_visualize.png')


def publishers(topic):
    pubs, _, _ = rosgraph.Master('/test_urdf_visualize').getSystemState()
    return next((nodes for name, nodes in pubs if name == topic), [])


class UrdfVisualizeTest(unittest.TestCase):

    def test_rviz_draws_gurdy_with_sliders_and_tf(self):
        model = load_urdf(URDF)
        seen = {}

        def while_running():
            msg = rospy.wait_for_message('/joint_states', JointState, timeout=30)
            seen['joints'] = list(msg.name)
            seen['positions'] = list(msg.position)
            seen['publishers'] = publishers('/joint_states')
            tf = tf2_ros.Buffer()
            tf2_ros.TransformListener(tf)
            seen['tf'] = [link for link in model.links
                          if tf.can_transform('base_link', link, rospy.Time(0), rospy.Duration(15))]

        os.makedirs(ARTEFACTS, exist_ok=True)
        with open(os.path.join(ARTEFACTS, 'urdf_visualize.log'), 'w') as log:
            metrics = urdf_visualize.take(URDF, SHOT, gui=True, log=log, timeout=180,
                                          model_arg=COURSE_MODEL_ARG, while_running=while_running)
        rospy.loginfo('urdf_visualize screenshot %s: %s', SHOT, metrics)
        self.assertTrue(os.path.getsize(SHOT) > 0)
        self.assertTrue(urdf_visualize.robot_visible(metrics), metrics)
        self.assertEqual(sorted(seen['joints']), sorted(model.movable_joints()))
        self.assertEqual(len(seen['joints']), 6)
        for position in seen['positions']:
            self.assertAlmostEqual(position, 0.0, delta=1e-3)  # sliders start centred on zero
        self.assertEqual(seen['publishers'], ['/joint_state_publisher_gui'])
        self.assertEqual(sorted(seen['tf']), sorted(model.links))


if __name__ == '__main__':
    rospy.init_node('test_urdf_visualize')
    rostest.rosrun('my_gurdy_description', 'urdf_visualize', UrdfVisualizeTest)
