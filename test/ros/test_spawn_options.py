#!/usr/bin/env python3
"""spawn_model's command line against the world: -J sticks, duplicates fail, two robots,
and the same command script gives the same joint_states twice."""
import os
import subprocess
import time
import unittest

import rosparam
import rospkg
import rospy
import rostest
from control_msgs.msg import JointControllerState
from sensor_msgs.msg import JointState

import sim_testing as st
from my_gurdy_description.description.namespaces import with_robot_namespace

PKG = rospkg.RosPack().get_path('my_gurdy_description')
CONFIG = rosparam.load_file(os.path.join(PKG, 'config', 'gurdy_control.yaml'))[0][0]['gurdy']


def description_param(args):
    """The parameter with Gurdy's description in the -robot_namespace of `args` (its plugins all
    name /gurdy, which a spawn's namespace does not replace, as in Gazebo), else
    robot_description."""
    args = list(args)
    if '-robot_namespace' not in args:
        return 'robot_description'
    ns = args[args.index('-robot_namespace') + 1]
    if not ns.startswith('/') or not ns[1:].isalnum():
        return 'robot_description'              # a bad name: the spawn is refused anyway
    param = ns + '_description'
    rospy.set_param(param, with_robot_namespace(rospy.get_param('/robot_description'), ns))
    return param


def spawn_model(*args):
    return subprocess.run(st.rosrun('my_gurdy_description', 'spawn_model') +
                          ['-urdf', '-param', description_param(args)] + list(args),
                          capture_output=True, text=True, timeout=120)


