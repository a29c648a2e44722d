"""gazebo_ros's spawn_model, command line for command line, against our /gazebo services.

    spawn_model (-urdf | -sdf) (-file F | -param P | -stdin | -database NAME) -model NAME
                [-x X -y Y -z Z -R R -P P -Y Y] [-J JOINT POS ...] [-unpause] [-wait MODEL]
                [-robot_namespace NS] [-reference_frame FRAME] [-gazebo_namespace /gazebo] [-b]

-urdf calls spawn_urdf_model, -sdf spawn_sdf_model (-database NAME sends an <include> of
model://NAME, found in GAZEBO_MODEL_PATH, as upstream).

Exit code 0 on success, 1 on failure (one clear line on stderr).
"""
import argparse
import math
import re
import sys

import rospy

from ..errors import GurdyError
from ..ros_util import check_model_name, check_ros_name, init_node, wait_for_service


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        raise GurdyError(message)


def build_parser():
    p = _Parser(prog='spawn_model', add_help=True,
                description='Spawn a model into the simulation (gazebo_ros spawn_model command line).')
    fmt = p.add_mutually_exclusive_group(required=True)
    fmt.add_argument('-urdf', action='store_true', help='the model is URDF')
    fmt.add_argument('-sdf', action='store_true', help='the model is SDF')
    src = p.add_mutually_exclusive_group(required=True)
    src.add_argument('-file', metavar='FILE', help='read the model from a file')
    src.add_argument('-param', metavar='PARAM', help='read the model from a ROS parameter')
    src.add_argument('-stdin', action='store_true', help='read the model from standard input')
    src.add_argument('-database', metavar='NAME', help='a model of GAZEBO_MODEL_PATH (with -sdf)')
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
    if args.database and not args.sdf:
        raise GurdyError('-database needs -sdf')
    joints = []
    for name, value in args.J:
        try:
            joints.append((name, float(value)))
        except ValueError:
            raise GurdyError("-J %s %s: position is not a number" % (name, value)) from None
        if not math.isfinite(joints[-1][1]):
            raise GurdyError("-J %s %s: position must be finite" % (name, value))
    args.joints = joints
    for axis in ('x', 'y', 'z', 'R', 'P', 'Y'):
        if not math.isfinite(getattr(args, axis)):
            raise GurdyError('-%s %s: must be finite' % (axis, getattr(args, axis)))
    # names first (as the server checks them): a robot that cannot get its ROS interface is
    # not spawned
    check_model_name(args.model)
    if args.robot_namespace:
        check_ros_name(args.robot_namespace, '-robot_namespace')
    check_ros_name(args.gazebo_namespace, '-gazebo_namespace')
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
    if args.database:
        return ('<?xml version="1.0" ?><sdf version="1.6"><world name="default"><include>'
                '<uri>model://%s</uri></include></world></sdf>' % args.database)
    return sys.stdin.read()


class ModelSpawner:
    """Calls <gazebo_namespace>/{spawn_urdf_model or spawn_sdf_model, set_model_configuration,
    unpause_physics, delete_model}."""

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
        rospy.loginfo('Loading model XML from %s', a.file or a.param or
                      ('ros database' if a.database else 'stdin'))
        service = 'spawn_sdf_model' if a.sdf else 'spawn_urdf_model'
        resp = self._proxy(service, SpawnModel)(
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
            try:
                self.set_joints()
            except (GurdyError, rospy.ServiceException) as e:
                self.delete()      # not half-done: the model goes again
                raise GurdyError('%s (model %s not spawned)' % (e, a.model)) from None
        if a.unpause:
            self.unpause()
        if a.b:
            rospy.on_shutdown(self.delete)
            rospy.spin()


def main(argv=None):
    argv = rospy.myargv(sys.argv if argv is None else argv)[1:]
    try:
        args = parse_args(argv)
        init_node('spawn_%s' % re.sub(r'[^A-Za-z0-9_]', '_', args.model), anonymous=True)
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
