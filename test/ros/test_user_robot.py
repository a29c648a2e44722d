#!/usr/bin/env python3
"""A user's own robot package (test/fixtures/user_robot) runs as in Gazebo: its plugins' topics
have gazebo_ros' names and rates (measured on the paused world stepped with
/gazebo/step_physics), its feet report their contacts with the ground and carry its weight, and
gym-style resets leave it standing and calm."""
import math
import time
import unittest

import rosgraph
import rospy
import rostest
from gazebo_msgs import msg as gmsg, srv as gsrv
from gazebo_msgs.msg import ContactsState
from geometry_msgs.msg import Vector3, Wrench, WrenchStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import CameraInfo, Image, Imu, JointState
from std_msgs.msg import Float64

import sim_testing as st
from my_gurdy_description.bench.ros_bench import SimDriver

NS = '/crawler'
LEGS = ('fl', 'fr', 'rl', 'rr')
JOINTS = ['%s_%s_joint' % (leg, j) for leg in LEGS for j in ('hip', 'knee')]
CONTROLLERS = {j: j.replace('_joint', '_position_controller') for j in JOINTS}
MASS = 1.5 + 4 * (0.15 + 0.1 + 0.02) + 0.05       # kg, the xacro's masses
G = 9.8
TOPICS = {'/crawler/camera/image_raw': Image, '/crawler/camera/camera_info': CameraInfo,
          '/imu': Imu, '/crawler/odom': Odometry, '/crawler/joint_states': JointState}
TOPICS.update({'/%s_foot/bumper' % leg: ContactsState for leg in LEGS})
TOPICS.update({'/fl_knee/wrench': WrenchStamped, '/crawler/hips/joint_states': JointState})
# requested rate (Hz) -> what Gazebo gives at a 1 ms step: sensors (camera, contact) at their
# rate on average, plugins throttled by elapsed time every ceil(period / step) steps
RATES = {'/crawler/camera/image_raw': 30.0, '/imu': 1000.0 / 4, '/crawler/odom': 1000.0 / 34,
         '/crawler/joint_states': 50.0, '/fl_foot/bumper': 60.0, '/fl_knee/wrench': 100.0,
         '/crawler/hips/joint_states': 40.0}
WINDOW = 1000                                       # physics steps stepped for the rates


def arrived(recorder, stamp):
    """Until the recorder holds a message stamped at or after `stamp` (sim s)."""
    deadline = time.time() + st.WALL_TIMEOUT
    while True:
        last = recorder.last()
        if last is not None and last.header.stamp.to_sec() >= stamp:
            return
        if time.time() > deadline:
            raise AssertionError('%s: nothing stamped %.3f s or later' % (recorder.sub.name, stamp))
        time.sleep(0.01)


def world():
    return st.gazebo('get_world_properties', gsrv.GetWorldProperties)()


