"""The ROS side of the behaviour controllers (attached by control/ros_manager.py on load).

Every behaviour controller (control/legged.py):
  pub <ns>/fall_state (std_msgs/String, latched): upright | tilted | on_side | upside_down, on
      every change (with fall_recovery)
  pub <ns>/recovering (std_msgs/Bool, latched): True while the recovery routine owns the legs
  its events (recovery steps, stops, hand-backs) as rosout info lines
WalkController, PolicyController: sub <ns>/cmd_vel (geometry_msgs/Twist); a non-finite command is ignored and one
  beyond the limits clamped, each with a warning at most every WARN_PERIOD s.
JumpController: pub <ns>/jump_phase (std_msgs/String, latched): 'jump <k> <phase>', then 'done'.
<ns> is the robot namespace (the controller manager's). Publishers are written synchronously from
the control loop (ros_util.sim_publisher), only on changes.
"""
import time as _time

import rospy
from geometry_msgs.msg import Twist
from std_msgs.msg import Bool, String

from ..ros_util import sim_publisher
from .cmd_vel import CLAMPED, IGNORED, CmdVelInput
from .jump_controller import JumpController
from .legged import LeggedController

WARN_PERIOD = 5.0        # s (wall) between two warnings about a bad cmd_vel


def _attach_legged(controller, io, root):
    controller.on_event = lambda text: rospy.loginfo('%s: %s', controller.name, text)
    if controller.fall is not None:
        state_pub = sim_publisher(root + '/fall_state', String, latch=True)
        recovering_pub = sim_publisher(root + '/recovering', Bool, latch=True)
        io.publishers += [state_pub, recovering_pub]
        last = [None, None]

        def on_fall_state(state, recovering):
            if state != last[0]:
                last[0] = state
                rospy.loginfo('%s: %s (tilt %.1f deg)', controller.name, state,
                              controller.fall.classifier.tilt)
                state_pub.publish(String(state))
            if recovering != last[1]:
                last[1] = recovering
                recovering_pub.publish(Bool(recovering))
        controller.on_fall_state = on_fall_state


def _attach_walk(controller, io, root):
    _attach_legged(controller, io, root)
    topic = root + '/cmd_vel'
    last_warn = {IGNORED: -WARN_PERIOD, CLAMPED: -WARN_PERIOD}

    def callback(msg):
        status = controller.set_command(msg.linear.x, msg.linear.y, msg.angular.z)
        if status in last_warn:
            now = _time.monotonic()
            if now - last_warn[status] >= WARN_PERIOD:
                last_warn[status] = now
                if status == IGNORED:
                    rospy.logwarn('%s: ignoring a non-finite command (linear %r %r, angular %r; '
                                  '%d ignored so far)', topic, msg.linear.x, msg.linear.y,
                                  msg.angular.z, controller.rejected_commands)
                else:
                    rospy.logwarn('%s: command beyond the limits, clamped to linear %.3f %.3f, '
                                  'angular %.3f', topic, *controller.command_received)
    io.subscribers.append(rospy.Subscriber(topic, Twist, callback, queue_size=1))


def _attach_jump(controller, io, root):
    _attach_legged(controller, io, root)
    pub = sim_publisher(root + '/jump_phase', String, latch=True)
    io.publishers.append(pub)
    controller.on_phase = lambda text: pub.publish(String(text))


ATTACH = ((CmdVelInput, _attach_walk), (JumpController, _attach_jump),
          (LeggedController, _attach_legged))
