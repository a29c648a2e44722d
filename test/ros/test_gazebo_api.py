#!/usr/bin/env python3
"""rostest: the gazebo_ros services and topics beyond the basic ones, as upstream answers them
(semantics, status texts), bad input refused with the world unchanged and running."""
import os
import subprocess
import time
import unittest

import rospy
import rostest
from controller_manager_msgs import srv as cm
from gazebo_msgs import msg as gmsg, srv as gsrv
from geometry_msgs.msg import Point, Wrench
from sensor_msgs.msg import JointState

import sim_testing as st

NAN = float('nan')
WORLDS = os.path.join(os.path.dirname(os.path.dirname(os.path.realpath(__file__))), 'fixtures',
                      'worlds')
MODELS = ['ground_plane', 'wall', 'box', 'cylinder', 'ball', 'gurdy']
HIP = 'head_upperlegM1_joint'


g = st.gazebo


def physics():
    return g('get_physics_properties', gsrv.GetPhysicsProperties)()


def set_physics(**changes):
    """set_physics_properties with what get_physics_properties returns, changed."""
    now = physics()
    req = gsrv.SetPhysicsPropertiesRequest(now.time_step, now.max_update_rate, now.gravity,
                                           now.ode_config)
    for key, value in changes.items():
        if key == 'gravity_z':
            req.gravity.z = value
        elif key == 'iters':
            req.ode_config.sor_pgs_iters = value
        else:
            setattr(req, key, value)
    return g('set_physics_properties', gsrv.SetPhysicsProperties)(req)


def models():
    return g('get_world_properties', gsrv.GetWorldProperties)().model_names


def put(model, z, x=0.0):
    state = gmsg.ModelState(model_name=model)
    state.pose.position.x, state.pose.position.z = x, z
    state.pose.orientation.w = 1.0
    assert g('set_model_state', gsrv.SetModelState)(state).success


def wrench(body, force=(0, 0, 0), frame='', duration=-1.0, point=(0, 0, 0)):
    w = Wrench()
    w.force.x, w.force.y, w.force.z = force
    return g('apply_body_wrench', gsrv.ApplyBodyWrench)(
        body, frame, Point(*point), w, rospy.Time(0), rospy.Duration.from_sec(duration))


def switch(start, stop):
    srv = st.service('/gurdy/controller_manager/switch_controller', cm.SwitchController)
    assert srv(start, stop, 2, False, 0.0).ok


