"""controller_manager's `spawner` (ros_control noetic-devel scripts/spawner), for this package.

    spawner [--stopped] [--wait-for TOPIC] [--namespace NS] [--timeout T] [--no-timeout]
            [--shutdown-timeout T] [--config YAML] controller ...

Waits for <NS>/controller_manager/{load,switch,unload}_controller (T s, <= 0 forever; on
timeout: upstream's "Controller Spawner couldn't find the expected controller_manager ROS
interface." and, unlike upstream, exit code 1), then for /clock when /use_sim_time is set and
time is still 0, then for True on --wait-for; loads every controller (a controller argument that
is a YAML file is loaded onto the parameter server and its top-level keys are spawned, as
upstream), starts them (STRICT) unless --stopped, and on shutdown stops and unloads them.
--config YAML (this package's addition, repeatable) names the controllers when none are given:
every entry with a `type` in each file's section for the controller manager's namespace.
--shutdown-timeout is accepted and ignored, as upstream noetic.
Unlike upstream, when none of the controllers loads (e.g. all still loaded by a spawner that
was killed with -9, so never unloaded them), it logs one line saying so and exits 1 instead of
printing "Failed to load" per controller, starting none and spinning; failures of some are one
"Failed to load a, b" line. Once its controllers run, it also exits (1, one line) when the
controller manager's services leave the master (the simulation was stopped or killed), where
upstream spins on.
"""
import argparse
import os.path
import time

import rospy
import yaml
from controller_manager_msgs.srv import (ListControllers, LoadController, SwitchController,
                                         SwitchControllerRequest, UnloadController)
from rosgraph_msgs.msg import Clock
from std_msgs.msg import Bool

from ..errors import GurdyError
from ..ros_util import init_node, leave_clock, wait_for_service

DEFAULT_TIMEOUT = 30.0   # s, as upstream
POLL = 0.01              # s, --wait-for polling, as upstream
WATCH_PERIOD = 1.0       # s (wall) between two looks for the controller manager once started
NO_INTERFACE = "Controller Spawner couldn't find the expected controller_manager ROS interface."


def parse_args(argv):
    parser = argparse.ArgumentParser(
        prog='spawner', description='Load and start controllers through the controller manager '
                                    "(and stop and unload them at shutdown), as "
                                    "controller_manager's spawner does.")
    parser.add_argument('--stopped', action='store_true',
                        help='loads controllers, but does not start them')
    parser.add_argument('--wait-for', metavar='topic', help='does not load or start controllers '
                        'until it hears "True" on a topic (Bool)')
    parser.add_argument('--namespace', metavar='ns',
                        help='namespace of the controller_manager services')
    parser.add_argument('--timeout', metavar='T', type=float, default=DEFAULT_TIMEOUT,
                        help='how long to wait for controller_manager services when starting up '
                        '[s] (default: 30). <=0 waits indefinitely.')
    parser.add_argument('--no-timeout', action='store_true',
                        help='wait for controller_manager services indefinitely (same as '
                        '`--timeout 0`)')
    parser.add_argument('--shutdown-timeout', help='DEPRECATED: this argument has no effect.')
    parser.add_argument('--config', metavar='yaml', action='append', default=[],
                        help='controller configuration (repeatable): spawn all of its '
                        'controllers when no controller is named')
    parser.add_argument('controllers', metavar='controller', nargs='*', help='controllers to load')
    args = parser.parse_args(argv)
    if not args.controllers and not args.config:
        parser.error('the following arguments are required: controller (or --config)')
    return args


def _read_yaml(path):
    try:
        with open(path, encoding='utf-8') as f:
            return yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as exc:
        raise GurdyError('cannot read controller configuration %s: %s' % (path, exc)) from None


def controllers_in_config(path, manager_ns):
    """Names of the controllers (entries with a `type`) in the YAML section for `manager_ns`
    (e.g. '/gurdy' -> data['gurdy']), or at its top level."""
    data = _read_yaml(path)
    for part in (p for p in manager_ns.split('/') if p):
        if isinstance(data, dict) and isinstance(data.get(part), dict):
            data = data[part]
    names = [k for k, v in (data or {}).items() if isinstance(v, dict) and 'type' in v] \
        if isinstance(data, dict) else []
    if not names:
        raise GurdyError('no controllers (entries with a type) for namespace %s in %s'
                         % (manager_ns or '/', path))
    return names


