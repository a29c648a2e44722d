"""gazebo_ros's spawn_model, command line for command line, against our /gazebo services.

    spawn_model -urdf (-file F | -param P | -stdin) -model NAME [-x X -y Y -z Z -R R -P P -Y Y]
                [-J JOINT POS ...] [-unpause] [-wait MODEL] [-robot_namespace NS]
                [-reference_frame FRAME] [-gazebo_namespace /gazebo] [-b]

Exit code 0 on success, 1 on failure (one clear line on stderr).
"""
import argparse
import sys

import rospy

from ..errors import GurdyError
from ..ros_util import wait_for_service


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        raise GurdyError(message)


def build_parser():
    p = _Parser(prog='spawn_model', add_help=True,
                description='Spawn a model into the simulation (gazebo_ros spawn_model command line).')
    fmt = p.add_mutually_exclusive_group(required=True)
    fmt.add_argument('-urdf', action='store_true', help='the model is URDF')
    fmt.add_argument('-sdf', action='store_true', help='the model is SDF (not supported here)')
    src = p.add_mutually_exclusive_group(required=True)
    src.add_argument('-file', metavar='FILE', help='read the model from a file')
    src.add_argument('-param', metavar='PARAM', help='read the model from a ROS parameter')
    src.add_argument('-stdin', action='store_true', help='read the model from standard input')
    src.add_argument('-database', metavar='NAME', help='Gazebo model database (not supported here)')
    p.add_argument('-model', required=True, metavar='NAME', help='name of the model to spawn')
    for axis in ('x', 'y', 'z', 'R', 'P', 'Y'):
        p.add_argument('-' + axis, type=float, default=0.0, metavar='V', help='initial %s' % axis)
    p.add_argument('-J', nargs=2, action='append', default=[], metavar=('JOINT', 'POS'),
                   help='initial joint position (repeatable)')
    p.add_argument('-unpause', action='store_true', help='unpause physics after spawning')
    p.add_argument('-wait', metavar='MODEL', help='wait for MODEL to exist before spawning')
    p.add_argument('-reference_frame', default='', metavar='FRAME', help='pose reference frame')
    p.add_argument('-gazebo_namespace', default='/gazebo', metavar='NS', help='simulator namespace')
    p.add_argument('-robot_namespace', default='', metavar='NS', help='namespace for the plugins')
    p.add_argument('-b', action='store_true', help='bond: delete the model when this node shuts down')
    return p


def parse_args(argv):
    args = build_parser().parse_args(argv)
    if args.sdf:
        raise GurdyError('-sdf is not supported by this simulator (use -urdf)')
    if args.database:
        raise GurdyError('-database is not supported by this simulator (use -file or -param)')
    joints = []
    for name, value in args.J:
        try:
            joints.append((name, float(value)))
        except ValueError:
            raise GurdyError("-J %s %s: position is not a number" % (name, value)) from None
    args.joints = joints
    return args


def read_model_xml(args):
    if args.file:
        try:
            with open(args.file) as f:
                return f.read()
        except OSError as e:
            raise GurdyError('cannot read %s: %s' % (args.file, e.strerror)) from None
    if args.param:
        if not rospy.has_param(args.param):
            raise GurdyError("parameter '%s' does not exist" % args.param)
        return rospy.get_param(args.param)
    return sys.stdin.read()


class ModelSpawner:
    """Calls <gazebo_namespace>/{spawn_urdf_model, set_model_configuration, unpause_physics, delete_model}."""

    def __init__(self, args):
        self.args = args
        self.ns = args.gazebo_namespace.rstrip('/')

    def _proxy(self, name, srv_type):
        service = '%s/%s' % (self.ns, name)
        rospy.loginfo('Waiting for service %s', service)
        wait_for_service(service)
        return rospy.ServiceProxy(service, srv_type)

    def wait_for_model(self, model):
        from gazebo_msgs.msg import ModelStates
        rospy.loginfo('Waiting for model %s before proceeding.', model)
        while not rospy.is_shutdown():
            msg = rospy.wait_for_message('%s/model_states' % self.ns, ModelStates)
            if model in msg.name:
                return

    def spawn(self, xml):
        from gazebo_msgs.srv import SpawnModel
        from geometry_msgs.msg import Pose
        from ..sim_math import quaternion_from_rpy
        a = self.args
        pose = Pose()
        pose.position.x, pose.position.y, pose.position.z = a.x, a.y, a.z
        q = quaternion_from_rpy(a.R, a.P, a.Y)
        pose.orientation.x, pose.orientation.y, pose.orientation.z, pose.orientation.w = q
        rospy.loginfo('Loading model XML from %s', a.file or a.param or 'stdin')
        resp = self._proxy('spawn_urdf_model', SpawnModel)(
            a.model, xml, a.robot_namespace, pose, a.reference_frame)
        if not resp.success:
            raise GurdyError(resp.status_message)
        rospy.loginfo(resp.status_message)

    def set_joints(self):
        from gazebo_msgs.srv import SetModelConfiguration
        names = [n for n, _ in self.args.joints]
        values = [v for _, v in self.args.joints]
        resp = self._proxy('set_model_configuration', SetModelConfiguration)(
            self.args.model, self.args.param or '', names, values)
        if not resp.success:
            raise GurdyError(resp.status_message)

    def unpause(self):
        from std_srvs.srv import Empty
        self._proxy('unpause_physics', Empty)()

    def delete(self):
        from gazebo_msgs.srv import DeleteModel
        try:
            rospy.ServiceProxy('%s/delete_model' % self.ns, DeleteModel)(self.args.model)
        except (rospy.ServiceException, rospy.ROSException) as e:
            rospy.logwarn('could not delete %s: %s', self.args.model, e)

    def run(self):
        a = self.args
        xml = read_model_xml(a)
        if a.wait:
            self.wait_for_model(a.wait)
        self.spawn(xml)
        if a.joints:
            self.set_joints()
        if a.unpause:
            self.unpause()
        if a.b:
            rospy.on_shutdown(self.delete)
            rospy.spin()


def main(argv=None):
    argv = rospy.myargv(sys.argv if argv is None else argv)[1:]
    try:
        args = parse_args(argv)
        rospy.init_node('spawn_%s' % args.model.replace('-', '_'), anonymous=True)
        ModelSpawner(args).run()
    except GurdyError as e:
        print('spawn_model: error: %s' % e, file=sys.stderr)
        return 1
    except (rospy.ServiceException, rospy.ROSException) as e:
        print('spawn_model: error: %s' % e, file=sys.stderr)
        return 1
    except rospy.ROSInterruptException:
        return 1
    return 0
