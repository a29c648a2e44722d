"""controller_manager's `controller_manager` and `unspawner` command lines (ros_control noetic).

    controller_manager list | list-types | load N... | unload N... | start N... | stop N...
                       | spawn N... | kill N... | reload-libraries [--restore]
    unspawner N...

Both talk to the relative services `controller_manager/...` (the node's namespace: set
ROS_NAMESPACE or pass __ns:=/gurdy for Gurdy's), waiting for each as upstream does (after 3 s
a line says which one it waits for). Printed lines are upstream's. Unlike upstream, the
controller_manager command exits 1 when an operation failed.
The unspawner stops the named controllers that run (BEST_EFFORT) at once and every 3 s, and
starts them again when it is shut down.
"""
import sys
import threading

import rospy
from controller_manager_msgs.srv import (ListControllers, ListControllerTypes, LoadController,
                                         ReloadControllerLibraries, SwitchController,
                                         SwitchControllerRequest, UnloadController)

USAGE = '''Commands:
    load <name>          - Load the controller named <name>
    unload <name>        - Unload the controller named <name>
    start <name>         - Start the controller named <name>
    stop <name>          - Stop the controller named <name>
    spawn <name>         - Load and start the controller named <name>
    kill <name>          - Stop and unload the controller named <name>
    list                 - List active controllers
    list-types           - List controller Types
    reload-libraries     - Reloads all plugin controller libraries'''
HINT_AFTER = 3.0       # s before saying which service is awaited
UNSPAWN_PERIOD = 3.0   # s, as upstream


def proxy(name, srv_type):
    """controller_manager/<name>, once it exists (no timeout, as upstream)."""
    service = 'controller_manager/' + name
    try:
        rospy.wait_for_service(service, timeout=HINT_AFTER)
    except rospy.ROSException:
        if rospy.is_shutdown():
            raise
        print('waiting for %s (is the namespace right? ROS_NAMESPACE=/gurdy or __ns:=/gurdy)'
              % rospy.resolve_name(service), file=sys.stderr, flush=True)
        rospy.wait_for_service(service)
    return rospy.ServiceProxy(service, srv_type)


def list_controllers():
    controllers = proxy('list_controllers', ListControllers)().controller
    if not controllers:
        print('No controllers are loaded in mechanism control')
    for c in controllers:
        interfaces = sorted({r.hardware_interface for r in c.claimed_resources})
        print('%s - %s ( %s )' % (c.name, '+'.join(interfaces), c.state))
    return True


def list_types():
    for t in proxy('list_controller_types', ListControllerTypes)().types:
        print(t)
    return True


def load(name):
    ok = proxy('load_controller', LoadController)(name).ok
    print(('Loaded %s' if ok else 'Error when loading %s') % name)
    return ok


def unload(name):
    ok = proxy('unload_controller', UnloadController)(name).ok
    print(('Unloaded %s successfully' if ok else 'Error when unloading %s') % name)
    return ok


def switch(start, stop):
    ok = proxy('switch_controller', SwitchController)(
        start, stop, SwitchControllerRequest.STRICT, False, 0.0).ok
    if ok:
        print('%s %s successfully' % ('Started' if start else 'Stopped', start or stop))
    else:
        print('Error when starting %s and stopping %s' % (start, stop))
    return ok


def reload_libraries(restore):
    print('Restore: %s' % restore)
    listed = proxy('list_controllers', ListControllers)().controller if restore else []
    ok = proxy('reload_controller_libraries', ReloadControllerLibraries)(True).ok
    print('Successfully reloaded libraries' if ok else
          'Failed to reload libraries. Do you still have controllers loaded?')
    if restore:
        for c in listed:
            proxy('load_controller', LoadController)(c.name)
        proxy('switch_controller', SwitchController)(
            [c.name for c in listed if c.state == 'running'], [],
            SwitchControllerRequest.BEST_EFFORT, False, 0.0)
        print('Controllers restored to original state')
    return ok


EACH = {'load': [load], 'unload': [unload], 'start': [lambda n: switch([n], [])],
        'stop': [lambda n: switch([], [n])], 'spawn': [load, lambda n: switch([n], [])],
        'kill': [lambda n: switch([], [n]), unload]}
ALIASES = {'sp': 'spawn', 'kl': 'kill', 'lc': 'list', 'lt': 'list-types'}
WHOLE = {'list': lambda names: list_controllers(), 'list-types': lambda names: list_types(),
         'reload-libraries': lambda names: reload_libraries('--restore' in names)}


def verb_of(word):
    """The verb a command word names (aliases resolved), or None."""
    verb = ALIASES.get(word, word)
    return verb if verb in EACH or verb in WHOLE else None


def run(verb, names):
    """True when every operation succeeded."""
    if verb in WHOLE:
        return WHOLE[verb](names)
    ok = True
    for step in EACH[verb]:           # spawn: load them all, then start each (as upstream)
        for name in names:
            ok = step(name) and ok
    return ok


def main(argv=None):
    args = rospy.myargv(sys.argv if argv is None else argv)[1:]
    verb = verb_of(args[0]) if args else None
    if verb is None:
        print(USAGE)
        return 0 if not args else 1
    rospy.init_node('controller_manager', anonymous=True, disable_signals=True)
    try:
        return 0 if run(verb, args[1:]) else 1
    except (rospy.ServiceException, rospy.ROSException) as exc:
        print('controller_manager: error: %s' % exc, file=sys.stderr)
        return 1


class Unspawner:
    def __init__(self, names):
        self.names = list(names)
        self.inhibited = set()
        self._stop = threading.Event()

    def run(self):
        list_srv = proxy('list_controllers', ListControllers)
        switch_srv = proxy('switch_controller', SwitchController)
        rospy.on_shutdown(self.restore)
        while not rospy.is_shutdown() and not self._stop.is_set():
            running = [c.name for c in list_srv().controller
                       if c.name in self.names and c.state == 'running']
            if running:
                rospy.loginfo('Inhibiting controllers: %s' % ', '.join(running))
                # noted before the call: a Ctrl-C that comes once the manager has stopped them,
                # but before the reply is here, must still start them again
                self.inhibited.update(running)
                switch_srv([], running, SwitchControllerRequest.BEST_EFFORT, False, 0.0)
            self._stop.wait(UNSPAWN_PERIOD)

    def restore(self):
        self._stop.set()
        if not self.inhibited:
            return
        try:
            rospy.ServiceProxy('controller_manager/switch_controller', SwitchController)(
                sorted(self.inhibited), [], SwitchControllerRequest.BEST_EFFORT, False, 0.0)
        except (rospy.ServiceException, rospy.ROSException) as exc:
            rospy.logwarn('unspawner: could not start %s again: %s'
                          % (', '.join(sorted(self.inhibited)), exc))


def unspawner_main(argv=None):
    args = rospy.myargv(sys.argv if argv is None else argv)[1:]
    if not args or args[0] in ('-h', '--help'):
        print('./unspawner name1 name2 name3\n\nStops a set of controllers until killed.')
        return 1
    rospy.init_node('unspawner', anonymous=True)
    try:
        Unspawner(args).run()
    except (rospy.ServiceException, rospy.ROSException, rospy.ROSInterruptException) as exc:
        if not rospy.is_shutdown():
            print('unspawner: error: %s' % exc, file=sys.stderr)
            return 1
    return 0
