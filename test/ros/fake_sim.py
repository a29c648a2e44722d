#!/usr/bin/env python3
"""Test node: the ROS controller manager over an in-memory robot (no physics engine).

Steps a FakeRobotHW built from ~urdf in lockstep with /clock (rosgraph_msgs/Clock), as the
simulator loop does: hw.read(); manager.update(time, period); hw.write().
Params: ~urdf (path), ~namespace (gurdy), ~step (0.001 s), ~real_time_factor (1.0).
"""
import time

import rospy
from rosgraph_msgs.msg import Clock

from my_gurdy_description.control.fake_hw import FakeRobotHW
from my_gurdy_description.control.ros_manager import RosControllerManager, sim_stamp
from my_gurdy_description.description.urdf_model import load_urdf

CHUNK = 10   # steps between two pacing sleeps


def main():
    rospy.init_node('fake_sim')
    step = rospy.get_param('~step', 0.001)
    rtf = rospy.get_param('~real_time_factor', 1.0)
    hw = FakeRobotHW.from_urdf(load_urdf(rospy.get_param('~urdf')), step)
    cm = RosControllerManager(rospy.get_param('~namespace', 'gurdy'), hw)
    clock = rospy.Publisher('/clock', Clock, queue_size=10)
    msg, k, start = Clock(), 0, time.monotonic()
    rospy.loginfo('fake_sim: stepping %d joints every %g s' % (len(hw.joints), step))
    while not rospy.is_shutdown():
        k += 1
        t = k * step
        msg.clock = sim_stamp(t)
        clock.publish(msg)
        hw.read()
        cm.update(t, step)
        hw.write()
        if k % CHUNK == 0:
            ahead = t / rtf - (time.monotonic() - start)
            if ahead > 0:
                time.sleep(ahead)
    cm.shutdown()


if __name__ == '__main__':
    main()
