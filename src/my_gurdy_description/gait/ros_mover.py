"""The gurdy_joint_mover node: the ROS side of the joint mover (the logic is in mover and runner).

    rosrun my_gurdy_description gurdy_joint_mover [--mode init|hop|random|pose] [--hops N]
        [--angle-change C] [--pose NAME] [--moves N] [--tolerance RAD] [--timeout S]
        [--namespace /gurdy] [--seed K] [--loop] [--no-init] [--wait-timeout S]

Exit code 0 when every move arrived, 1 when a move timed out (the joints that missed are logged)
or on bad input / nothing to talk to (one clear line).
"""
import argparse
import random
import sys
import threading
import time

import rospy
from sensor_msgs.msg import JointState
from std_msgs.msg import Bool, Float64

from my_gurdy_description.errors import GurdyError
from my_gurdy_description.gait.config import HOP_YAML, POSES_YAML, load_gait_config, load_poses
from my_gurdy_description.gait.joints import JointTable
from my_gurdy_description.gait.mover import MODES, MovePlanner
from my_gurdy_description.gait.pause import PauseTimer
from my_gurdy_description.gait.runner import SessionSummary, run_move

WARN_EVERY = 5.0          # wall s between "still waiting" warnings
RECOVERING_WAIT = 2.0     # wall s: a latched message comes within ms of the connection


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        raise GurdyError(message)


def build_parser():
    p = _Parser(prog='gurdy_joint_mover',
                description="Move Gurdy's joints through the course's init and hop sequences, "
                            'random targets or a named pose, checking that every joint arrives.')
    p.add_argument('--mode', choices=MODES, default='hop',
                   help='init: the two init moves; hop: init then the hop (default); '
                        'random: random targets within the limits; pose: one named pose')
    p.add_argument('--hops', type=int, help='hop moves (default: hop.yaml, 15 as the course)')
    p.add_argument('--angle-change', type=float, metavar='C',
                   help='hop angle change c in rad (default: drawn from 0.2..0.7 with --seed)')
    p.add_argument('--pose', metavar='NAME', help='pose name from poses.yaml (mode pose)')
    p.add_argument('--moves', type=int, help='number of random moves (default: hop.yaml)')
    p.add_argument('--no-init', action='store_true', help='mode hop: skip the init sequence')
    p.add_argument('--tolerance', type=float, metavar='RAD', help='arrival tolerance (default 0.1)')
    p.add_argument('--timeout', type=float, metavar='S', help='sim seconds per move (default 5)')
    p.add_argument('--namespace', default='/gurdy', metavar='NS', help='robot namespace (/gurdy)')
    p.add_argument('--seed', type=int, metavar='K', help='random seed (default: drawn and logged)')
    p.add_argument('--loop', action='store_true', help='repeat the mode until shut down (as the course)')
    p.add_argument('--wait-timeout', type=float, default=30.0, metavar='S',
                   help='wall seconds to wait for the parameters, /clock and joint_states (30)')
    p.add_argument('--description-param', default='robot_description', metavar='PARAM',
                   help='the URDF parameter (searched upwards from the node namespace)')
    p.add_argument('--gait-config', default=str(HOP_YAML), metavar='YAML', help='gait parameters')
    p.add_argument('--poses', default=str(POSES_YAML), metavar='YAML', help='named poses')
    return p


def parse_args(argv):
    args = build_parser().parse_args(argv)
    for name in ('hops', 'moves'):
        if getattr(args, name) is not None and getattr(args, name) < 0:
            raise GurdyError('--%s must be >= 0' % name)
    for name in ('tolerance', 'timeout', 'wait_timeout'):
        value = getattr(args, name)
        if value is not None and not value > 0:
            raise GurdyError('--%s must be > 0' % name.replace('_', '-'))
    if args.mode == 'pose' and not args.pose:
        raise GurdyError('--mode pose needs --pose NAME')
    args.namespace = '/' + args.namespace.strip('/')
    return args

def wait_until(what, check, timeout, hint):
    """Poll check() (wall clock) until it returns a value that is not None; warn every few seconds,
    GurdyError after `timeout` s. check() may return (None, reason) to say why it is not ready."""
    start = last_warn = time.monotonic()
    while not rospy.is_shutdown():
        value, reason = check()
        if value is not None:
            return value
        elapsed = time.monotonic() - start
        if elapsed >= timeout:
            raise GurdyError('gave up waiting for %s after %.0f s: %s (%s)' % (what, elapsed, reason, hint))
        if time.monotonic() - last_warn >= WARN_EVERY:
            rospy.logwarn('still waiting for %s (%.0f of %.0f s): %s', what, elapsed, timeout, reason)
            last_warn = time.monotonic()
        time.sleep(0.1)
    raise rospy.ROSInterruptException('shut down while waiting for %s' % what)


