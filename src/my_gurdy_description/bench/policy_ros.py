"""A walking policy evaluated through ROS, as a user runs it: gurdy_policy.launch on a private
master with the policy file, rl/evaluate.py's seeded plan (the same commands in the same order),
each episode from /gazebo/reset_simulation and the environment's start state (set with
/gazebo/set_model_state and /gazebo/set_model_configuration: Gurdy in the stand pose, its feet
just above the ground): the policy controller stands its settle time, then /gurdy/cmd_vel holds
the episode's command for `seconds` s sim. The trajectory is /gurdy/odom's
(rl/metrics.py computes the figures, as for the environment), a fall is /gurdy/fall_state in the
fall configuration's fallen states, which ends the episode as it ends the environment's.

    python3 -m my_gurdy_description.bench.policy_ros --policy FILE [--mode fast|real]
        [--episodes 12] [--seconds 20] [--seed 0] [--check]

fast: real_time_factor 0 and the world stepped with /gazebo/step_physics (the same inputs at
the same sim times every run); real: real time, cmd_vel sent on the running world. There is no
domain randomisation through ROS: compare with the environment's --no-randomisation.
"""
import argparse
import math
import os
import sys

from my_gurdy_description.errors import GurdyError
from my_gurdy_description.bench.ros_bench import SYNC_PERIOD, RosBench, mode_args, say
from my_gurdy_description.gait.fall import load_fall_config
from my_gurdy_description.resources import artifacts_dir
from my_gurdy_description.rl import evaluate as env_evaluate
from my_gurdy_description.rl.metrics import walk_metrics
from my_gurdy_description.rl.policy import LinearPolicy

SEND_EVERY = 0.1     # s sim between cmd_vel messages (the controller's cmd_vel timeout is 0.5 s)


class RosPolicyRunner:
    """Episodes of the running policy controller (a ros_bench.SimDriver: `driver`)."""

    def __init__(self, driver, settle_seconds, start=None):
        import rospy
        from gazebo_msgs.srv import SetModelConfiguration
        from geometry_msgs.msg import Twist
        from std_msgs.msg import String
        self.driver, self.Twist, self.settle = driver, Twist, float(settle_seconds)
        self.start = start
        rospy.wait_for_service('/gazebo/set_model_configuration', timeout=60.0)
        self.configure = rospy.ServiceProxy('/gazebo/set_model_configuration',
                                            SetModelConfiguration)
        self.fallen_states = set(load_fall_config().recovery.fallen_states)
        self.state = ['upright']
        rospy.Subscriber('/gurdy/fall_state', String, lambda m: self.state.__setitem__(0, m.data))
        self.pub = rospy.Publisher('/gurdy/cmd_vel', Twist, queue_size=1)
        driver.subscriber_ready(self.pub)

    def episode(self, command, seconds):
        """walk_metrics of one episode under `command` (vx, vy, wz), plus 'command' and 'fell'."""
        d = self.driver
        d.restart()
        if self.start is not None:
            if not d.stepped:
                d.pause()          # the start state set at one sim instant
            self.put(*self.start)
            if not d.stepped:
                d.unpause()
        self.state[0] = 'upright'
        msg = self.Twist()
        msg.linear.x, msg.linear.y, msg.angular.z = command
        times, xy, yaw, fell = [], [], [], [False]
        first = [True]

        def publish():
            self.pub.publish(msg)
            changed, first[0] = first[0], False
            return changed

        def record():
            if fell[0]:
                return
            fell[0] = self.state[0] in self.fallen_states
            x, y, heading, _tilt = d.pose()
            times.append(d.odom.header.stamp.to_sec())
            xy.append((x, y))
            yaw.append(heading)

        # the command from the start, as the environment's reset sets it: the controller's
        # acceleration limits ramp it up while the policy stands its settle time
        d.advance(self.settle, publish, chunk=self.settle)
        start = d.time
        d.wait_for(lambda: d.odom.header.stamp.to_sec() >= start - SYNC_PERIOD,
                   '/gurdy/odom of the episode')
        record()
        d.advance(seconds, publish, record, SEND_EVERY)
        self.pub.publish(self.Twist())
        row = walk_metrics(times, xy, yaw, command)
        row.update(command=list(command), fell=fell[0])
        return row

    def put(self, pose, joints):
        """Gurdy at `pose` ((x, y, z), (qx, qy, qz, qw)) with joint positions {name: rad}, at
        rest (right after a reset, before any step)."""
        from gazebo_msgs.msg import ModelState
        state = ModelState(model_name='gurdy', reference_frame='world')
        p, o = state.pose.position, state.pose.orientation
        (p.x, p.y, p.z), (o.x, o.y, o.z, o.w) = pose
        reply = self.driver.set_model_state(state)
        if not reply.success:
            raise GurdyError('set_model_state: %s' % reply.status_message)
        names = sorted(joints)
        reply = self.configure('gurdy', '', names, [joints[n] for n in names])
        if not reply.success:
            raise GurdyError('set_model_configuration: %s' % reply.status_message)


