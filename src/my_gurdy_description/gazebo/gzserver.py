"""gazebo_ros's gzserver / debug / gzclient programs over the simulation server (server.py).

    gzserver [-u] [-r] [--verbose] [-e PHYSICS] [-s PLUGIN]... [--seed N] [--lockstep]
             [--minimal_comms] [WORLD] [ROS remappings]

-u starts paused, --verbose logs every service call, WORLD is the world file (default
worlds/empty.world), -e names the engine (pybullet runs whatever is asked, answering as ODE),
-s the system plugins (the ROS API ones are always in; others are warned about and skipped).
-r (state logging) and --seed are accepted and warned about; the simulation is lockstep and
deterministic anyway. Unknown options: one line on stderr, exit 1.
"""
import argparse
import faulthandler
import sys

import rospy

from ..errors import GurdyError
from ..ros_util import init_node

ROS_PLUGINS = ('libgazebo_ros_api_plugin.so', 'libgazebo_ros_paths_plugin.so',
               'libgazebo_ros_force_system.so')


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        raise GurdyError(message)


def parse_args(argv):
    p = _Parser(prog='gzserver', description='The simulation server (pybullet) with '
                'gzserver\'s command line.')
    p.add_argument('-u', '--pause', action='store_true', help='start the server paused')
    p.add_argument('-r', '--record', action='store_true', help='Gazebo state logging (not here)')
    p.add_argument('--verbose', action='store_true', help='log every service call')
    p.add_argument('-e', '--physics', default='ode', help='physics engine name (answered as ODE)')
    p.add_argument('-s', '--server-plugin', action='append', default=[], metavar='PLUGIN',
                   help='system plugin (the ROS API plugins are always loaded)')
    p.add_argument('--seed', type=int, help='random seed (accepted: runs are deterministic)')
    p.add_argument('--lockstep', action='store_true', help='accepted: always lockstep')
    p.add_argument('--minimal_comms', action='store_true', help='accepted, no effect')
    p.add_argument('world', nargs='?', default='worlds/empty.world', help='world file')
    return p.parse_args(argv)


def apply_args(args):
    """The server's private parameters from the command line (after init_node)."""
    if args.pause:
        rospy.set_param('~paused', True)
    if args.verbose:
        rospy.set_param('~verbose', True)
    rospy.set_param('~world_name', args.world)
    if args.record:
        rospy.logwarn('gzserver -r: Gazebo state logging is not available here (record with '
                      'rosbag record)')
    if args.physics.lower() != 'ode':
        rospy.logwarn("gzserver -e %s: this simulator is pybullet; the physics services "
                      "answer as ODE", args.physics)
    for plugin in args.server_plugin:
        if plugin not in ROS_PLUGINS:
            rospy.logwarn('gzserver -s %s: system plugins are not supported (skipped)', plugin)


def main(debug=False, argv=None):
    from . import server
    argv = rospy.myargv(sys.argv if argv is None else argv)[1:]
    try:
        args = parse_args(argv)
    except GurdyError as exc:
        print('gzserver: error: %s' % exc, file=sys.stderr)
        return 1
    if debug:
        faulthandler.enable()
    init_node('gazebo', log_level=rospy.DEBUG if debug else rospy.INFO)
    apply_args(args)
    return server.serve()


def client_main():
    """gzclient: the view is in the server here (gui:=true opens pybullet's window); this node
    says so and waits, so launch files that start it run as they do with Gazebo."""
    rospy.init_node('gazebo_gui', anonymous=True)
    rospy.loginfo('gzclient: there is no separate Gazebo client here; the server opens '
                  "pybullet's window when started with gui:=true (needs a display)")
    rospy.spin()
    return 0
