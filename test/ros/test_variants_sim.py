#!/usr/bin/env python3
"""The variants' joints and camera in the simulation."""
import time
import unittest

import numpy as np
import rospy
import rostest
from gazebo_msgs import msg as gmsg, srv as gsrv
from sensor_msgs.msg import CameraInfo, Image, JointState

import sim_testing as st

YAW = ['head_upperlegM%d_yaw_joint' % n for n in (1, 2, 3)]
FEET = ['lowerlegM%d_footM%d_joint' % (n, n) for n in (1, 2, 3)]
PAN, TILT = 'head_camera_arm_joint', 'camera_arm_tilt_joint'


def image():
    m = rospy.wait_for_message('/gurdy/camera/image_raw', Image, timeout=60)
    return np.frombuffer(m.data, np.uint8).reshape(m.height, m.width, 3), m


def server_children():
    """The command lines of the simulation server's child processes."""
    import xmlrpc.client
    import psutil
    import rosgraph
    caller = rospy.get_name()
    server = xmlrpc.client.ServerProxy(rosgraph.Master(caller).lookupNode('/gazebo'))
    _, _, pid = server.getPid(caller)
    return [child.cmdline() for child in psutil.Process(pid).children()]


class Variants(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_variants_sim')
        st.Recorder('/gurdy/joint_states', JointState).wait(5)
        cls.pubs = st.command_publishers(YAW + FEET + [PAN, TILT] + st.JOINTS)

    def hold(self, targets, tolerance, sim_timeout=0.5):
        for joint, value in targets.items():
            self.pubs[joint].publish(value)
        st.wait_joints_at(targets, tolerance=tolerance, sim_timeout=sim_timeout)
        st.wait_sim(1.0)
        pos, _ = st.joint_positions()
        for joint, value in targets.items():
            self.assertAlmostEqual(pos[joint], value, delta=tolerance, msg=joint)
        self.assertLess(st.tilt_deg(st.model_state().pose.orientation), 30.0,
                        'Gurdy fell over moving %s' % ', '.join(targets))

    def test_1_joint_states_has_every_joint(self):
        pos, msg = st.joint_positions()
        self.assertEqual(list(msg.name), sorted(msg.name))
        for joint in YAW + FEET + [PAN, TILT]:
            self.assertIn(joint, pos)

    def test_2_yaw_joints_move_and_hold(self):
        self.hold({j: 0.5 for j in YAW}, 0.1)
        self.hold({j: -0.3 for j in YAW}, 0.1)

    def test_3_prismatic_feet_move_and_hold(self):
        # from the course's init pose (crouched, stable): on straight legs one foot a little
        # ahead of the others tips Gurdy over
        hips = {j: -1.55 for j in st.JOINTS if j.startswith('head_')}
        self.hold({**hips, **{j: 0.0 for j in st.JOINTS if j not in hips}}, 0.1)
        self.hold({j: -1.55 for j in st.JOINTS}, 0.1)
        # (feet lift the whole robot: 1 s, not the course joints' 0.5 s)
        self.hold({j: 0.015 for j in FEET}, 0.003, sim_timeout=1.0)
        self.hold({j: 0.0 for j in FEET}, 0.003, sim_timeout=1.0)

    def test_4_camera_arm_moves_and_holds(self):
        self.hold({PAN: 1.0, TILT: 0.6}, 0.05)

    def test_5_camera_sees_ground_and_follows_arm_and_robot(self):
        self.hold({PAN: 0.0, TILT: 0.5}, 0.05)
        first, msg = image()
        import PIL.Image
        import os
        out = os.path.join(st.ARTIFACTS, 'variants_camera.png')
        PIL.Image.fromarray(first).save(out)     # what the camera saw, for a person
        tilt = st.tilt_deg(st.model_state().pose.orientation)
        self.assertEqual((msg.width, msg.height, msg.encoding), (160, 120, 'rgb8'))
        info = rospy.wait_for_message('/gurdy/camera/camera_info', CameraInfo, timeout=30)
        self.assertAlmostEqual(info.K[0], 160 / (2 * np.tan(1.3962634 / 2)), places=3)
        # not blank; the lower half (tilted down) is ground, unlike the empty background
        self.assertGreater(first.std(), 10)
        lower = first[first.shape[0] // 2:]
        self.assertGreater(np.mean(np.any(lower != 255, axis=2)), 0.5,
                           'ground in the lower half (robot tilt %.1f deg; picture %s)' % (tilt, out))
        self.hold({PAN: 1.5}, 0.05)
        panned, later = image()
        self.assertGreater(np.mean(np.abs(panned.astype(int) - first.astype(int))), 2.0)
        # rendered beside the loop, each image stamped with the sim time of its 10 Hz due step
        periods = (later.header.stamp - msg.header.stamp).to_sec() / 0.1
        self.assertAlmostEqual(periods, round(periods), places=5)
        self.assertIn('my_gurdy_description.sensors.camera_worker',
                      [arg for child in server_children() for arg in child])
        st.gazebo('pause_physics')()
        s = st.model_state()
        ms = gmsg.ModelState(model_name='gurdy', pose=s.pose)
        ms.pose.position.x += 0.3
        ms.pose.position.y += 0.2
        self.assertTrue(st.gazebo('set_model_state', gsrv.SetModelState)(ms).success)
        self.assert_stepping_waits_for_every_image()
        st.gazebo('unpause_physics')()
        st.wait_sim(0.3)
        moved, _ = image()
        self.assertGreater(np.mean(np.abs(moved.astype(int) - panned.astype(int))), 2.0)

    def assert_stepping_waits_for_every_image(self):
        """Paused, /gazebo/step_physics: every due step's image comes out, none skipped."""
        from gurdy_msgs.srv import StepPhysics
        step = st.service('/gazebo/step_physics', StepPhysics)
        stamps = []
        sub = rospy.Subscriber('/gurdy/camera/image_raw', Image,
                               lambda m: stamps.append(m.header.stamp.to_sec()))
        for _ in range(100):                # until the server publishes to this subscriber
            start = step(100).sim_time.to_sec()
            if self.wait_for(lambda: stamps, 0.1):
                break
        self.assertTrue(step(500).success)
        after = lambda: [t for t in stamps if t >= start - 1e-9]
        self.assertTrue(self.wait_for(lambda: len(after()) >= 5, 10.0), stamps)
        sub.unregister()
        self.assertEqual(len(after()), 5)
        for a, b in zip(after(), after()[1:]):
            self.assertAlmostEqual(b - a, 0.1, places=6)

    @staticmethod
    def wait_for(check, wall_seconds):
        deadline = time.monotonic() + wall_seconds
        while not check() and time.monotonic() < deadline:
            time.sleep(0.01)
        return bool(check())

    def test_6_joint_mover_hops_on_the_variant(self):
        import subprocess
        self.hold({j: 0.0 for j in YAW + FEET}, 0.1)
        out = subprocess.run(['rosrun', 'my_gurdy_description', 'gurdy_joint_mover', '--mode', 'hop',
                              '--hops', '2', '--angle-change', '0.4', '--timeout', '3'],
                             capture_output=True, text=True, timeout=180)
        self.assertEqual(out.returncode, 0, out.stdout + out.stderr)
        self.assertIn('summary: moves: 4 done, 4 arrived', out.stdout + out.stderr)


if __name__ == '__main__':
    rostest.rosrun('my_gurdy_description', 'variants_sim', Variants)