def env_start(policy):
    """(pose, joints) the environment starts an episode of `policy` from."""
    from my_gurdy_description.rl.env import GurdyWalkEnv
    env = GurdyWalkEnv(policy.variant, config=policy.env_config, randomisation={'enabled': False})
    try:
        robot = env.harness.robot
        return robot.spawn_pose, dict(robot.spawn_joints)
    finally:
        env.close()


def evaluate(policy_path, policy, plan, seconds, stepped, say=say):
    """Rows of the plan's episodes through gurdy_policy.launch (see the module docstring)."""
    args = mode_args(stepped) + ['policy:=%s' % policy_path,
                                 'yaw_joints:=%s' % str(policy.variant == 'yaw_joints').lower()]
    log = artifacts_dir('evaluate_ros_%s.log' % ('fast' if stepped else 'real'))
    with RosBench('gurdy_policy.launch', args, log, stepped, 'policy_controller') as driver:
        runner = RosPolicyRunner(driver, policy.env_config['settle_seconds'], env_start(policy))
        rows = []
        for k, (_seed, command) in enumerate(plan):
            rows.append(runner.episode(command, seconds))
            say('episode %d/%d: command (%.3f, %.3f, %.2f), %.4f m/s along it%s'
                % (k + 1, len(plan), command[0], command[1], command[2],
                   rows[-1]['speed_along'], ', fell' if rows[-1]['fell'] else ''))
        return rows


def main(argv=None):
    ap = argparse.ArgumentParser(
        prog='python3 -m my_gurdy_description.bench.policy_ros',
        description='Evaluate a walking policy file through ROS (gurdy_policy.launch): '
                    'rl.evaluate\'s seeded episodes, figures and goals, from /gurdy/odom.')
    ap.add_argument('--policy', required=True, help='the policy file (.npz).')
    ap.add_argument('--mode', choices=('fast', 'real'), default='fast',
                    help='fast: stepped at real_time_factor 0; real: real time (default: fast).')
    ap.add_argument('--episodes', type=int, default=12, help='episodes in all (default: 12).')
    ap.add_argument('--seconds', type=float, default=20.0, help='s of sim each (default: 20).')
    ap.add_argument('--seed', type=int, default=0, help='the evaluation\'s seed (default: 0).')
    ap.add_argument('--check', action='store_true', help='exit 1 when the goal is not met.')
    args = ap.parse_args(argv)
    if args.episodes < 1:
        ap.error('--episodes must be >= 1')
    if not (args.seconds > 0 and math.isfinite(args.seconds)):
        ap.error('--seconds must be > 0')
    try:
        policy = LinearPolicy.load(args.policy)
        plan = env_evaluate.episode_plan(args.episodes, args.seed,
                                         env_evaluate.GOALS[policy.variant]['speed'])
        rows = evaluate(os.path.abspath(args.policy), policy, plan, args.seconds,
                        args.mode == 'fast')
    except GurdyError as exc:
        print('policy_ros: error: %s' % exc, file=sys.stderr)
        return 1
    print('%s (%s), %d episodes of %g s, seed %d, through ROS (%s)' % (
        args.policy, policy.variant, args.episodes, args.seconds, args.seed,
        'fast mode, stepped' if args.mode == 'fast' else 'real time'))
    overall = env_evaluate.report(policy, rows)
    return 1 if args.check and not overall['passed'] else 0


if __name__ == '__main__':
    sys.exit(main())
