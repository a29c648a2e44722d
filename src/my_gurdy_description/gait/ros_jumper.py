"""The gurdy_jumper node: gait/jump.py's jump sequence through the position controllers.

    rosrun my_gurdy_description gurdy_jumper [_namespace:=/gurdy] [_config:=jump.yaml]
                                             [_jumps:=0] [_rate:=500] [_group:=legs_controller]

Waits for <ns>/joint_states (the controllers are up), then runs the phases of config/gait/jump.yaml
(crouch, extend, tuck, land, rest) `~jumps` times (0: until shut down), sending each phase's targets
when the phase starts (checked at ~rate Hz sim time): with `~group` (an
effort_controllers/JointGroupPositionController under <ns>) as ONE std_msgs/Float64MultiArray on
<ns>/<group>/command, so all six targets change in the same control step (six separate messages
arrive a few ms apart, and that asymmetry tips the jump over); without it on
<ns>/<joint>_position_controller/command (std_msgs/Float64). Also the phase as <ns>/jump_phase (std_msgs/String, latched: 'jump <k> <phase>',
then 'done'). Needs the jump model (xacro jump:=true) and gains: launch/gurdy_jump.launch.
"""
import rospy
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64, Float64MultiArray, String

from my_gurdy_description.errors import GurdyError
from my_gurdy_description.gait.jump import JUMP_YAML, JumpSequence, load_jump_config


class Jumper:
    """The node's state: see the module docstring for the ROS API."""

    def __init__(self, namespace='/gurdy', config=None, jumps=0, group=''):
        self.config = config or load_jump_config()
        self.sequence = JumpSequence(self.config)
        self.jumps = jumps
        ns = '/' + namespace.strip('/')
        self.group_joints = None
        if group:
            joints = rospy.get_param('%s/%s/joints' % (ns, group), None)
            if not isinstance(joints, list) or set(joints) != set(self.config.joints()):
                raise GurdyError('%s/%s/joints must list the jump joints %s, got %r'
                                 % (ns, group, sorted(self.config.joints()), joints))
            self.group_joints = joints
            self.pubs = {group: rospy.Publisher('%s/%s/command' % (ns, group), Float64MultiArray,
                                                queue_size=1)}
        else:
            self.pubs = {j: rospy.Publisher('%s/%s_position_controller/command' % (ns, j),
                                            Float64, queue_size=1) for j in self.config.joints()}
        self.phase_pub = rospy.Publisher(ns + '/jump_phase', String, queue_size=10, latch=True)
        self.joint_states = ns + '/joint_states'
        self.start = None
        self.current = None
        self.finished = False

    def wait_ready(self, timeout=None):
        rospy.wait_for_message(self.joint_states, JointState, timeout=timeout)
        while self.pubs and min(p.get_num_connections() for p in self.pubs.values()) == 0:
            rospy.sleep(0.05)

    def tick(self, _event=None):
        if self.finished:
            return
        now = rospy.get_time()
        if self.start is None:
            self.start = now
        index, phase, targets = self.sequence.at(now - self.start)
        if self.jumps and index >= self.jumps:
            self.finished = True
            self.phase_pub.publish(String('done'))
            rospy.loginfo('gurdy_jumper: %d jumps done', self.jumps)
            return
        if (index, phase) == self.current:
            return
        self.current = (index, phase)
        if self.group_joints is not None:
            (pub,) = self.pubs.values()
            pub.publish(Float64MultiArray(data=[targets[j] for j in self.group_joints]))
        else:
            for joint, value in targets.items():
                self.pubs[joint].publish(Float64(value))
        self.phase_pub.publish(String('jump %d %s' % (index + 1, phase)))


def main():
    rospy.init_node('gurdy_jumper')
    try:
        config = load_jump_config(rospy.get_param('~config', str(JUMP_YAML)))
        rate = float(rospy.get_param('~rate', 500.0))
        jumps = int(rospy.get_param('~jumps', 0))
        if not rate > 0 or jumps < 0:
            raise GurdyError('~rate must be > 0 and ~jumps >= 0, got %r, %r' % (rate, jumps))
        jumper = Jumper(rospy.get_param('~namespace', '/gurdy'), config, jumps,
                        rospy.get_param('~group', ''))
    except GurdyError as exc:
        rospy.logerr('gurdy_jumper: %s', exc)
        return 1
    try:
        jumper.wait_ready()
    except rospy.ROSInterruptException:
        return 0
    rospy.Timer(rospy.Duration(1.0 / rate), jumper.tick)
    rospy.spin()
    return 0