class UserRobot(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_user_robot')
        cls.pubs = {j: rospy.Publisher('%s/%s/command' % (NS, c), Float64, queue_size=1,
                                       latch=True) for j, c in CONTROLLERS.items()}
        st.wait_controllers_running(list(CONTROLLERS.values()), NS)

    def test_1_topics_have_upstream_names(self):
        published = dict(rosgraph.Master('/test').getPublishedTopics(''))
        for topic, msg_type in TOPICS.items():
            self.assertEqual(published.get(topic), msg_type._type, topic)
        subscribed = dict(rosgraph.Master('/test').getSystemState()[1])
        self.assertIn('/gazebo', subscribed.get('/lift', []))      # the force plugin's topic
        self.assertNotIn('/crawler/crawler/camera/image_raw', published)
        rospy.wait_for_service('/imu_service', st.WALL_TIMEOUT)      # <serviceName>, global

    def test_2_rates_and_feet_contacts_when_stepped(self):
        recorders = {t: st.Recorder(t, TOPICS[t]) for t in TOPICS}
        for r in recorders.values():
            r.wait_connected()
        stepper = SimDriver(ns=NS, sync='joint_states')
        try:
            stepper.steps(20)
            start = world().sim_time
            for r in recorders.values():
                r.clear()
            end = stepper.step(WINDOW).sim_time.to_sec()
            # every topic's last message of the window has arrived (a connection delivers in
            # order, so all the earlier ones have too)
            for topic, r in recorders.items():
                arrived(r, end - 1.5 / RATES.get(topic, 30.0))
            got = {t: r.wait(1) for t, r in recorders.items()}
        finally:
            for r in recorders.values():
                r.unregister()
            stepper.close()
        for topic, rate in RATES.items():
            stamps = [m.header.stamp.to_sec() for m in got[topic]]
            inside = [s for s in stamps if s > start]    # (earlier ones were in flight)
            # stamped in sim time: at most the time the last step reaches (the controllers'
            # update at the start of a step stamps that step's end, as Gazebo's world update)
            self.assertLessEqual(max(inside), end + 0.001 + 1e-9, topic)
            measured = len(inside) / (end - start)
            rospy.loginfo('%s: %.1f Hz (Gazebo: %.1f Hz)', topic, measured, rate)
            self.assertLess(abs(measured - rate), 0.1 * rate, '%s: %.1f Hz' % (topic, measured))
        total = 0.0
        for leg in LEGS:
            msg = got['/%s_foot/bumper' % leg][-1]
            self.assertEqual(msg.header.frame_id, 'world')
            (state,) = msg.states
            self.assertEqual(state.collision1_name, 'crawler::%s_shin::%s_shin_fixed_joint_lump__'
                             '%s_foot_collision_1' % (leg, leg, leg))
            self.assertEqual(state.collision2_name, 'ground_plane::link::collision')
            self.assertEqual(len(state.wrenches), len(state.contact_positions))
            total += state.total_wrench.force.z
        rospy.loginfo('feet carry %.2f N of %.2f N', total, MASS * G)
        self.assertLess(abs(total - MASS * G), 0.05 * MASS * G, total)   # feet carry it all
        # the knee's force-torque sensor: the joint holds the shin down against the ground
        # (standing still: joint force + contact force = the shin's and foot's weight)
        ft = got['/fl_knee/wrench'][-1]
        self.assertEqual(ft.header.frame_id, 'fl_shin')
        ground = got['/fl_foot/bumper'][-1].states[0].total_wrench.force.z
        self.assertLess(abs(ft.wrench.force.z + ground - 0.12 * G), 0.05 * ground,
                        (ft.wrench.force.z, ground))
        hips = got['/crawler/hips/joint_states'][-1]
        self.assertEqual(list(hips.name), [j for j in JOINTS if 'hip' in j])
        image = got['/crawler/camera/image_raw'][-1]
        self.assertEqual((image.width, image.height, image.encoding), (80, 60, 'rgb8'))
        # frames as upstream: the camera's tf::resolve(robotNamespace, frameName), the IMU's
        # frameName (default bodyName), p3d's frameName and bodyName
        self.assertEqual(image.header.frame_id, 'crawler/camera_link')
        self.assertEqual(got['/imu'][-1].header.frame_id, 'base_link')
        odom = got['/crawler/odom'][-1]
        self.assertEqual((odom.header.frame_id, odom.child_frame_id), ('world', 'base_link'))

    def test_3_gym_style_resets_leave_it_standing_and_calm(self):
        states = st.Recorder(NS + '/joint_states', JointState)
        odom = st.Recorder(NS + '/odom', Odometry)
        states.wait_connected()
        odom.wait_connected()
        reset = st.gazebo('reset_world')
        configure = st.gazebo('set_model_configuration', gsrv.SetModelConfiguration)
        set_state = st.gazebo('set_model_state', gsrv.SetModelState)
        for k, bend in enumerate((0.0, 0.3, -0.3)):
            st.gazebo('pause_physics')()
            reset()
            r = configure('crawler', 'robot_description', JOINTS, [bend] * len(JOINTS))
            self.assertTrue(r.success, r.status_message)
            ms = gmsg.ModelState(model_name='crawler')
            ms.pose.position.z, ms.pose.orientation.w = 0.24, 1.0
            r = set_state(ms)
            self.assertTrue(r.success, r.status_message)
            for pub in self.pubs.values():
                pub.publish(0.0)
            time.sleep(0.2)
            start = world().sim_time
            st.gazebo('unpause_physics')()
            st.wait_sim(0.7)
            st.gazebo('pause_physics')()
            paused = world().sim_time
            arrived(states, paused - 0.03)
            arrived(odom, paused - 0.05)
            later = [m for m in states.msgs if m.header.stamp.to_sec() >= start + 0.5]
            self.assertTrue(later, 'reset %d: no joint_states after 0.5 s' % k)
            fastest = max(abs(v) for m in later for v in m.velocity)
            self.assertLess(fastest, 5.0, 'reset %d: a joint at %.1f rad/s' % (k, fastest))
            pose = odom.last().pose.pose
            self.assertGreater(pose.position.z, 0.17, 'reset %d: not standing' % k)
            tilt = 2 * math.asin(min(1.0, math.hypot(pose.orientation.x, pose.orientation.y)))
            self.assertLess(tilt, 0.2, 'reset %d: tilted %.2f rad' % (k, tilt))
            rospy.loginfo('reset %d: fastest joint %.3f rad/s after 0.5 s, base z %.3f m', k,
                          fastest, pose.position.z)
        st.gazebo('unpause_physics')()

    def test_4_a_force_from_a_topic_lifts_it(self):
        lift = rospy.Publisher('/lift', Wrench, queue_size=1, latch=True)
        odom = st.Recorder(NS + '/odom', Odometry)
        odom.wait_connected()
        stepper = SimDriver(ns=NS, sync='joint_states')
        try:
            stepper.steps(40)
            before = odom.last().pose.pose.position.z
            lift.publish(Wrench(force=Vector3(0.0, 0.0, 3 * MASS * G)))  # 2 g net, upwards
            time.sleep(0.3)
            stepper.steps(200)                    # 0.2 s: 0.5 * 2 g * 0.04 = 0.39 m
            time.sleep(0.2)
            risen = odom.last().pose.pose.position.z - before
            lift.publish(Wrench())
            time.sleep(0.3)
        finally:
            odom.unregister()
            stepper.close()
        rospy.loginfo('lifted %.3f m in 0.2 s', risen)
        self.assertGreater(risen, 0.2)


if __name__ == '__main__':
    rostest.rosrun('my_gurdy_description', 'test_user_robot', UserRobot)
