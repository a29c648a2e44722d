#!/usr/bin/env python3
"""rostest: a launch file in the course's style (gazebo_ros, controller_manager) brings up the
course's topics; the command lines of gazebo_ros and controller_manager work as upstream's."""
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest

import rosgraph
import rospy
import rostest
import tf2_ros
from controller_manager_msgs import srv as cm
from gazebo_msgs import srv as gsrv
from sensor_msgs.msg import JointState

import sim_testing as st

NS = '/gurdy'
HIP1 = 'head_upperlegM1_joint_position_controller'
HIP2 = 'head_upperlegM2_joint_position_controller'
CONTROLLERS = ['joint_state_controller'] + ['%s_position_controller' % j for j in st.JOINTS]
FIXTURES = os.path.join(os.path.dirname(os.path.dirname(os.path.realpath(__file__))), 'fixtures')


def cm_cli(*args):
    """`rosrun controller_manager controller_manager ARGS` in Gurdy's namespace."""
    env = dict(os.environ, ROS_NAMESPACE=NS)
    return subprocess.run(['rosrun', 'controller_manager', 'controller_manager'] + list(args),
                          capture_output=True, text=True, timeout=60, env=env)


def states():
    lst = st.service(NS + '/controller_manager/list_controllers', cm.ListControllers)
    return {c.name: c.state for c in lst().controller}


def wait_state(name, state):
    deadline = time.time() + st.WALL_TIMEOUT
    while states().get(name) != state:
        if time.time() > deadline:
            raise AssertionError('%s is %s, wanted %s' % (name, states().get(name), state))
        time.sleep(0.1)


