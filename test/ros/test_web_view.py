#!/usr/bin/env python3
"""The browser view (spawn_gurdy.launch web:=true) in headless Chromium: it serves only its page
and the package's meshes on loopback, shows the robot live, its buttons drive the world through
the /gazebo services, every model of the world is shown, the joint plot fills; frame rate and
latency behind the sim are printed."""
import http.client
import json
import os
import time
import unittest
from urllib.parse import urlsplit

import numpy as np
import rospy
import rostest
from gazebo_msgs import srv as gsrv
from geometry_msgs.msg import Pose
from sensor_msgs.msg import JointState

import sim_testing as st
from my_gurdy_description.tools.image_check import load_rgb
from my_gurdy_description.web.browser import Browser

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
LEG_TARGETS = {'head_upperlegM%d_joint' % n: -0.8 for n in (1, 2, 3)}
BOX_URDF = ('<robot name="crate"><link name="crate_link"><inertial><mass value="1"/>'
            '<inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>'
            '<visual><geometry><box size="0.1 0.1 0.1"/></geometry></visual>'
            '<collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link></robot>')


def sim_time():
    return st.gazebo('get_world_properties', gsrv.GetWorldProperties)().sim_time


def mask_of_models(shot, background):
    """Pixels where the scene with the models differs from the scene without them."""
    return np.abs(shot.astype(np.int16) - background.astype(np.int16)).max(axis=2) > 30


