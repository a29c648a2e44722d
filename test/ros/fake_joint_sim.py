#!/usr/bin/env python3
"""A stand-in robot for the joint mover's rostest (no physics): for each namespace in ~namespaces,
the joints named by the controllers under it move toward their last command at ~speed rad/s; the
joints in ~stuck/<ns without leading slash, slashes as _> never move. Publishes /clock (real time)
and <ns>/joint_states at 50 Hz sim time, positions starting at ~start rad; ~pause (std_msgs/Bool)
stops everything while true, as a paused simulation."""
import threading
import time

import rospy
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState
from std_msgs.msg import Bool, Float64

from my_gurdy_description.gait.joints import discover_controllers

STEP = 0.02


class FakeRobot:
    def __init__(self, ns, speed, stuck, start):
        self.ns, self.speed, self.stuck = ns, speed, set(stuck)
        joints = discover_controllers(rospy.get_param(ns), ns)
        self.pos = {j: start for j in joints}
        self.target = {}
        self.subs = [rospy.Subscriber('%s/%s/command' % (ns, c), Float64, self._cmd, j)
                     for j, c in joints.items()]
        self.pub = rospy.Publisher(ns + '/joint_states', JointState, queue_size=10)

    def _cmd(self, msg, joint):
        self.target[joint] = msg.data

    def step(self, stamp):
        for j, t in self.target.items():
            if j not in self.stuck:
                p = self.pos[j]
                self.pos[j] = p + max(-self.speed * STEP, min(self.speed * STEP, t - p))
        names = sorted(self.pos)
        msg = JointState(name=names, position=[self.pos[n] for n in names],
                         velocity=[0.0] * len(names), effort=[0.0] * len(names))
        msg.header.stamp = rospy.Time.from_sec(stamp)
        self.pub.publish(msg)


def main():
    rospy.init_node('fake_joint_sim')
    speed, start = rospy.get_param('~speed', 4.0), rospy.get_param('~start', 0.01)
    stuck = rospy.get_param('~stuck', {})
    robots = [FakeRobot(ns, speed, stuck.get(ns.strip('/').replace('/', '_'), []), start)
              for ns in rospy.get_param('~namespaces')]
    clock = rospy.Publisher('/clock', Clock, queue_size=10)
    paused = threading.Event()
    rospy.Subscriber('~pause', Bool, lambda msg: paused.set() if msg.data else paused.clear())
    t = 0.0
    while not rospy.is_shutdown():
        if paused.is_set():
            time.sleep(STEP)
            continue
        t += STEP
        clock.publish(Clock(rospy.Time.from_sec(t)))
        for robot in robots:
            robot.step(t)
        time.sleep(STEP)


if __name__ == '__main__':
    main()