class GazeboApi(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_gazebo_api')
        st.Recorder('/gurdy/joint_states', JointState).wait(5)

    def assertRunning(self):
        t0 = st.sim_now()
        st.wait_sim(0.05)
        self.assertGreater(st.sim_now(), t0)

    def test_01_the_world_file(self):
        self.assertEqual(models(), MODELS)
        ph = physics()
        self.assertEqual((ph.time_step, ph.max_update_rate, ph.gravity.z), (0.002, 0.0, -9.0))
        self.assertEqual((ph.ode_config.sor_pgs_iters, ph.ode_config.sor_pgs_w), (40, 1.3))
        self.assertEqual(ph.status_message, 'GetPhysicsProperties: got properties')
        wall = g('get_model_properties', gsrv.GetModelProperties)('wall')
        self.assertTrue(wall.is_static and wall.success)
        self.assertEqual(st.model_state('wall').pose.position.x, 2.0)
        self.assertAlmostEqual(st.model_state('box').pose.position.z, 0.1, delta=0.005)
        lamp = g('get_light_properties', gsrv.GetLightProperties)('lamp')
        self.assertEqual((lamp.success, lamp.attenuation_constant, lamp.diffuse.r),
                         (True, 0.5, 0.5))

    def test_02_model_joint_link_properties(self):
        props = g('get_model_properties', gsrv.GetModelProperties)('gurdy')
        self.assertEqual(props.status_message, 'GetModelProperties: got properties')
        self.assertIn('base_link', props.body_names)
        self.assertIn('base_link_collision', props.geom_names)
        self.assertEqual(sorted(props.joint_names), sorted(st.JOINTS))
        self.assertFalse(props.is_static)
        self.assertEqual(g('get_model_properties', gsrv.GetModelProperties)('nope').status_message,
                         'GetModelProperties: model does not exist')
        joints = g('get_joint_properties', gsrv.GetJointProperties)
        for name in (HIP, 'gurdy::' + HIP):
            j = joints(name)
            self.assertEqual((j.success, j.type, j.status_message),
                             (True, j.REVOLUTE, 'GetJointProperties: got properties'))
            self.assertEqual(len(j.position), 1)
        for name in ('nope', 'base_head_joint', 'box::' + HIP):    # fixed joints merge away
            self.assertEqual(joints(name).status_message, 'GetJointProperties: joint not found')
        links = g('get_link_properties', gsrv.GetLinkProperties)
        box = links('box::link')
        self.assertEqual((box.mass, box.ixx, box.gravity_mode), (2.0, 0.0167, True))
        self.assertEqual(links('gurdy').status_message, 'GetLinkProperties: link not found, did '
                         'you forget to scope the link by model name?')

    def test_03_link_state_matches_model_state_for_base_link(self):
        g('pause_physics')()
        try:
            model = st.model_state('gurdy')
            for name in ('gurdy::base_link', 'base_link'):
                link = g('get_link_state', gsrv.GetLinkState)(name, '')
                self.assertEqual(link.status_message, 'GetLinkState: got state')
                self.assertEqual(link.link_state.pose, model.pose)
                self.assertEqual(link.link_state.twist, model.twist)
                self.assertEqual(link.link_state.link_name, name)
            own = g('get_link_state', gsrv.GetLinkState)('gurdy::base_link', 'gurdy').link_state
            self.assertAlmostEqual(own.pose.position.z, 0.0, places=9)
            self.assertAlmostEqual(own.pose.orientation.w, 1.0, places=9)
            foot = g('get_link_state', gsrv.GetLinkState)('gurdy::footM1_link', 'world')
            self.assertLess(foot.link_state.pose.position.z, model.pose.position.z)
        finally:
            g('unpause_physics')()
        bad = g('get_link_state', gsrv.GetLinkState)
        self.assertEqual(bad('gurdy', '').status_message, 'GetLinkState: link not found, did you '
                         'forget to scope the link by model name?')
        self.assertEqual(bad('gurdy::base_link', 'nowhere').status_message,
                         'GetLinkState: reference reference_frame not found, did you forget to '
                         'scope the link by model name?')

    def test_04_one_newton_for_a_tenth_of_a_second_on_base_link(self):
        """F t / m: 1 N up for 0.1 s on Gurdy (0.1 kg) in zero gravity: +1 m/s."""
        g('pause_physics')()
        self.assertTrue(set_physics(gravity_z=0.0).success)
        try:
            put('gurdy', 1.0)
            before = st.model_state('gurdy').twist.linear.z
            resp = wrench('gurdy::base_link', (0, 0, 1.0), duration=0.1)
            self.assertEqual((resp.success, resp.status_message), (True, ''))
            g('unpause_physics')()
            st.wait_sim(0.3)
            g('pause_physics')()
            dv = st.model_state('gurdy').twist.linear.z - before
            self.assertAlmostEqual(dv, 1.0 * 0.1 / 0.1, delta=0.02)
            # negative duration: until cleared (0.2 N: +2 m/s per s)
            v0 = st.model_state('gurdy').twist.linear.z
            self.assertTrue(wrench('gurdy::base_link', (0, 0, 0.2)).success)
            g('unpause_physics')()
            st.wait_sim(0.1)
            g('clear_body_wrenches', gsrv.BodyRequest)('gurdy::base_link')
            g('pause_physics')()
            v1 = st.model_state('gurdy').twist.linear.z
            self.assertGreater(v1 - v0, 0.15)
            g('unpause_physics')()
            st.wait_sim(0.1)
            self.assertAlmostEqual(st.model_state('gurdy').twist.linear.z, v1, delta=0.01)
        finally:
            set_physics(gravity_z=-9.0)
            g('unpause_physics')()
            put('gurdy', 0.14)

    def test_05_bad_wrenches_change_nothing(self):
        self.assertEqual(wrench('gurdy::nolink', (1, 0, 0)).status_message,
                         'ApplyBodyWrench: body does not exist')
        self.assertEqual(wrench('gurdy::base_link', (1, 0, 0), frame='nowhere').status_message,
                         'ApplyBodyWrench: reference_frame not found')
        bad = wrench('gurdy::base_link', (NAN, 0, 0))
        self.assertFalse(bad.success)
        self.assertEqual(len(bad.status_message.splitlines()), 1)
        self.assertFalse(wrench('box::link', (1, 0, 0), point=(0, float('inf'), 0)).success)
        self.assertEqual(models(), MODELS)
        self.assertRunning()

    def test_06_joint_effort_moves_a_joint_whose_controller_is_stopped(self):
        name = HIP + '_position_controller'
        switch([], [name])
        try:
            start, _ = st.joint_positions()
            effort = g('apply_joint_effort', gsrv.ApplyJointEffort)
            resp = effort(HIP, -0.5, rospy.Time(0), rospy.Duration(0.2))
            self.assertEqual((resp.success, resp.status_message),
                             (True, 'ApplyJointEffort: effort set'))
            st.wait_sim(0.3)
            end, _ = st.joint_positions()
            self.assertLess(end[HIP] - start[HIP], -0.2)
            self.assertEqual(effort('nope', 1.0, rospy.Time(0), rospy.Duration(1)).status_message,
                             'ApplyJointEffort: joint not found')
            self.assertFalse(effort(HIP, NAN, rospy.Time(0), rospy.Duration(1)).success)
            g('clear_joint_forces', gsrv.JointRequest)(HIP)
        finally:
            switch([name], [])

    def test_07_set_physics_properties_changes_step_and_real_time_factor(self):
        self.assertEqual(set_physics(time_step=0.001, max_update_rate=500.0).status_message,
                         'physics engine updated')          # 1 ms steps, 0.5 x real time
        try:
            ph = physics()
            self.assertEqual((ph.time_step, ph.max_update_rate), (0.001, 500.0))
            sim0, wall0 = st.sim_now(), time.time()
            time.sleep(2.0)
            ratio = (st.sim_now() - sim0) / (time.time() - wall0)
            self.assertLess(ratio, 0.56)                    # paced: never faster than asked
            self.assertGreater(ratio, 0.25)                 # (a loaded machine lags)
            js = st.Recorder('/gurdy/joint_states', JointState)
            msgs = js.wait(6)
            js.unregister()
            stamps = [m.header.stamp.to_nsec() for m in msgs]
            self.assertEqual({b - a for a, b in zip(stamps, stamps[1:])}, {20000000})  # 50 Hz
        finally:
            set_physics(time_step=0.002, max_update_rate=0.0)
        self.assertEqual(physics().time_step, 0.002)

    def test_08_bad_physics_is_refused_and_changes_nothing(self):
        before = physics()
        for change in ({'time_step': 0.0}, {'time_step': NAN}, {'gravity_z': float('inf')},
                       {'max_update_rate': -1.0}, {'iters': 0}):
            resp = set_physics(**change)
            self.assertFalse(resp.success, change)
            self.assertEqual(len(resp.status_message.splitlines()), 1)
        after = physics()
        self.assertEqual((after.time_step, after.max_update_rate, after.gravity, after.ode_config),
                         (before.time_step, before.max_update_rate, before.gravity,
                          before.ode_config))
        self.assertRunning()

    def test_09_set_link_state(self):
        set_link = g('set_link_state', gsrv.SetLinkState)
        state = gmsg.LinkState(link_name='ball::link')
        state.pose.position.x, state.pose.position.y, state.pose.position.z = 0.5, -1.0, 1.0
        state.pose.orientation.w = 1.0
        self.assertEqual(set_link(state).status_message, 'SetLinkState: success')
        self.assertAlmostEqual(st.model_state('ball').pose.position.x, 0.5, delta=1e-6)
        state.reference_frame = 'gurdy'              # a model, not a link: upstream fails
        self.assertEqual(set_link(state).status_message, 'SetLinkState: failed')
        state.reference_frame, state.link_name = '', 'ball::nolink'
        self.assertEqual(set_link(state).status_message, 'SetLinkState: link does not exist')
        state.link_name, state.pose.position.z = 'ball::link', NAN
        self.assertFalse(set_link(state).success)
        state.pose.position.z = 1e9                  # beyond the simulator's bounds
        resp = set_link(state)
        self.assertEqual((resp.success, len(resp.status_message.splitlines())), (False, 1))
        self.assertAlmostEqual(st.model_state('ball').pose.position.x, 0.5, delta=0.1)
        self.assertEqual(models(), MODELS)

    def test_10_topics(self):
        rec = st.Recorder('/gazebo/link_states', gmsg.LinkStates)
        msg = rec.wait(1)[-1]
        rec.unregister()
        self.assertIn('gurdy::base_link', msg.name)
        self.assertIn('box::link', msg.name)
        self.assertIn('ground_plane::link', msg.name)
        pub = rospy.Publisher('/gazebo/set_model_state', gmsg.ModelState, queue_size=10)
        state = gmsg.ModelState(model_name='cylinder')
        state.pose.position.x, state.pose.position.y, state.pose.position.z = -3.0, 3.0, 0.2
        state.pose.orientation.w = 1.0
        deadline = time.time() + st.WALL_TIMEOUT
        while abs(st.model_state('cylinder').pose.position.x + 3.0) > 0.05:
            self.assertLess(time.time(), deadline, 'set_model_state topic had no effect')
            pub.publish(state)
            time.sleep(0.2)
        link_pub = rospy.Publisher('/gazebo/set_link_state', gmsg.LinkState, queue_size=10)
        link = gmsg.LinkState(link_name='ball::link')
        link.pose.position.x, link.pose.position.y, link.pose.position.z = 3.0, 3.0, 0.2
        link.pose.orientation.w = 1.0
        while abs(st.model_state('ball').pose.position.x - 3.0) > 0.05:
            self.assertLess(time.time(), deadline, 'set_link_state topic had no effect')
            link_pub.publish(link)
            time.sleep(0.2)

    def test_11_spawn_sdf_model(self):
        spawn = g('spawn_sdf_model', gsrv.SpawnModel)
        with open(os.path.join(WORLDS, 'box.sdf')) as f:
            box = f.read()
        pose = st.model_state('wall').pose
        pose.position.x = pose.position.y = pose.position.z = 0.0
        pose.position.y = 1.5
        g('pause_physics')()
        resp = spawn('box2', box, '', pose, 'wall')          # 1.5 m beside the wall's frame
        s = st.model_state('box2').pose.position
        g('unpause_physics')()
        self.assertEqual((resp.success, resp.status_message),
                         (True, 'SpawnModel: Successfully spawned entity'))
        self.assertAlmostEqual(s.x, 2.0, delta=1e-9)
        self.assertAlmostEqual(s.y, 1.5, delta=1e-9)
        self.assertAlmostEqual(s.z, 0.55, delta=1e-9)       # the wall's 0.5 + the file's 0.05
        self.assertEqual(spawn('box2', box, '', pose, '').status_message,
                         'SpawnModel: Failure - entity already exists.')
        self.assertEqual(spawn('b3', '<sdf><model', '', pose, '').status_message,
                         'GazeboRosApiPlugin SpawnModel Failure: input model_xml not SDF or URDF, '
                         'or cannot be converted to Gazebo compatible format.')
        self.assertEqual(spawn('b3', box, '', pose, 'nowhere').status_message,
                         'SpawnModel: reference reference_frame not found, did you forget to '
                         'scope the link by model name?')
        mesh = box.replace('<box><size>0.1 0.1 0.1</size></box>', '<mesh><uri>x.dae</uri></mesh>')
        resp = spawn('b3', mesh, '', pose, '')
        self.assertFalse(resp.success)
        self.assertIn('<mesh> geometry is not supported', resp.status_message)
        self.assertEqual(models(), MODELS + ['box2'])
        self.assertTrue(g('delete_model', gsrv.DeleteModel)('box2').success)
        self.assertRunning()

    def test_12_lights(self):
        setl = g('set_light_properties', gsrv.SetLightProperties)
        req = gsrv.SetLightPropertiesRequest(light_name='lamp')
        req.diffuse.r, req.attenuation_constant = 0.25, 0.75
        self.assertTrue(setl(req).success)
        lamp = g('get_light_properties', gsrv.GetLightProperties)('lamp')
        self.assertEqual((lamp.diffuse.r, lamp.attenuation_constant), (0.25, 0.75))
        req.light_name = 'nope'
        self.assertEqual(setl(req).status_message, 'setLightProperties: Requested light nope not '
                         'found!')
        delete = g('delete_light', gsrv.DeleteLight)
        self.assertEqual(delete('sun').status_message,
                         'DeleteLight: Requested light sun not found!')     # not in this world
        self.assertEqual(delete('lamp').status_message, 'DeleteLight: lamp successfully deleted')

    def test_13_link_and_joint_settings(self):
        setp = g('set_link_properties', gsrv.SetLinkProperties)
        now = g('get_link_properties', gsrv.GetLinkProperties)('box::link')
        req = gsrv.SetLinkPropertiesRequest('box::link', now.com, True, 4.0, now.ixx, 0.0, 0.0,
                                            now.iyy, 0.0, now.izz)
        self.assertEqual(setp(req).status_message, 'SetLinkProperties: properties set')
        self.assertEqual(g('get_link_properties', gsrv.GetLinkProperties)('box::link').mass, 4.0)
        req.ixy = 0.01
        self.assertFalse(setp(req).success)
        req.ixy, req.link_name = 0.0, 'wall::link'
        self.assertFalse(setp(req).success)                 # static
        joint = g('set_joint_properties', gsrv.SetJointProperties)
        req = gsrv.SetJointPropertiesRequest(HIP, gmsg.ODEJointProperties(damping=[0.01]))
        self.assertEqual(joint(req).status_message, 'SetJointProperties: properties set')
        req.joint_name = 'nope'
        self.assertEqual(joint(req).status_message, 'SetJointProperties: joint not found')

    def test_14_world_files_that_cannot_load_are_refused_in_one_line(self):
        # (what each bad world file says is unit-tested: test_sim_sdf.py)
        out = subprocess.run(['rosrun', 'gazebo_ros', 'gzserver',
                              os.path.join(WORLDS, 'bad_actor.world'), '__name:=refused',
                              '__ns:=/refused'], capture_output=True, text=True, timeout=120)
        self.assertEqual(out.returncode, 1, out.stdout + out.stderr)
        fatal = [line for line in (out.stdout + out.stderr).splitlines() if 'FATAL' in line]
        self.assertEqual(len(fatal), 1, out.stdout + out.stderr)
        self.assertIn("cannot load world '%s'" % os.path.join(WORLDS, 'bad_actor.world'), fatal[0])
        self.assertIn('<actor> is not supported by this simulator', fatal[0])
        self.assertEqual(models(), MODELS)
        self.assertRunning()


if __name__ == '__main__':
    rostest.rosrun('my_gurdy_description', 'gazebo_api', GazeboApi)
