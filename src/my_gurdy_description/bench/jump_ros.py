"""Jumping benchmark through ROS: gurdy_jump.launch (each landing as it is: fall_recovery:=false)
on a private master, /gazebo/reset_simulation (the jump controller starts its jumps again at sim
time 0), then `jumps` jumps measured on /gurdy/odom and /gurdy/joint_states: the apex height gain
over the crouched height at the push-off, tilt in the air and at the end of the landing phase,
landed upright, the fastest joint from the landing on and in the rest, the tracking error at the
end of the rest. The report is bench/jump.py's (its ROS-free twin; the foot clearance needs
the feet's positions, which ROS does not publish: n/a here).

    python3 -m my_gurdy_description.bench.jump_ros [--mode fast|real] [--jumps 10]
"""
import math
import sys

from my_gurdy_description import sim_math
from my_gurdy_description.errors import GurdyError
from my_gurdy_description.gait.config import read_yaml
from my_gurdy_description.gait.jump import JUMP_YAML, JumpSequence, parse_jump_config
from my_gurdy_description.gait.legs import LegMap
from my_gurdy_description.bench import jump as bench_jump
from my_gurdy_description.resources import artifacts_dir
from my_gurdy_description.bench.ros_bench import (RosBench, mode_args, mode_parser, mode_name,
                                                  write_rows)


class Log:
    """Every message of a topic as (stamp s, message)."""

    def __init__(self, topic, msg_type):
        import rospy
        self.msgs = []
        rospy.Subscriber(topic, msg_type, lambda m: self.msgs.append((m.header.stamp.to_sec(), m)),
                         queue_size=1000)

    def between(self, t0, t1):
        return [m for t, m in list(self.msgs) if t0 <= t < t1]


def tilt(odom):
    q = odom.pose.pose.orientation
    return math.degrees(sim_math.tilt_from_quaternion((q.x, q.y, q.z, q.w)))


def measure(odom, joints, seq, jumps):
    """[JumpResult] from the messages of a run started at sim time 0."""
    config = seq.config
    push = seq.phase_start(config.phases[1].name)
    land = seq.phase_start(config.phases[-1].name)
    landed = land + config.phases[-1].duration
    results = []
    for k in range(jumps):
        t0 = k * config.cycle()
        crouch = odom.between(t0, t0 + push)[-1].pose.pose.position.z
        flight = odom.between(t0 + push, t0 + config.cycle())
        apex = max(m.pose.pose.position.z for m in flight)
        air = max(tilt(m) for m in odom.between(t0 + push, t0 + landed))
        end = tilt(odom.between(t0, t0 + landed)[-1])
        after = joints.between(t0 + land, t0 + config.cycle())
        rest = joints.between(t0 + landed, t0 + config.cycle())
        speed = max(max(abs(v) for v in m.velocity) for m in after)
        rest_speed = max(max(abs(v) for v in m.velocity) for m in rest)
        last = rest[-1]
        targets = seq.at(config.cycle() - 1e-6)[2]
        error = max(abs(p - targets[n]) for n, p in zip(last.name, last.position) if n in targets)
        finite = all(math.isfinite(m.pose.pose.position.z) for m in flight) and all(
            math.isfinite(p) for m in after for p in m.position)
        results.append(bench_jump.JumpResult(apex - crouch, math.nan, air, end,
                                             end < bench_jump.UPRIGHT_DEG, speed, rest_speed,
                                             error, finite))
    return results


def run(stepped, jumps=10, log_path=None):
    """([JumpResult], (sim s, wall s, ratio)) of one run through gurdy_jump.launch."""
    import rospy
    from nav_msgs.msg import Odometry
    from sensor_msgs.msg import JointState
    log_path = log_path or artifacts_dir('bench_jump_ros.log')
    args = mode_args(stepped) + ['jumps:=%d' % jumps, 'fall_recovery:=false']
    with RosBench('gurdy_jump.launch', args, log_path, stepped, 'jump_controller') as driver:
        seq = JumpSequence(parse_jump_config(read_yaml(JUMP_YAML), str(JUMP_YAML)),
                           LegMap.from_urdf(rospy.get_param('/robot_description')))
        odom, joints = Log('/gurdy/odom', Odometry), Log('/gurdy/joint_states', JointState)
        driver.restart()
        driver.advance(jumps * seq.config.cycle() + 0.25, chunk=0.25)
        return measure(odom, joints, seq, jumps), driver.speed()


def main(argv=None):
    parser = mode_parser('Jumping through ROS (gurdy_jump.launch, '
                                     '/gurdy/odom, /gurdy/joint_states): apex gain, landing and '
                                     'tracking, jump after jump.')
    parser.add_argument('--jumps', type=int, default=10, help='jumps in a row')
    args = parser.parse_args(argv)
    try:
        results, speed = run(args.mode == 'fast', args.jumps)
    except GurdyError as exc:
        print('bench_jump_ros: %s' % exc, file=sys.stderr)
        return 1
    print('jumping through ROS, %s:' % mode_name(args.mode == 'fast'))
    print('\n'.join(bench_jump.report(results)))
    print('bench: %.0f s sim in %.0f s wall: %.1fx real time' % speed)
    write_rows(args.rows, bench_jump.rows(results), speed)
    return 0


if __name__ == '__main__':
    sys.exit(main())
