"""Fall-recovery benchmark through ROS: gurdy_walk.launch on a private master, bench/fall.py's
seeded trials as a user would make them: /gazebo/reset_simulation, 1.5 s standing, walking on
/gurdy/cmd_vel, the legs set with /gazebo/set_model_configuration, the drop pose with
/gazebo/set_model_state (its height from a ROS-free copy of the model posed the same way, the
joints read on /gurdy/joint_states; at real time both set with the world paused, so they take
effect at one sim instant as in the ROS-free trial); then /gurdy/fall_state and /gurdy/recovering watched until
Gurdy is back on its feet (tilt from /gurdy/odom). Goals and report are bench/fall.py's.

    python3 -m my_gurdy_description.bench.fall_ros [--mode fast|real] [--count 20] [--seed 0]
        [--limit 10] [--quick]

The ROS runs take trials seed .. seed + count - 1, 20 by default (at real time a trial takes
~6 s wall, 200 trials ~20 min); --count 200 runs the ROS-free benchmark's full set. At real
time each trial's real-time factor is printed with it (--verbose: every trial), '(behind)'
where the loop fell behind real time.
"""
import sys
import time

from my_gurdy_description.errors import GurdyError
from my_gurdy_description.bench import fall as bench_fall
from my_gurdy_description.resources import artifacts_dir
from my_gurdy_description.bench.walk_ros import RosWalker
from my_gurdy_description.bench.ros_bench import (RosBench, mode_args, mode_parser, mode_name,
                                                  write_rows)

ROS_COUNT = 20


class RosFallBench:
    """bench/fall.py's trials through ROS on a running gurdy_walk.launch (a ros_bench.SimDriver:
    `driver`); rospy is initialised."""

    def __init__(self, driver):
        import rospy
        from gazebo_msgs.srv import GetWorldProperties, SetModelConfiguration
        from sensor_msgs.msg import JointState
        from std_msgs.msg import Bool, String
        from my_gurdy_description.bench.walk import XACRO
        from my_gurdy_description.description.generate import run_xacro
        from my_gurdy_description.gait.legs import LegMap
        from my_gurdy_description.sim.world import World
        self.driver, self.walker = driver, RosWalker(driver)
        self.state, self.recovering, self.positions = [None], [False], {}
        rospy.Subscriber('/gurdy/fall_state', String, lambda m: self.state.__setitem__(0, m.data))
        rospy.Subscriber('/gurdy/recovering', Bool,
                         lambda m: self.recovering.__setitem__(0, m.data))
        rospy.Subscriber('/gurdy/joint_states', JointState, self._on_joints)
        rospy.wait_for_service('/gazebo/set_model_configuration', timeout=60.0)
        self.configure = rospy.ServiceProxy('/gazebo/set_model_configuration',
                                            SetModelConfiguration)
        rospy.wait_for_service('/gazebo/get_world_properties', timeout=60.0)
        self.world_properties = rospy.ServiceProxy('/gazebo/get_world_properties',
                                                   GetWorldProperties)
        urdf = run_xacro(XACRO, {'yaw_joints': 'true'})
        self.world = World()                 # the model posed to measure its lowest point
        self.model = self.world.spawn('gurdy', urdf)
        self.joints = bench_fall.leg_joints(LegMap.from_urdf(urdf))

    def _on_joints(self, msg):
        self.positions.update(zip(msg.name, msg.position))

    def trials(self, count, seed):
        w = self.walker
        return bench_fall.fall_trials(count, seed, self.joints, w.max_velocity, w.max_yaw_rate)

    def run_case(self, trial, limit=10.0):
        walker, driver = self.walker, self.driver
        walker.reset()
        command = trial.walk[:3] if trial.walk else (0.0, 0.0, 0.0)
        if trial.walk:
            walker.send(*trial.walk)
        if not driver.stepped:
            # the legs and the pose set at one sim instant, as the ROS-free trial sets them: at
            # real time the world would otherwise step in between, and legs set into the
            # ground spring the robot about before the pose is set (seed 19 flipped from
            # upside down to its feet in 0.1 s sim)
            driver.pause()
            # the world ran on until the pause was served (~0.1 s sim on a loaded machine): the
            # trial's clock starts at the paused world's time, not at the last /clock seen
            driver.time = self.world_properties().sim_time
        if trial.legs:
            names, values = zip(*trial.legs)
            reply = self.configure('gurdy', '', list(names), list(values))
            if not reply.success:
                raise GurdyError('set_model_configuration: %s' % reply.status_message)
            positions = dict(trial.legs)
        else:
            positions = {n: self.positions[n] for n, _, _ in self.joints}
        self.model.set_joint_positions(positions)
        z = bench_fall.drop_height(self.model, trial)
        self.put(z, trial.orientation)
        if not driver.stepped:
            driver.unpause()
        watch = bench_fall.Watch(('upside_down', 'on_side'), driver.time)
        wall = time.monotonic()
        done = []

        def look():
            if not done and watch.update(driver.time, self.state[0], self.recovering[0]):
                done.append(True)
        while not done and driver.time - watch.t0 < limit - 1e-9:
            walker.send(*command, seconds=0.1 if not driver.stepped else 0.25, each=look)
        result = watch.result(trial, self.state[0], attempts=None, tilt=walker.pose()[3])
        if driver.stepped:
            return result
        return result._replace(pace=(driver.time - watch.t0) / (time.monotonic() - wall))

    def put(self, z, q):
        """/gazebo/set_model_state: Gurdy at (0, 0, z) in orientation q (xyzw), at rest."""
        from gazebo_msgs.msg import ModelState
        state = ModelState(model_name='gurdy', reference_frame='world')
        state.pose.position.z = z
        o = state.pose.orientation
        o.x, o.y, o.z, o.w = q
        reply = self.driver.set_model_state(state)
        if not reply.success:
            raise GurdyError('set_model_state: %s' % reply.status_message)

    def close(self):
        self.world.close()


def run(stepped, count=ROS_COUNT, limit=10.0, seed=0, log_path=None):
    """([FallResult], (sim s, wall s, ratio)) of one run through gurdy_walk.launch."""
    log_path = log_path or artifacts_dir('bench_fall_ros_%s.log' % ('fast' if stepped else 'real'))
    with RosBench('gurdy_walk.launch', mode_args(stepped), log_path, stepped,
                  'walk_controller') as driver:
        bench = RosFallBench(driver)
        try:
            results = [bench.run_case(trial, limit) for trial in bench.trials(count, seed)]
        finally:
            bench.close()
        return results, driver.speed()


def main(argv=None):
    parser = mode_parser('Fall recovery through ROS (gurdy_walk.launch, /gazebo/set_model_state, '
                         '/gurdy/fall_state): bench_fall\'s seeded trials, back on its feet '
                         'within the limit.')
    args = bench_fall.parse_args(argv, parser=parser, count=ROS_COUNT)
    try:
        results, speed = run(args.mode == 'fast', args.count, args.limit, args.seed)
    except GurdyError as exc:
        print('bench_fall_ros: %s' % exc, file=sys.stderr)
        return 1
    print('fall recovery through ROS, %s:' % mode_name(args.mode == 'fast'))
    print('\n'.join(bench_fall.report(results, args.limit, args.verbose)))
    print('bench: %.0f s sim in %.0f s wall: %.1fx real time' % speed)
    write_rows(args.rows, bench_fall.rows(results, args.limit), speed)
    return 0


if __name__ == '__main__':
    sys.exit(main())