class Spawner:
    """A node that brings controllers up and, when killed, down again.

    Services used: <ns>/controller_manager/{load_controller, switch_controller,
    unload_controller}; topics: /clock (when /use_sim_time), the --wait-for topic (Bool)."""

    def __init__(self, args):
        self.args = args
        prefix = args.namespace or ''
        if prefix and not prefix.endswith('/'):
            prefix += '/'
        self.prefix = prefix + 'controller_manager/'
        self.timeout = None if args.no_timeout or args.timeout <= 0 else args.timeout
        self.loaded = []

    def service(self, name):
        return self.prefix + name

    def run(self):
        """Exit code: 1 when the controller manager is not found or the config is bad."""
        if self.args.shutdown_timeout is not None:
            rospy.logwarn('DEPRECATION warning: --shutdown-timeout has no effect.')
        try:
            for name in ('load_controller', 'switch_controller', 'unload_controller'):
                rospy.loginfo('Controller Spawner: Waiting for service ' + self.service(name))
                wait_for_service(self.service(name), timeout=self.timeout)
        except rospy.ROSException:
            if rospy.is_shutdown():
                return 0
            rospy.logwarn(NO_INTERFACE)
            return 1
        try:
            names = self.controller_names()
        except GurdyError as exc:
            rospy.logerr('Controller Spawner: %s' % exc)
            return 1
        if not self.wait_for_clock() or not self.wait_for_topic():
            return 0
        rospy.on_shutdown(self.shutdown)
        if not self.load_and_start(names):
            return 1
        leave_clock()       # from here on it only waits on the wall clock (see leave_clock)
        return self.watch()

    def watch(self):
        """Upstream spins until killed. Here, also until the controller manager is gone (its
        list_controllers does not answer twice in a row: the simulation stopped or was killed)
        or has none of our controllers (it was restarted): then one line, no unloading (nothing
        of ours is left to unload), exit 1."""
        name = self.service('list_controllers')
        proxy, missed = None, 0
        while not rospy.is_shutdown():
            rospy.rostime.wallsleep(WATCH_PERIOD)
            try:
                proxy = proxy or rospy.ServiceProxy(name, ListControllers, persistent=True)
                have = {c.name for c in proxy().controller}
                missed = 0
            except (rospy.ServiceException, rospy.ROSException, OSError):
                if proxy is not None:
                    proxy.close()
                proxy, have = None, None
                missed += 1
            if rospy.is_shutdown():
                break
            why = ('is gone (the simulation stopped?)' if missed >= 2 else
                   'has none of our controllers (the simulation restarted?)'
                   if have is not None and not have & set(self.loaded) else None)
            if why:
                rospy.logwarn('Controller Spawner: the controller manager (%s) %s; exiting'
                              % (rospy.resolve_name(name).rsplit('/', 1)[0], why))
                self.loaded = []
                return 1
        if proxy is not None:
            proxy.close()
        return 0

    def controller_names(self):
        names = []
        for name in self.args.controllers:
            if os.path.exists(name):
                data = _read_yaml(name)
                if not isinstance(data, dict):
                    raise GurdyError('%s holds no controller configuration' % name)
                for key, value in data.items():
                    rospy.set_param(key, value)
                    names.append(key)
            else:
                names.append(name)
        if not names:
            manager_ns = rospy.resolve_name(self.prefix).rstrip('/').rsplit('/', 1)[0]
            for path in self.args.config:
                names += [n for n in controllers_in_config(path, manager_ns) if n not in names]
        return names

    def wait_for_clock(self):
        """With /use_sim_time, wait (up to the timeout) for the first /clock; False if killed."""
        if not rospy.get_param('/use_sim_time', False) or not rospy.get_rostime().is_zero():
            return True
        rospy.loginfo('Controller Spawner: Waiting for /clock')
        try:
            rospy.wait_for_message('/clock', Clock, timeout=self.timeout)
        except rospy.ROSException:
            if rospy.is_shutdown():
                return False
            rospy.logwarn('Controller Spawner: /use_sim_time is set but nothing came on /clock '
                          'within %g s; going on' % self.timeout)
        return not rospy.is_shutdown()

    def wait_for_topic(self):
        """Upstream's --wait-for: block until True is heard; False if killed."""
        topic = self.args.wait_for
        if not topic:
            return True
        heard = [None]

        def callback(msg):
            heard[0] = msg
        rospy.Subscriber(topic, Bool, callback)
        started = time.time()    # wall clock, as upstream
        warned = False
        while heard[0] is None or not heard[0].data:
            rospy.rostime.wallsleep(POLL)
            if rospy.is_shutdown():
                return False
            if heard[0] is None and not warned and self.timeout is not None \
                    and time.time() - started > self.timeout:
                warned = True
                rospy.logwarn("Controller Spawner hasn't heard anything from its \"wait for\" "
                              "topic (%s)" % topic)
        return True

    def load_and_start(self, names):
        """Load, then start (unless --stopped); False when none of `names` loaded."""
        # one connection for all the loads (a plain proxy asks the master for the service's
        # address and connects anew on every call)
        load = rospy.ServiceProxy(self.service('load_controller'), LoadController, persistent=True)
        failed = []
        try:
            for name in names:
                rospy.loginfo('Loading controller: ' + name)
                if load(name).ok:
                    self.loaded.append(name)
                else:
                    failed.append(name)
        finally:
            load.close()
        if not self.loaded:
            rospy.logerr('Controller Spawner: none of the controllers loaded (%s)%s; exiting'
                         % (', '.join(failed), self._already_loaded(failed)))
            return False
        if failed:
            rospy.logerr('Failed to load %s' % ', '.join(failed))
        rospy.loginfo('Controller Spawner: Loaded controllers: %s' % ', '.join(self.loaded))
        if rospy.is_shutdown() or self.args.stopped:
            return True
        self.start_loaded(rospy.ServiceProxy(self.service('switch_controller'), SwitchController))
        return True

    def start_loaded(self, switch):
        if switch(self.loaded, [], SwitchControllerRequest.STRICT, False, 0.0).ok:
            rospy.loginfo('Started controllers: %s' % ', '.join(self.loaded))
        else:
            rospy.logerr('Failed to start controllers: %s' % ', '.join(self.loaded))

    def _already_loaded(self, names):
        """': already loaded: a, b (by another spawner?)' for those of `names` the controller
        manager has, else '' (its log says why the others failed)."""
        try:
            listed = rospy.ServiceProxy(self.service('list_controllers'), ListControllers)()
        except (rospy.ServiceException, rospy.ROSException):
            return ''
        have = {c.name for c in listed.controller}
        already = [n for n in names if n in have]
        if not already:
            return ': see the controller manager\'s log for why'
        return ': %s already loaded (by an earlier spawner?)' % ', '.join(already)

    def shutdown(self):
        if not self.loaded:
            return
        rospy.loginfo('Shutting down spawner. Stopping and unloading controllers...')
        try:
            unload = rospy.ServiceProxy(self.service('unload_controller'), UnloadController)
            switch = rospy.ServiceProxy(self.service('switch_controller'), SwitchController)
            self.stop_controllers(switch)
            rospy.loginfo('Unloading all loaded controllers...')
            for name in reversed(self.loaded):
                rospy.loginfo('Trying to unload %s' % name)
                unload(name)
                rospy.loginfo('Succeeded in unloading %s' % name)
        except (rospy.ServiceException, rospy.ROSException) as exc:
            rospy.logwarn('Controller Spawner error while taking down controllers: %s' % exc)


    def stop_controllers(self, switch):
        rospy.loginfo('Stopping all controllers...')
        switch([], self.loaded, SwitchControllerRequest.STRICT, False, 0.0)


def main(argv=None, node='spawner', spawner=Spawner):
    argv = rospy.myargv()[1:] if argv is None else argv
    args = parse_args(argv)
    init_node(node, anonymous=True)
    return spawner(args).run()