class WebView(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_web_view')
        st.Recorder('/gurdy/joint_states', JointState).wait(5)
        deadline = time.time() + st.WALL_TIMEOUT
        while not rospy.has_param('/gazebo/web_url'):
            assert time.time() < deadline, '/gazebo/web_url never set'
            time.sleep(0.1)
        cls.url = rospy.get_param('/gazebo/web_url')
        cls.host, cls.port = urlsplit(cls.url).hostname, urlsplit(cls.url).port
        cls.browser = Browser()
        cls.chromium = cls.browser.open(cls.url, width=960, height=720)
        cls.browser.wait('window.gurdyView && gurdyView.ready', timeout=60)
        cls.out = os.path.join(ROOT, 'build', 'artifacts')
        os.makedirs(cls.out, exist_ok=True)

    @classmethod
    def tearDownClass(cls):
        cls.browser.close()

    def setUp(self):
        st.gazebo('unpause_physics')()      # whatever a test before left

    # ---- HTTP ---------------------------------------------------------------------------------
    def request(self, path, method='GET', body=None, headers=None):
        conn = http.client.HTTPConnection(self.host, self.port, timeout=10)
        try:
            conn.putrequest(method, path, skip_host=True, skip_accept_encoding=True)  # path as is
            headers = dict({'Host': '%s:%d' % (self.host, self.port)}, **(headers or {}))
            for k, v in headers.items():
                conn.putheader(k, v)
            if body is not None:
                conn.putheader('Content-Length', str(len(body)))
            conn.endheaders(body)
            reply = conn.getresponse()
            return reply.status, reply.getheader('Content-Type'), reply.read()
        finally:
            conn.close()

    def test_1_serves_the_page_and_the_meshes_on_loopback_only(self):
        self.assertEqual(self.host, '127.0.0.1')
        status, ctype, body = self.request('/')
        self.assertEqual((status, ctype.split(';')[0]), (200, 'text/html'))
        self.assertIn(b'/view.js', body)
        self.assertEqual(self.request('/view.js')[0], 200)
        scene = json.loads(self.request('/api/scene')[2])
        urls = sorted({part.split('"')[0] for m in scene['models']
                       for part in m['urdf'].split('filename="')[1:]})
        self.assertEqual(len(urls), 3, urls)
        for url in urls:
            status, _, body = self.request(url)
            with open(os.path.join(ROOT, url.lstrip('/')), 'rb') as f:
                self.assertEqual((status, body), (200, f.read()), url)
        # the listening socket is on 127.0.0.1, not on every address
        with open('/proc/net/tcp') as f:
            listening = [line.split()[1] for line in f.readlines()[1:] if line.split()[3] == '0A']
        self.assertIn('0100007F:%04X' % self.port, listening)

    def test_1_serves_nothing_outside_its_files(self):
        for path in ('/package.xml', '/../package.xml', '/models/../package.xml',
                     '/models/%2e%2e/package.xml', '/models/gurdy/meshes/../../../package.xml',
                     '/models/gurdy/meshes/%2E%2E%2F%2E%2E%2F%2E%2E%2Fpackage.xml',
                     '/models/..%2f..%2furdf/gurdy.urdf', '/urdf/gurdy.urdf', '/web/package.json',
                     '/web/index.html', '/src/my_gurdy_description/web/view.py', '/etc/passwd',
                     '/models//etc/passwd', '/build/.web/node_modules/three/package.json',
                     '/node_modules/three/package.json', '/view.js/../package.xml',
                     '/models/gurdy/meshes/gurdy_head_v2.dae%00'):
            self.assertEqual(self.request(path)[0], 404, path)
        self.assertEqual(self.request('/', headers={'Host': 'rebound.example:%d' % self.port})[0], 403)

    def test_1_bad_control_requests_are_refused_with_a_reason(self):
        json_header = {'Content-Type': 'application/json'}
        status, _, body = self.request('/api/control', 'POST', b'{"action": "fly"}', json_header)
        self.assertEqual(status, 400)
        self.assertIn('action must be one of play, pause, reset, step', json.loads(body)['message'])
        status, _, body = self.request('/api/control', 'POST', b'{"action": "step", "steps": 0}',
                                       json_header)
        self.assertEqual(status, 400)
        self.assertEqual(self.request('/api/control', 'POST', b'{"action": "pause"}',
                                      {'Content-Type': 'text/plain'})[0], 415)
        self.assertEqual(self.request('/api/control', 'POST', b'x' * 5000, json_header)[0], 413)
        self.assertEqual(self.request('/api/control', 'PUT', b'{}', json_header)[0], 501)
        t0 = sim_time()
        time.sleep(0.2)
        self.assertGreater(sim_time(), t0)         # still running

    # ---- the page ---------------------------------------------------------------------------
    def wait_frame(self):
        """Until the page has drawn a frame from the newest state."""
        n = self.browser.eval('gurdyView.frames')
        self.browser.wait('gurdyView.frames > %d' % (n + 1))

    def wait_shown(self, t):
        """Until the page shows the state of sim time t."""
        self.browser.wait('Math.abs(gurdyView.simTime - %r) < 1e-6' % t)

    def shot(self, name):
        path = os.path.join(self.out, name)
        self.wait_frame()
        self.browser.screenshot(path)
        box = self.browser.eval('(() => { const r = document.querySelector("#scene canvas")'
                                '.getBoundingClientRect(); return [r.left, r.top, r.right, r.bottom]; })()')
        x0, y0, x1, y1 = (int(round(v)) for v in box)
        return load_rgb(path)[y0:y1, x0:x1]

    def press(self, button, until):
        self.browser.click('#' + button)
        return self.browser.wait(until, timeout=30)

    def test_2_shows_the_robot_and_that_it_moved_after_a_command(self):
        b = self.browser
        self.assertEqual(b.eval('gurdyView.models'), ['ground_plane', 'gurdy'])   # as Gazebo lists them
        self.assertEqual(b.eval('gurdyView.meshErrors()'), [])
        self.press('pause', 'gurdyView.paused === true')
        t0 = sim_time()
        time.sleep(0.3)
        self.assertEqual(sim_time(), t0, 'the pause button did not pause the world')
        self.wait_shown(t0)
        before = self.shot('web_view_before.png')
        b.eval('gurdyView.setModelsVisible(false)')
        background = self.shot('web_view_background.png')
        b.eval('gurdyView.setModelsVisible(true)')

        pubs = st.command_publishers(LEG_TARGETS)
        for joint, value in LEG_TARGETS.items():
            pubs[joint].publish(value)
        time.sleep(0.3)
        if b.eval('gurdyView.stepAvailable'):
            b.eval('document.getElementById("steps").value = "1000"')
            self.press('step', 'gurdyView.simTime >= %r' % (t0 + 0.9995))
        else:   # run one second of sim time (a few ms more: the test's own reaction)
            st.gazebo('unpause_physics')()
            while sim_time() < t0 + 1.0:
                time.sleep(0.001)
            st.gazebo('pause_physics')()
        t1 = sim_time()
        self.wait_shown(t1)
        after = self.shot('web_view_after.png')

        robot_before, robot_after = mask_of_models(before, background), mask_of_models(after, background)
        share_before, share_after = robot_before.mean(), robot_after.mean()
        overlap = (robot_before & robot_after).sum() / max(1, (robot_before | robot_after).sum())
        print('web view: screenshots at sim %.3f s and %.3f s: robot covers %.1f %% and %.1f %% '
              'of the view, overlap %.2f' % (t0, t1, 100 * share_before, 100 * share_after, overlap))
        self.assertGreaterEqual(t1 - t0, 0.999)
        self.assertGreater(share_before, 0.01, 'no robot in the first screenshot')
        self.assertGreater(share_after, 0.01, 'no robot in the second screenshot')
        self.assertLess(overlap, 0.9, 'the robot did not move between the screenshots')
        self.press('play', 'gurdyView.paused === false')
        t2 = sim_time()
        time.sleep(0.3)
        self.assertGreater(sim_time(), t2, 'the play button did not unpause the world')

    def test_3_reset_button_resets_the_simulation(self):
        st.wait_sim(0.5)
        before = sim_time()
        self.assertGreater(before, 0.5)
        self.press('reset', 'gurdyView.simTime !== null && gurdyView.simTime < %r' % (before - 0.3))
        self.assertLess(sim_time(), before - 0.3)

    def test_4_every_model_of_the_world_is_shown(self):
        b = self.browser
        pose = Pose()
        pose.position.x, pose.position.y, pose.position.z = 0.2, 0.1, 0.05
        pose.orientation.w = 1.0
        spawn = st.gazebo('spawn_urdf_model', gsrv.SpawnModel)
        self.assertTrue(spawn('crate', BOX_URDF, '', pose, 'world').success)
        b.wait('gurdyView.models.join() === "ground_plane,gurdy,crate" && gurdyView.ready')
        crate = b.eval('(() => { const m = gurdyView.view.models.get("crate").robot; '
                       'return [m.position.x, m.position.y]; })()')
        self.assertAlmostEqual(crate[0], 0.2, places=2)
        self.assertAlmostEqual(crate[1], 0.1, places=2)
        self.assertTrue(st.gazebo('delete_model', gsrv.DeleteModel)('crate').success)
        b.wait('gurdyView.models.join() === "ground_plane,gurdy"')

    def test_5_joint_plot_is_live(self):
        b = self.browser
        self.assertEqual(sorted(b.eval('gurdyView.plotJoints()')), sorted(st.JOINTS))
        n = b.eval('gurdyView.plotPoints()')
        st.wait_sim(0.5)
        b.wait('gurdyView.plotPoints() > %d' % n)

    def test_6_frame_rate_and_latency(self):
        b = self.browser
        b.eval('gurdyView.resetStats()')
        time.sleep(3.0)
        stats = b.eval('gurdyView.stats()')
        lat = stats['latency_ms']
        print('web view (chromium %s, headless, software GL): %.1f fps, %.0f states/s, behind the '
              'sim: mean %.0f ms, p95 %.0f ms, max %.0f ms (goal >= 30 fps, <= 100 ms)'
              % (self.chromium, stats['fps'], stats['states_per_s'], lat['mean'], lat['p95'], lat['max']))
        self.assertGreater(stats['frames'], 0)
        self.assertLess(lat['p50'], 1000.0, 'the page is not live')
        self.assertEqual(b.errors(), [])


if __name__ == '__main__':
    rostest.rosrun('my_gurdy_description', 'test_web_view', WebView)
