"""Fall-recovery benchmark through ROS: gurdy_walk.launch on a private master; per case
/gazebo/reset_simulation, 1.5 s standing, the fall pose set with /gazebo/set_model_state, then
/gurdy/fall_state and /gurdy/recovering watched until Gurdy is back on its feet (tilt from
/gurdy/odom). The cases, goals and report are bench/fall.py's (its ROS-free twin).

    python3 -m my_gurdy_description.bench.fall_ros [--mode fast|real] [--count 20]
        [--limit 10] [--quick]
"""
import sys

from my_gurdy_description.errors import GurdyError
from my_gurdy_description.bench import fall as bench_fall
from my_gurdy_description.resources import artifacts_dir
from my_gurdy_description.bench.walk_ros import RosWalker
from my_gurdy_description.bench.ros_bench import (RosBench, mode_args, mode_parser, mode_name,
                                                  write_rows)


def run_case(walker, states, recovering, case, limit):
    driver = walker.bench
    walker.reset()
    driver.put(bench_fall.DROP_Z, case.rpy)
    watch = bench_fall.Watch(('upside_down', 'on_side'), driver.time)
    done = []

    def look():
        if not done and watch.update(driver.time, states[0], recovering[0]):
            done.append(True)
    while not done and driver.time - watch.t0 < limit - 1e-9:
        driver.advance(0.1, after=look)
    return watch.result(case, states[0], attempts=None, tilt=walker.pose()[3])


def run(stepped, count=20, limit=10.0, seed=0, log_path=None):
    """([FallResult], (sim s, wall s, ratio)) of one run through gurdy_walk.launch."""
    import rospy
    from std_msgs.msg import Bool, String
    log_path = log_path or artifacts_dir('bench_fall_ros.log')
    with RosBench('gurdy_walk.launch', mode_args(stepped), log_path, stepped,
                  'walk_controller') as driver:
        walker = RosWalker(driver)
        states, recovering = [None], [False]
        rospy.Subscriber('/gurdy/fall_state', String, lambda m: states.__setitem__(0, m.data))
        rospy.Subscriber('/gurdy/recovering', Bool, lambda m: recovering.__setitem__(0, m.data))
        results = [run_case(walker, states, recovering, case, limit)
                   for case in bench_fall.fall_cases(count, seed)]
        return results, driver.speed()


def main(argv=None):
    parser = mode_parser('Fall recovery through ROS (gurdy_walk.launch, '
                                     '/gazebo/set_model_state, /gurdy/fall_state): back on its '
                                     'feet within the limit, per fall pose.')
    args = bench_fall.parse_args(argv, parser=parser)
    try:
        results, speed = run(args.mode == 'fast', args.count, args.limit, args.seed)
    except GurdyError as exc:
        print('bench_fall_ros: %s' % exc, file=sys.stderr)
        return 1
    print('fall recovery through ROS, %s:' % mode_name(args.mode == 'fast'))
    print('\n'.join(bench_fall.report(results, args.limit)))
    print('bench: %.0f s sim in %.0f s wall: %.1fx real time' % speed)
    write_rows(args.rows, bench_fall.rows(results, args.limit), speed)
    return 0


if __name__ == '__main__':
    sys.exit(main())
