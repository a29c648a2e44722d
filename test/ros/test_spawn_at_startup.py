#!/usr/bin/env python3
"""rostest: spawn calls made as soon as /gazebo/spawn_urdf_model is registered, while the server
may still be advertising its other services: both are served, a name of the world file's models
is refused (they are in before any call is served), the spawned model is in the world."""
import unittest

import rospy
import rostest
from gazebo_msgs import srv as gsrv
from geometry_msgs.msg import Pose

from my_gurdy_description.ros_util import wait_for_service

import sim_testing as st

URDF = ('<robot name="probe"><link name="base"><inertial><mass value="1"/>'
        '<inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>'
        '<collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link></robot>')


class SpawnAtStartup(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_spawn_at_startup')
        wait_for_service('/gazebo/spawn_urdf_model', timeout=st.WALL_TIMEOUT, poll=0.005)
        spawn = rospy.ServiceProxy('/gazebo/spawn_urdf_model', gsrv.SpawnModel)
        pose = Pose()
        pose.position.z, pose.orientation.w = 0.5, 1.0
        cls.clash = spawn('box', URDF, '', pose, '')       # a world file model's name
        cls.probe = spawn('probe', URDF, '', pose, '')

    def test_world_file_models_are_in_before_the_first_call(self):
        self.assertFalse(self.clash.success)
        self.assertEqual(self.clash.status_message,
                         'SpawnModel: Failure - entity [box] already exists.')

    def test_the_spawn_is_served_and_the_world_runs(self):
        self.assertTrue(self.probe.success, self.probe.status_message)
        names = st.gazebo('get_world_properties', gsrv.GetWorldProperties)().model_names
        self.assertEqual(names, ['ground_plane', 'wall', 'box', 'cylinder', 'ball', 'probe'])
        t0 = st.sim_now()
        st.wait_sim(0.05)
        self.assertGreater(st.sim_now(), t0)


if __name__ == '__main__':
    rostest.rosrun('my_gurdy_description', 'test_spawn_at_startup', SpawnAtStartup)