class RosClock:
    """now() and sleep() on ROS time (sim time when /use_sim_time is set); a sleep during which sim
    time stands still for `stall_timeout` wall seconds is an error (simulation paused or gone)."""

    def __init__(self, stall_timeout):
        self.stall_timeout = stall_timeout

    @staticmethod
    def now():
        return rospy.get_time()

    def sleep(self, dt):
        if rospy.rostime.is_wallclock():
            rospy.sleep(dt)
            return
        start = rospy.get_time()
        cond = rospy.rostime.get_rostime_cond()
        wall_start = time.monotonic()
        with cond:
            while not rospy.is_shutdown():
                t = rospy.get_time()
                if t >= start + dt or t < start:     # done, or time moved back (a reset)
                    return
                if time.monotonic() - wall_start > self.stall_timeout:
                    raise GurdyError('sim time has stood still at %.3f s for %.0f s of wall time '
                                     '(is the simulation paused?)' % (t, self.stall_timeout))
                cond.wait(0.5)
        raise rospy.ROSInterruptException('ROS shutdown request')


class JointMoverNode:
    """Moves Gurdy's joints through a mode's Moves, checking arrival on joint_states.

    ROS API (NS = --namespace, /gurdy):
      Subscribes  NS/joint_states (sensor_msgs/JointState), NS/recovering (std_msgs/Bool, from
                  the behaviour controllers' fall recovery: while True nothing is sent and the
                  move's timeout stands still)
      Publishes   NS/<controller>/command (std_msgs/Float64), one per controller found under NS
      Parameters  robot_description (searched upwards; joint limits), NS/<controller>/joint (every
                  controller with a joint parameter is commanded), /use_sim_time (times in sim s)
    """

    def __init__(self, args):
        self.args = args
        self.ns = args.namespace
        gait = load_gait_config(args.gait_config)
        poses = load_poses(args.poses)
        self.run_cfg = gait.run
        self.tolerance = args.tolerance or gait.run.tolerance
        self.timeout = args.timeout or gait.run.timeout
        self.seed = args.seed if args.seed is not None else random.SystemRandom().randrange(2 ** 31)
        self.rng = random.Random(self.seed)
        self.table = self._discover()
        self.planner = MovePlanner(self.table, gait, poses)
        self.planner.plan(args.mode, hops=args.hops, angle_change=args.angle_change, pose=args.pose,
                          rng=random.Random(0))              # bad mode options fail before moving
        self.clock = RosClock(args.wait_timeout)
        self._positions = {}
        self._first = threading.Event()
        self._pubs = {j.name: rospy.Publisher('%s/%s/command' % (self.ns, j.controller), Float64,
                                              queue_size=1) for j in self.table.joints}
        self._sub = rospy.Subscriber(self.ns + '/joint_states', JointState, self._on_joint_states,
                                     queue_size=1)
        self._pause = PauseTimer()
        self._recovering_heard = threading.Event()
        self._recovering_sub = rospy.Subscriber(self.ns + '/recovering', Bool, self._on_recovering,
                                                queue_size=1)
        rospy.loginfo('gurdy_joint_mover: %d joints under %s: %s', len(self.table), self.ns,
                      ', '.join('%s [%g, %g]' % (j.name, j.lower, j.upper) for j in self.table.joints))

    # --- discovery and waiting -------------------------------------------------------------------

    def _discover(self):
        description = self.args.description_param
        hint = 'is the robot spawned (spawn_gurdy.launch) with gurdy_control.yaml loaded?'

        def params():
            name = rospy.search_param(description) or description
            if not rospy.has_param(name):
                return None, 'no parameter %s' % name
            if not rospy.has_param(self.ns):
                return None, 'no parameters under %s' % self.ns
            return (rospy.get_param(name), rospy.get_param(self.ns)), ''

        urdf, controllers = wait_until('robot_description and the controller parameters', params,
                                       self.args.wait_timeout, hint)
        if not isinstance(urdf, str):
            raise GurdyError('%s is not a URDF string' % description)
        return JointTable.from_description(urdf, controllers, self.ns)

    def _on_joint_states(self, msg):
        positions = dict(self._positions)
        positions.update(zip(msg.name, msg.position))
        self._positions = positions
        self._first.set()

    def _on_recovering(self, msg):
        if msg.data != self._pause.paused:
            rospy.loginfo('gurdy_joint_mover: %s', 'paused while the robot recovers' if msg.data
                          else 'resumed')
        self._pause.set(msg.data, rospy.get_time())
        self._recovering_heard.set()

    def now(self):
        """Move time: sim time that stands still while the robot recovers."""
        return self._pause.time(self.clock.now())

    def read_positions(self):
        return self._positions

    def wait_for_robot(self):
        timeout, topic = self.args.wait_timeout, self.ns + '/joint_states'
        if not rospy.rostime.is_wallclock():
            wait_until('/clock', lambda: (True, '') if rospy.get_time() > 0 else
                       (None, '/use_sim_time is true and no /clock has come'), timeout,
                       'is the simulation running and unpaused?')

        def joint_states():
            if not self._first.is_set():
                return None, 'nothing published on %s' % topic
            missing = [n for n in self.table.names if n not in self._positions]
            if missing:
                return None, '%s has no %s' % (topic, ', '.join(missing))
            return True, ''

        wait_until(topic, joint_states, timeout, 'is joint_state_controller running?')
        self._wait_recovering_state()

    def _wait_recovering_state(self):
        """The first move waits for NS/recovering's state when something publishes it: the fall
        monitor latches it, and a mover started while the robot recovers must not send a move
        between its connection and that latched message. A publisher that has sent nothing within
        RECOVERING_WAIT wall seconds is taken as 'not recovering'."""
        topic = self.ns + '/recovering'
        start = time.monotonic()
        while not self._recovering_heard.is_set() and not rospy.is_shutdown():
            if topic not in (t for t, _type in rospy.get_published_topics()):
                return
            if time.monotonic() - start >= RECOVERING_WAIT:
                rospy.logwarn('gurdy_joint_mover: %s has a publisher but no state after %.0f s: '
                              'taken as not recovering', topic, RECOVERING_WAIT)
                return
            self._recovering_heard.wait(0.05)

    # --- moving ----------------------------------------------------------------------------------

    def send(self, targets):
        if self._pause.paused:
            return
        for name, value in targets.items():
            self._pubs[name].publish(Float64(value))

    def run_session(self):
        """Run the mode (repeatedly with --loop); return the SessionSummary."""
        a = self.args
        self.wait_for_robot()
        rospy.loginfo('gurdy_joint_mover: mode %s, tolerance %g rad, timeout %g s per move, seed %d '
                      '(times in %s s)', a.mode, self.tolerance, self.timeout, self.seed,
                      'wall' if rospy.rostime.is_wallclock() else 'sim')
        summary = SessionSummary()
        try:
            while True:
                moves, c = self.planner.plan(a.mode, hops=a.hops, angle_change=a.angle_change,
                                             pose=a.pose, rng=self.rng, init=not a.no_init,
                                             moves=a.moves)
                if c is not None:
                    rospy.loginfo('hop angle change c = %.4f rad', c)
                self._run_moves(moves, summary)
                if not a.loop or rospy.is_shutdown():
                    break
        except rospy.ROSInterruptException:
            rospy.loginfo('gurdy_joint_mover: shut down')
        finally:                      # also when the simulation stops under us (GurdyError)
            for line in summary.lines():
                (rospy.logerr if line.startswith('timed out') else rospy.loginfo)('summary: %s', line)
        return summary

    def _run_moves(self, moves, summary):
        for i, move in enumerate(moves, 1):
            if move.clamped:
                rospy.logwarn_once('%s: targets beyond the limits clamped for %s'
                                   % (move.name, ', '.join(move.clamped)))
            result = summary.add(run_move(
                move, self.read_positions, self.send, self.now, self.clock.sleep,
                timeout=self.timeout, tolerance=self.tolerance,
                check_period=1.0 / self.run_cfg.check_rate,
                resend_period=1.0 / self.run_cfg.resend_rate,
                move_period=self.run_cfg.move_period))
            log = rospy.loginfo if result.arrived else rospy.logerr
            log('[%d/%d] %s', i, len(moves), result.describe())


def main(argv=None):
    argv = rospy.myargv(sys.argv)[1:] if argv is None else argv
    try:
        args = parse_args(argv)
    except GurdyError as exc:
        print('gurdy_joint_mover: error: %s' % exc, file=sys.stderr)
        return 1
    rospy.init_node('gurdy_joint_mover')
    try:
        summary = JointMoverNode(args).run_session()
    except GurdyError as exc:
        rospy.logerr('gurdy_joint_mover: %s', exc)
        return 1
    except rospy.ROSInterruptException:
        return 1
    return 0 if summary.all_arrived else 1