class CourseStyle(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_course_style')
        st.Recorder(NS + '/joint_states', JointState).wait(5)
        for name in CONTROLLERS:
            wait_state(name, 'running')

    def test_1_the_course_topics_with_their_types(self):
        types = dict(rosgraph.Master('/test').getTopicTypes())
        self.assertEqual(types[NS + '/joint_states'], 'sensor_msgs/JointState')
        for joint in st.JOINTS:
            self.assertEqual(types['%s/%s_position_controller/command' % (NS, joint)],
                             'std_msgs/Float64')
        self.assertEqual(types['/clock'], 'rosgraph_msgs/Clock')
        self.assertEqual(types['/tf'], 'tf2_msgs/TFMessage')
        _, msg = st.joint_positions()
        self.assertEqual(sorted(msg.name), sorted(st.JOINTS))

    def test_2_a_command_moves_its_joint_and_tf_follows(self):
        pubs = st.command_publishers(['head_upperlegM1_joint'])
        start = st.send_paused(pubs, {'head_upperlegM1_joint': -1.0})
        st.wait_joints_at({'head_upperlegM1_joint': -1.0}, sim_timeout=0.5, start=start)
        buffer = tf2_ros.Buffer()
        tf2_ros.TransformListener(buffer)
        t = buffer.lookup_transform('head_link', 'footM1_link', rospy.Time(0), rospy.Duration(30))
        self.assertGreater(abs(t.transform.translation.z), 0.02)     # the leg hangs off the head
        pubs['head_upperlegM1_joint'].publish(0.0)

    def test_3_the_world_is_the_world_file(self):
        world = st.gazebo('get_world_properties', gsrv.GetWorldProperties)()
        self.assertEqual(world.model_names, ['ground_plane', 'gurdy'])
        physics = st.gazebo('get_physics_properties', gsrv.GetPhysicsProperties)()
        self.assertEqual((physics.time_step, physics.max_update_rate), (0.001, 0.0))
        light = st.gazebo('get_light_properties', gsrv.GetLightProperties)('sun')
        self.assertTrue(light.success)

    def test_4_controller_manager_command_line(self):
        out = cm_cli('list')
        self.assertEqual(out.returncode, 0, out.stderr)
        lines = sorted(out.stdout.splitlines())
        self.assertEqual(len(lines), 7, out.stdout)
        self.assertIn('%s - hardware_interface::EffortJointInterface ( running )' % HIP1, lines)
        self.assertIn('joint_state_controller - hardware_interface::JointStateInterface '
                      '( running )', lines)
        out = cm_cli('stop', HIP1)
        self.assertEqual((out.returncode, out.stdout.strip()),
                         (0, "Stopped ['%s'] successfully" % HIP1))
        self.assertEqual(states()[HIP1], 'stopped')
        out = cm_cli('kill', HIP1)            # stopping a stopped one fails (STRICT), then unload
        self.assertEqual((out.returncode, out.stdout.splitlines()),
                         (1, ["Error when starting [] and stopping ['%s']" % HIP1,
                              'Unloaded %s successfully' % HIP1]))
        self.assertNotIn(HIP1, states())
        out = cm_cli('spawn', HIP1)
        self.assertEqual((out.returncode, out.stdout.splitlines()),
                         (0, ['Loaded %s' % HIP1, "Started ['%s'] successfully" % HIP1]))
        self.assertEqual(states()[HIP1], 'running')

    def test_5_unspawner_stops_until_killed(self):
        proc = subprocess.Popen(['rosrun', 'controller_manager', 'unspawner', HIP2,
                                 '__ns:=' + NS], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                text=True)
        try:
            wait_state(HIP2, 'stopped')
        finally:
            proc.send_signal(signal.SIGINT)
            proc.wait(30)
        wait_state(HIP2, 'running')

    def test_6_spawn_model_sdf(self):
        base = ['rosrun', 'gazebo_ros', 'spawn_model', '-sdf']
        out = subprocess.run(base + ['-file', os.path.join(FIXTURES, 'worlds', 'box.sdf'),
                                     '-model', 'box', '-x', '0.5'],
                             capture_output=True, text=True, timeout=60)
        self.assertEqual(out.returncode, 0, out.stderr)
        props = st.gazebo('get_model_properties', gsrv.GetModelProperties)('box')
        self.assertEqual((props.body_names, props.geom_names, props.is_static),
                         (['link'], ['collision'], False))
        duplicate = subprocess.run(base + ['-file', os.path.join(FIXTURES, 'worlds', 'box.sdf'),
                                           '-model', 'box'], capture_output=True, text=True,
                                   timeout=60)
        self.assertEqual(duplicate.returncode, 1)
        self.assertEqual(duplicate.stderr.strip().splitlines()[-1],
                         'spawn_model: error: SpawnModel: Failure - entity already exists.')
        st.gazebo('delete_model', gsrv.DeleteModel)('box')


    def test_7_a_bag_recorded_with_rosbag_record_draws_the_demo_pictures(self):
        out = tempfile.mkdtemp(prefix='gurdy_bag_')
        try:
            st.gazebo('reset_simulation')()      # on its feet, whatever the tests above did
            pubs = st.command_publishers(st.JOINTS)
            bag = os.path.join(out, 'user.bag')
            record = subprocess.Popen(['rosbag', 'record', '-a', '-O', bag],
                                      stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT,
                                      start_new_session=True)
            deadline = time.time() + st.WALL_TIMEOUT
            while any(p.get_num_connections() < 2 for p in pubs.values()):   # + rosbag
                self.assertLess(time.time(), deadline, 'rosbag record did not subscribe')
                time.sleep(0.05)
            st.wait_sim(0.3)
            for hip, knee in ((-0.6, -0.8), (-0.2, -0.3)):
                # sent while paused: all six commands are recorded at one sim time, one move
                st.send_paused(pubs, {j: hip if j.startswith('head') else knee for j in st.JOINTS})
                st.wait_sim(1.0)
            os.killpg(record.pid, signal.SIGINT)
            record.wait(60)
            st.gazebo('pause_physics')()        # the pictures are drawn from the bag alone
            demo = subprocess.run([sys.executable, '-m', 'my_gurdy_description.tools.demo',
                                   '--from-bag', bag, '--out', out, '--fps', '5', '--size',
                                   '160x120'], capture_output=True, text=True, timeout=240)
            self.assertEqual(demo.returncode, 0, demo.stdout + demo.stderr)
            moves = re.search(r'moves: (\d+) done, (\d+) arrived', demo.stdout)
            self.assertTrue(moves and int(moves.group(1)) >= 2, demo.stdout)
            self.assertEqual(moves.group(1), moves.group(2), demo.stdout)   # every move arrived
            self.assertIn('upright (tilt < 30 deg): 100.0 %', demo.stdout)
            for name in ('demo_hop.gif', 'demo_still.png', 'demo_joints.png'):
                self.assertGreater(os.path.getsize(os.path.join(out, name)), 1000, name)
            for joint in st.JOINTS:
                pubs[joint].publish(0.0)
        finally:
            st.gazebo('unpause_physics')()
            shutil.rmtree(out, ignore_errors=True)


if __name__ == '__main__':
    rostest.rosrun('my_gurdy_description', 'course_style', CourseStyle)
