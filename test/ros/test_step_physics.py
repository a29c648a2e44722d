#!/usr/bin/env python3
"""/gazebo/step_physics: while paused, N steps advance the sim time by exactly N x 1 ms (reply,
/clock, joint_states) with the controllers running; refused while running and for N <= 0 with a
clear status_message, the world left as it was. A long request holds nothing: every other
service answers within 0.1 s wall while a 1 000 000-step request runs, a second request queues,
and pause_physics cancels both (each replies with the steps it took)."""
import threading
import time
import unittest

import rospy
import rostest
from gazebo_msgs.srv import (GetLinkState, GetModelProperties, GetModelState,
                             GetPhysicsProperties, GetWorldProperties)
from gurdy_msgs.srv import StepPhysics
from sensor_msgs.msg import JointState
from std_srvs.srv import Empty

import sim_testing as st


class StepPhysicsSim(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('step_physics_check')
        st.joint_positions()                            # spawned, controllers running
        cls.step = st.gazebo('step_physics', StepPhysics)
        cls.world = st.gazebo('get_world_properties', GetWorldProperties)

    def sim_ns(self):
        return int(round(self.world().sim_time * 1e9))

    def test_steps_while_paused(self):
        st.gazebo('pause_physics')()
        try:
            t0 = self.sim_ns()
            time.sleep(0.2)
            self.assertEqual(self.sim_ns(), t0, 'paused: time stands still')
            states = st.Recorder('/gurdy/joint_states', JointState)
            states.wait_connected()
            reply = self.step(250)
            self.assertTrue(reply.success, reply.status_message)
            self.assertEqual(reply.steps_done, 250)
            self.assertEqual(reply.sim_time.to_nsec(), t0 + 250 * 1000000)
            self.assertEqual(self.sim_ns(), t0 + 250 * 1000000)
            time.sleep(0.3)
            self.assertEqual(rospy.get_rostime().to_nsec(), t0 + 250 * 1000000, '/clock')
            stamps = [m.header.stamp.to_nsec() for m in states.msgs]
            self.assertGreaterEqual(len(stamps), 12)            # 50 Hz over 0.25 s
            self.assertLessEqual(stamps[-1], t0 + 250 * 1000000)
            for n in (1, 7):
                before = self.sim_ns()
                self.assertEqual(self.step(n).sim_time.to_nsec(), before + n * 1000000)
            for bad in (0, -3):
                before = self.sim_ns()
                reply = self.step(bad)
                self.assertFalse(reply.success)
                self.assertEqual(reply.status_message,
                                 'StepPhysics: steps must be > 0, got %d' % bad)
                self.assertEqual(reply.steps_done, 0)
                self.assertEqual(self.sim_ns(), before)
        finally:
            st.gazebo('unpause_physics')()

    def test_a_long_request_holds_no_service(self):
        st.gazebo('pause_physics')()
        try:
            t0 = self.sim_ns()
            replies = {}

            def request(key, steps):
                replies[key] = st.gazebo('step_physics', StepPhysics)(steps)
            threads = [threading.Thread(target=request, args=('long', 1000000))]
            threads[0].start()
            while self.sim_ns() == t0:               # the long request has started
                time.sleep(0.01)
            threads.append(threading.Thread(target=request, args=('queued', 5)))
            threads[1].start()
            time.sleep(0.2)
            calls = [('get_world_properties', GetWorldProperties, ()),
                     ('get_model_state', GetModelState, ('gurdy', 'world')),
                     ('get_model_properties', GetModelProperties, ('gurdy',)),
                     ('get_link_state', GetLinkState, ('gurdy::head_link', 'world')),
                     ('get_physics_properties', GetPhysicsProperties, ())]
            # persistent connections: the time is the server's answer, not a master lookup; the
            # best of three calls, so a busy machine's scheduling is not counted (a service held
            # by the stepping would take the whole request, ~100 s, every time)
            proxies = [(name, rospy.ServiceProxy('/gazebo/' + name, srv, persistent=True), args)
                       for name, srv, args in calls]
            pause = rospy.ServiceProxy('/gazebo/pause_physics', Empty, persistent=True)
            times = {}
            for name, proxy, args in proxies * 3:
                start = time.perf_counter()
                proxy(*args)
                times[name] = min(times.get(name, 1e9), time.perf_counter() - start)
            self.assertNotIn('long', replies, 'the long request is still running')
            start = time.perf_counter()
            pause()
            cancelled = time.perf_counter() - start
            for t in threads:
                t.join(5.0)
            for proxy in [p for _, p, _ in proxies] + [pause]:
                proxy.close()
            slow = {name: round(t, 3) for name, t in times.items() if t >= 0.1}
            self.assertEqual(slow, {}, 'services slower than 0.1 s wall: %s' % slow)
            self.assertLess(cancelled, 1.0, 'pause_physics answered in %.3f s' % cancelled)
            long, queued = replies['long'], replies['queued']
            self.assertFalse(long.success)
            self.assertTrue(0 < long.steps_done < 1000000, long.steps_done)
            self.assertEqual(long.status_message, 'StepPhysics: %d of 1000000 steps done: '
                             'cancelled by pause_physics' % long.steps_done)
            self.assertEqual(long.sim_time.to_nsec(), t0 + long.steps_done * 1000000)
            self.assertEqual((queued.success, queued.steps_done), (False, 0))
            self.assertEqual(self.sim_ns(), t0 + long.steps_done * 1000000, 'stepping stopped')
        finally:
            st.gazebo('unpause_physics')()

    def test_refused_while_running(self):
        st.gazebo('unpause_physics')()
        reply = self.step(10)
        self.assertFalse(reply.success)
        self.assertEqual(reply.steps_done, 0)
        self.assertEqual(reply.status_message, 'StepPhysics: the simulation is running: pause it '
                         'first (/gazebo/pause_physics)')


if __name__ == '__main__':
    rostest.rosrun('my_gurdy_description', 'step_physics', StepPhysicsSim)
