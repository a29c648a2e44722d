"""`behaviour_spawner`: start behaviour controllers on joints other controllers hold, as
ros_control does it: ONE switch_controller that starts them and stops the running controllers
that claim any of their joints. On shutdown it switches back and unloads them.

    behaviour_spawner [--namespace NS] [--timeout T] [--stopped] controller ...

The spawner's command line (control/spawner.py). After loading, it waits (up to T s) until every
controller configured on the parameter server under the manager's namespace with a `joint` or
`joints` parameter on those joints runs (the robot's own spawner starts them; a switch before
that would leave them to fail on the resource conflict), then switches (STRICT).
"""
import time

import rospy
from controller_manager_msgs.srv import ListControllers, SwitchControllerRequest

from .spawner import Spawner, main as spawner_main

POLL = 0.05      # s wall between two looks at the running controllers


def configured_on(params, joints, exclude):
    """Names of the controllers in a namespace's parameters that drive one of `joints`."""
    found = []
    for name, entry in sorted((params or {}).items()):
        if name in exclude or not isinstance(entry, dict) or 'type' not in entry:
            continue
        driven = entry.get('joints') or [entry.get('joint')]
        if isinstance(driven, list) and set(driven) & set(joints):
            found.append(name)
    return found


class TakeOver(Spawner):
    """See the module docstring."""

    def __init__(self, args):
        super().__init__(args)
        self.stopped_others = []
        self.started = []

    def claimed(self, states, names):
        return {r for c in states if c.name in names
                for res in c.claimed_resources for r in res.resources}

    def start_loaded(self, switch):
        if not self.loaded:
            return
        listing = rospy.ServiceProxy(self.service('list_controllers'), ListControllers)
        joints = self.claimed(listing().controller, self.loaded)
        manager_ns = rospy.resolve_name(self.prefix).rstrip('/').rsplit('/', 1)[0]
        expected = configured_on(rospy.get_param(manager_ns or '/', {}), joints, self.loaded)
        deadline = time.monotonic() + (self.timeout or 0)
        while True:
            states = listing().controller
            running = {c.name for c in states if c.state == 'running'}
            missing = [n for n in expected if n not in running]
            if not missing or rospy.is_shutdown() or (self.timeout and time.monotonic() > deadline):
                break
            rospy.rostime.wallsleep(POLL)
        if missing:
            rospy.logwarn('Controller Spawner: %s not running after %g s; switching anyway'
                          % (', '.join(missing), self.timeout or 0))
        others = [c.name for c in states if c.state == 'running' and c.name not in self.loaded
                  and self.claimed([c], [c.name]) & joints]
        if switch(self.loaded, others, SwitchControllerRequest.STRICT, False, 0.0).ok:
            self.started, self.stopped_others = list(self.loaded), others
            rospy.loginfo('Started controllers: %s%s' % (', '.join(self.loaded), (
                ' (stopped %s: same joints)' % ', '.join(others)) if others else ''))
        else:
            rospy.logerr('Failed to start controllers: %s' % ', '.join(self.loaded))

    def stop_controllers(self, switch):
        """Hand the joints back: start the controllers it stopped as it stops its own."""
        rospy.loginfo('Handing the joints back: starting %s' % ', '.join(self.stopped_others))
        if self.started:
            switch(self.stopped_others, self.started, SwitchControllerRequest.STRICT, False, 0.0)


def main(argv=None):
    return spawner_main(argv, 'behaviour_spawner', TakeOver)