def start_controllers(ns):
    rospy.set_param('/' + ns, CONFIG)
    return subprocess.Popen(st.rosrun('my_gurdy_description', 'spawner') +
                            ['--namespace', '/' + ns, '--timeout', '60'] + list(CONFIG),
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


class SpawnOptions(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_spawn_options')
        cls.spawners = []

    @classmethod
    def tearDownClass(cls):
        for p in cls.spawners:
            p.terminate()
            p.wait(30)

    def test_1_initial_joints_stick(self):
        out = spawn_model('-model', 'g1', '-robot_namespace', '/g1', '-z', '0.2',
                          '-J', 'head_upperlegM1_joint', '-0.8', '-J', 'upperlegM1_lowerlegM1_joint', '0.5')
        self.assertEqual(out.returncode, 0, out.stderr)
        self.spawners.append(start_controllers('g1'))
        st.Recorder('/g1/joint_states', JointState).wait(5)
        st.wait_sim(2.0)
        pos, _ = st.joint_positions('/g1')
        self.assertAlmostEqual(pos['head_upperlegM1_joint'], -0.8, delta=0.1)
        self.assertAlmostEqual(pos['upperlegM1_lowerlegM1_joint'], 0.5, delta=0.1)

    def test_2_duplicate_and_bad_input_exit_1(self):
        out = spawn_model('-model', 'g1', '-robot_namespace', '/g1')
        self.assertEqual(out.returncode, 1)
        self.assertIn('already exists', out.stderr)
        self.assertNotIn('Traceback', out.stderr)
        out = spawn_model('-model', 'g9', '-J', 'no_such_joint', '1.0')
        self.assertEqual(out.returncode, 1)
        self.assertNotIn('Traceback', out.stderr)
        out = subprocess.run(st.rosrun('my_gurdy_description', 'spawn_model') +
                             ['-urdf', '-file', '/nonexistent.urdf', '-model', 'g8'],
                             capture_output=True, text=True, timeout=60)
        self.assertEqual(out.returncode, 1)
        self.assertIn('/nonexistent.urdf', out.stderr)

    def test_2_names_and_joint_limits_refused_before_anything_is_half_done(self):
        from gazebo_msgs import msg as gmsg, srv as gsrv
        out = spawn_model('-model', 'g7', '-robot_namespace', 'bad ns!', '-x', '1', '-z', '0.14')
        self.assertEqual(out.returncode, 1)
        self.assertEqual(out.stderr.strip().splitlines(), [
            "spawn_model: error: -robot_namespace 'bad ns!' is not a legal ROS name (letters, "
            "digits, _ and /, each part starting with a letter)"])
        r = st.gazebo('spawn_urdf_model', gsrv.SpawnModel)(
            'g7', rospy.get_param('/robot_description'), 'bad ns!', gmsg.ModelState().pose, '')
        self.assertFalse(r.success)
        self.assertIn("robot namespace 'bad ns!' is not a legal ROS name", r.status_message)
        out = spawn_model('-model', 'g6', '-robot_namespace', '/g6', '-x', '2', '-J',
                          'head_upperlegM1_joint', '100')
        self.assertEqual(out.returncode, 1)
        self.assertIn("position 100 is outside its limits [-1.55, 0]", out.stderr)
        self.assertIn('model g6 not spawned', out.stderr)
        self.assertNotIn('Traceback', out.stderr)
        names = st.gazebo('get_world_properties', gsrv.GetWorldProperties)().model_names
        self.assertNotIn('g7', names)
        self.assertNotIn('g6', names)
        import rosservice
        self.assertEqual([s for s in rosservice.get_service_list() if s.startswith(('/g6', '/g7'))], [])

    def test_3_two_robots_in_one_world(self):
        out = spawn_model('-model', 'g2', '-robot_namespace', '/g2', '-x', '0.5', '-z', '0.2')
        self.assertEqual(out.returncode, 0, out.stderr)
        self.spawners.append(start_controllers('g2'))
        st.Recorder('/g2/joint_states', JointState).wait(5)
        hip = 'head_upperlegM2_joint_position_controller/state'
        g1_before = rospy.wait_for_message('/g1/' + hip, JointControllerState, timeout=30)
        pubs = st.command_publishers(['head_upperlegM2_joint'], ns='/g2')
        pubs['head_upperlegM2_joint'].publish(-1.0)
        st.wait_joints_at({'head_upperlegM2_joint': -1.0}, sim_timeout=2.0, ns='/g2')
        g1_after = rospy.wait_for_message('/g1/' + hip, JointControllerState, timeout=30)
        g2_state = rospy.wait_for_message('/g2/' + hip, JointControllerState, timeout=30)
        self.assertEqual(g2_state.set_point, -1.0)
        self.assertEqual(g1_after.set_point, g1_before.set_point)   # g1 did not get g2's command
        self.assertNotEqual(g1_after.set_point, -1.0)
        self.assertGreater(st.model_state('g2').pose.position.x, 0.4)

    def test_4_same_script_same_joint_states(self):
        st.assert_same_script_same_joint_states(self, '/g1')

    def test_5_unpause_wait_and_bond(self):
        from gazebo_msgs.srv import GetWorldProperties
        world = st.gazebo('get_world_properties', GetWorldProperties)
        models = lambda: world().model_names
        st.gazebo('pause_physics')()
        t0 = world().sim_time                             # no /clock while paused
        out = spawn_model('-model', 'g3', '-robot_namespace', '/g3', '-x', '-0.5', '-z', '0.2',
                          '-unpause')
        self.assertEqual(out.returncode, 0, out.stderr)
        st.wait_sim(0.2)                                  # -unpause: time runs again
        self.assertGreater(st.sim_now(), t0)
        base = st.rosrun('my_gurdy_description', 'spawn_model') + ['-urdf', '-z', '0.2']
        g4 = ['-model', 'g4', '-robot_namespace', '/g4', '-y', '0.5', '-wait', 'g5']
        waiting = subprocess.Popen(base + ['-param', description_param(g4)] + g4)
        time.sleep(3.0)
        self.assertNotIn('g4', models())                  # -wait: not before g5 exists
        g5 = ['-model', 'g5', '-robot_namespace', '/g5', '-y', '-0.5', '-b']
        bonded = subprocess.Popen(base + ['-param', description_param(g5)] + g5)
        self.assertEqual(waiting.wait(60), 0)
        self.assertIn('g4', models())
        self.assertIn('g5', models())
        bonded.send_signal(2)                             # -b: the model goes with the spawner
        bonded.wait(60)
        deadline = time.time() + 30
        while 'g5' in models() and time.time() < deadline:
            time.sleep(0.1)
        self.assertNotIn('g5', models())


if __name__ == '__main__':
    rostest.rosrun('my_gurdy_description', 'spawn_options', SpawnOptions)
