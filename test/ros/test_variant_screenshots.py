#!/usr/bin/env python3
"""rostest: one rviz screenshot per Gurdy variant, as a person would look at it.

For each variant, `roslaunch my_gurdy_description urdf_visualize.launch model:=<xacro> gui:=false
<variant>:=true` runs on a private Xvfb display; the screenshot (build/artifacts/variant_<name>.png,
the launch's output in variant_<name>.log) must show the robot in rviz's 3D view (not blank: enough
pixels that are neither background nor grid, in the head's colour), and /joint_states must carry
and TF must reach every joint and link of that variant's description (so the arg really went
through the launch files), in a pose that shows the new joints (POSE).
"""
import os
import tempfile
import unittest

import rospy
import rostest
import tf2_ros
import yaml
from sensor_msgs.msg import JointState

from my_gurdy_description.description.generate import run_xacro
from my_gurdy_description.description.urdf_model import parse_urdf
from my_gurdy_description.tools import screenshot, urdf_visualize

ROOT = os.path.realpath(os.path.join(os.path.dirname(__file__), '..', '..'))
XACRO = os.path.join(ROOT, 'urdf', 'gurdy.urdf.xacro')
ARTEFACTS = os.path.dirname(urdf_visualize.DEFAULT_OUT)
VARIANTS = {'yaw_joints': ('yaw_joints',), 'camera_arm': ('camera_arm',),
            'prismatic_feet': ('prismatic_feet',),
            'all': ('yaw_joints', 'camera_arm', 'prismatic_feet')}
# config/urdf.rviz frames the base robot; the camera arm reaches 0.09 m above base_link, so the
# view here looks a little higher and from further away (the rest of the config unchanged)
VIEW = {'Distance': 0.42, 'Focal Point': {'X': 0, 'Y': 0, 'Z': -0.02}}
# a pose that shows what each variant adds (joint_state_publisher's `zeros`: its start positions;
# names a variant does not have are ignored): legs bent and turned, feet out, camera aimed
POSE = {}
for _n in (1, 2, 3):
    POSE.update({'head_upperlegM%d_joint' % _n: -0.6, 'upperlegM%d_lowerlegM%d_joint' % (_n, _n): 1.2,
                 'head_upperlegM%d_yaw_joint' % _n: 0.5, 'lowerlegM%d_footM%d_joint' % (_n, _n): 0.02})
POSE.update({'head_camera_arm_joint': 0.8, 'camera_arm_tilt_joint': 0.6})
JSP_ZEROS = '/joint_state_publisher/zeros'


def variant_rviz_config(directory):
    with open(urdf_visualize.DEFAULT_CONFIG) as f:
        config = yaml.safe_load(f)
    config['Visualization Manager']['Views']['Current'].update(VIEW)
    path = os.path.join(directory, 'variants.rviz')
    with open(path, 'w') as f:
        yaml.safe_dump(config, f, sort_keys=False)
    return path


class VariantScreenshotsTest(unittest.TestCase):

    def _shoot(self, name, args, display, rviz_config):
        model = parse_urdf(run_xacro(XACRO, {a: 'true' for a in args}), name)
        shot = os.path.join(ARTEFACTS, 'variant_%s.png' % name)
        seen = {}
        colours = urdf_visualize.rviz_colours()
        accept = urdf_visualize.robot_check(colours, urdf_visualize.link_colour(model), seen)
        command = urdf_visualize.launch_command(XACRO, gui=False) + ['%s:=true' % a for a in args]
        command.append('rvizconfig:=' + rviz_config)
        with open(os.path.join(ARTEFACTS, 'variant_%s.log' % name), 'w') as log:
            with screenshot.running(command, display, log=log) as proc:
                taken = screenshot.shoot(proc, shot, urdf_visualize.RVIZ_WINDOW, display,
                                         accept=accept, timeout=180,
                                         steady=urdf_visualize.view_part(colours))
                rospy.loginfo('variant %s: window after %.1f s, picture after %.1f s, %s', name,
                              taken.window_seconds, taken.seconds, taken.grabs)
                state = rospy.wait_for_message('/joint_states', JointState, timeout=30)
                buffer = tf2_ros.Buffer()
                listener = tf2_ros.TransformListener(buffer)
                reached = [link for link in model.links if buffer.can_transform(
                    'base_link', link, rospy.Time(0), rospy.Duration(20))]
                listener.unregister()
        rospy.loginfo('variant %s: %s %s', name, shot, seen)
        return model, shot, seen, reached, dict(zip(state.name, state.position))

    def test_every_variant_is_drawn_with_all_its_links(self):
        os.makedirs(ARTEFACTS, exist_ok=True)
        rospy.set_param(JSP_ZEROS, POSE)
        self.addCleanup(rospy.delete_param, JSP_ZEROS)
        with screenshot.VirtualDisplay() as display, tempfile.TemporaryDirectory() as tmp:
            rviz_config = variant_rviz_config(tmp)
            for name, args in VARIANTS.items():
                with self.subTest(variant=name):
                    model, shot, seen, reached, joints = self._shoot(name, args, display,
                                                                     rviz_config)
                    self.assertTrue(os.path.getsize(shot) > 0)
                    self.assertTrue(urdf_visualize.robot_visible(seen), seen)
                    self.assertEqual(sorted(reached), sorted(model.links))
                    self.assertEqual(sorted(joints), sorted(model.movable_joints()))
                    for joint, position in joints.items():   # drawn in the pose
                        self.assertAlmostEqual(position, POSE[joint], delta=1e-9)


if __name__ == '__main__':
    rospy.init_node('test_variant_screenshots')
    rostest.rosrun('my_gurdy_description', 'variant_screenshots', VariantScreenshotsTest)
