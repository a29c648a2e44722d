"""`make bench`: the simulator's speed goals, measured in one run, printed as ratios.

    python3 -m my_gurdy_description.bench.speed [--quick] [--runs N] [--max-robots N]

  1. raw pybullet stepping of Gurdy in this process against the ROS-free loop (bench.stepping),
     N runs: wall time, and CPU time of the timing thread (which others' load does not stretch);
     and the pybullet calls a loop reading and writing the joints every step makes, alone (the
     most any such loop through pybullet's Python API could reach)
  1b. N Gurdys in one world, ROS-free: the scale table and plot
  2. roslaunch spawn_gurdy.launch -> first /gurdy/joint_states with every controller running,
     in parts (bench.launch), against its goal of bench.launch.READY_GOAL s
  3. real time, one Gurdy, all ROS I/O on: the real-time factor and the server's CPU against
     the physics' own share at real time (bare stepping paced by the server's Pacer, in this
     process during the same window), N windows
  4. fast mode (real_time_factor 0), one Gurdy, all ROS I/O on (controllers, joint_states, IMU,
     /clock, robot_state_publisher, subscribers), N windows, each followed by raw stepping in
     this process while the server is paused: sim s per wall s and per CPU s, and the ratios
  5. robots in one world at real time: the most robots (each with its controllers) that keep
     the real-time factor >= 0.99
  6. a subscribed 640x480 ~30 Hz camera at real time: the real-time factor with it and without
     (same run), the images per sim second it publishes (bench.camera)
Everything runs on a private ROS master on a free loopback port. Ratios are medians over the
runs, the spread (min-max) beside them.
"""
import argparse
import os
import subprocess
import sys
import time

from . import markdown

GOALS = {'fast_vs_raw': 0.8, 'loop_vs_raw': 0.9, 'scale': 0.7, 'rtf': (0.99, 1.01), 'cpu_x': 2.0,
         'robots': 16}


def _launch(*args):
    """roslaunch my_gurdy_description <args> in its own process group (killed by _stop)."""
    return subprocess.Popen(['roslaunch', 'my_gurdy_description'] + list(args),
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)


def _stop(proc):
    from ..tools.screenshot import stop_process_group
    stop_process_group(proc, grace=20.0)
    time.sleep(0.5)


def _server_process(launch):
    import psutil
    for child in psutil.Process(launch.pid).children(recursive=True):
        if any(part.endswith('/gzserver') for part in child.cmdline()):
            return child
    raise RuntimeError('no simulation server (gzserver) process under roslaunch')


class ClockWatch:
    """Latest /clock value, for sim-time rates against the wall clock."""

    def __init__(self):
        import rospy
        from rosgraph_msgs.msg import Clock
        self.sim = None
        self.sub = rospy.Subscriber('/clock', Clock, self._cb, queue_size=1)

    def _cb(self, msg):
        self.sim = msg.clock.to_sec()

    def wait(self, timeout=30):
        deadline = time.time() + timeout
        while self.sim is None and time.time() < deadline:
            time.sleep(0.01)
        if self.sim is None:
            raise RuntimeError('no /clock')

    def rate(self, wall_seconds, proc=None):
        """(sim seconds per wall second, CPU % of proc) over wall_seconds."""
        self.wait()
        if proc is not None:
            proc.cpu_percent(None)
        s0, w0 = self.sim, time.perf_counter()
        time.sleep(wall_seconds)
        s1, w1 = self.sim, time.perf_counter()
        cpu = proc.cpu_percent(None) if proc is not None else None
        return (s1 - s0) / (w1 - w0), cpu

    def close(self):
        self.sub.unregister()


def first_joint_states(timeout=60):
    """Wall seconds from roslaunch spawn_gurdy.launch to the first joint_states message with
    every controller of the namespace running; also returns the launch process."""
    import rospy
    from sensor_msgs.msg import JointState
    from .launch import gurdy_controllers_running
    got = []
    sub = rospy.Subscriber('/gurdy/joint_states', JointState, lambda m: got.append(time.perf_counter()))
    t0 = time.perf_counter()
    launch = _launch('spawn_gurdy.launch')
    deadline = t0 + timeout
    while time.perf_counter() < deadline:
        if got:
            if gurdy_controllers_running():
                first = [t for t in got if t >= got[0]][0]
                sub.unregister()
                return first - t0, launch
            got.clear()
        time.sleep(0.005)
    sub.unregister()
    return float('nan'), launch


def robots_at_real_time(max_robots, seconds):
    """[(n robots, real-time factor)] adding robots until the factor drops below 0.99."""
    import rospy
    from gazebo_msgs.srv import SpawnModel
    from geometry_msgs.msg import Pose
    from controller_manager_msgs.srv import LoadController, SwitchController
    import rosparam
    from ..description.namespaces import with_robot_namespace
    from ..resources import resource
    urdf = open(resource('urdf', 'gurdy.urdf')).read()
    config = rosparam.load_file(resource('config', 'gurdy_control.yaml'))[0][0]['gurdy']
    world = _launch('empty_world.launch')
    results = []
    try:
        rospy.wait_for_service('/gazebo/spawn_urdf_model', 30)
        spawn = rospy.ServiceProxy('/gazebo/spawn_urdf_model', SpawnModel)
        clock = ClockWatch()
        n = 0
        for target in (1, 4, 8, 12, 16, 20, 24, 28, 32):
            if target > max_robots:
                break
            while n < target:
                ns = 'gurdy%d' % n
                rospy.set_param('/' + ns, config)
                pose = Pose()
                pose.position.x, pose.position.y, pose.position.z = (n % 6) * 0.4, (n // 6) * 0.4, 0.18
                pose.orientation.w = 1.0
                r = spawn(ns, with_robot_namespace(urdf, '/' + ns), '/' + ns, pose, '')
                if not r.success:
                    raise RuntimeError(r.status_message)
                cm = '/%s/controller_manager/' % ns
                rospy.wait_for_service(cm + 'load_controller', 30)
                load = rospy.ServiceProxy(cm + 'load_controller', LoadController)
                for name in config:
                    load(name)
                rospy.ServiceProxy(cm + 'switch_controller', SwitchController)(
                    list(config), [], 2, False, 0.0)
                n += 1
            time.sleep(1.0)
            rtf, _ = clock.rate(seconds)
            results.append((n, rtf))
            print('  %2d robots: real-time factor %.3f' % (n, rtf), flush=True)
            if rtf < 0.99:
                break
        clock.close()
    finally:
        _stop(world)
    return results


def _spread(values):
    values = sorted(values)
    return values[len(values) // 2], values[0], values[-1]


def _ratio(label, values, goal=None, at_most=False):
    """'label median (min-max; goal >= g)'."""
    mid, low, high = _spread(values)
    return '%s %.2f (%.2f-%.2f%s)' % (label, mid, low, high, '' if goal is None else
                                       '; goal %s %.1f' % ('<=' if at_most else '>=', goal))


def _server_cpu_and_clock(clock, proc, seconds):
    """(sim s per wall s, server CPU % of a core, server CPU s) over `seconds`."""
    t0 = proc.cpu_times()
    rtf, cpu = clock.rate(seconds, proc)
    t1 = proc.cpu_times()
    return rtf, cpu, (t1.user + t1.system) - (t0.user + t0.system)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('--quick', action='store_true', help='shorter measuring windows')
    parser.add_argument('--runs', type=int, default=3, help='runs of each measurement (spread)')
    parser.add_argument('--max-robots', type=int, default=32, help='stop the robot count there')
    parser.add_argument('--write', metavar='FILE',
                        help='also write the report as a Markdown page (docs/benchmarks.md)')
    args = parser.parse_args(argv)
    command = ' '.join(['python3 -m my_gurdy_description.bench.speed'] + list(
        sys.argv[1:] if argv is None else argv))
    with markdown.written(args.write, 'Speed benchmarks', command):
        return _measure(args)


def _measure(args):
    window = 4.0 if args.quick else 10.0
    runs = max(1, args.runs)
    from ..tools import ros_master
    from . import launch as bench_launch
    from . import stepping as bench_sim
    os.environ.pop('ROS_MASTER_URI', None)   # always a private master
    import logging
    logging.basicConfig(level=logging.ERROR)

    print('1. raw pybullet stepping and the ROS-free loop with 6 PIDs (this process), %d runs'
          % runs, flush=True)
    sims = [bench_sim.measure(steps=10000 if args.quick else 20000) for _ in range(runs)]
    dt = sims[0]['time_step']
    raw = _spread([r['raw'] * dt for r in sims])[0]
    raw_cpu = _spread([r['raw_cpu'] * dt for r in sims])[0]
    loop_wall = [r['loop'] / r['raw'] for r in sims]
    loop_cpu = [r['loop_cpu'] / r['raw_cpu'] for r in sims]
    calls_cpu = [r['calls_cpu'] / r['raw_cpu'] for r in sims]
    print('   raw %.1f x real time (%.1f sim s per CPU s); loop / raw: %s, %s'
          % (raw, raw_cpu, _ratio('wall', loop_wall), _ratio('CPU', loop_cpu, GOALS['loop_vs_raw'])),
          flush=True)
    print('   the pybullet calls alone (a torque write, a step and a joint read, no Python '
          'between): / raw %s' % _ratio('CPU', calls_cpu), flush=True)
    print('1b. robots in one world, ROS-free (each with its controller manager): aggregate '
          'robot-sim-s per wall s / raw single-robot stepping (goal >= %.1f at every N)'
          % GOALS['scale'], flush=True)
    from ..resources import artifacts_dir
    counts = (1, 2, 4, 8) if args.quick else (1, 2, 4, 8, 16, 32)
    rows = bench_sim.scale(counts, robot_steps=4000 if args.quick else 8000)
    print('   plot: %s' % bench_sim.plot_scale(rows, artifacts_dir('bench_scale.png')), flush=True)
    worst_scale = min(r['loop'] / r['raw1'] for r in rows)

    with ros_master.ensure():
        import rospy
        rospy.init_node('gurdy_bench', disable_signals=True)

        print('2. launch: roslaunch spawn_gurdy.launch -> first joint_states, controllers running',
              flush=True)
        timed = bench_launch.measure(repeat=2 if args.quick else runs)
        for line in bench_launch.report(timed):
            print(line, flush=True)

        print('3. real time (real_time_factor 1), one Gurdy, all ROS I/O on, %d windows of %g s'
              % (runs, window), flush=True)
        launch_s, launch = first_joint_states()
        clock = ClockWatch()
        time.sleep(2.0)
        server = _server_process(launch)
        import threading
        rtfs, cpu_x, cpus, physics = [], [], [], []
        for _ in range(runs):
            paced = []
            worker = threading.Thread(target=lambda: paced.append(bench_sim.paced_physics(window)))
            worker.start()             # the physics alone, paced the same way, meanwhile
            rtf, cpu, _ = _server_cpu_and_clock(clock, server, window)
            worker.join()
            rtfs.append(rtf)
            cpus.append(cpu)
            physics.append(paced[0])
            cpu_x.append(cpu / paced[0])
        _stop(launch)
        print('   real-time factor %.3f (%.3f-%.3f; goal 1.00 +- 0.01); server CPU %.1f%% of one '
              "core (%.1f-%.1f), the physics' own %.1f%% (bare stepping paced the same way; "
              'flat out it would be %.1f%%): %s'
              % ((_spread(rtfs)[0],) + _spread(rtfs)[1:] + (_spread(cpus)[0],) + _spread(cpus)[1:]
                 + (_spread(physics)[0], 100.0 / raw_cpu,
                    _ratio('server / physics', cpu_x, GOALS['cpu_x'], at_most=True))), flush=True)

        print('4. fast mode (real_time_factor 0), one Gurdy, all ROS I/O on, %d windows of %g s'
              % (runs, window / 2), flush=True)
        from sensor_msgs.msg import Imu, JointState
        from std_srvs.srv import Empty
        subs = [rospy.Subscriber('/gurdy/joint_states', JointState, lambda m: None),
                rospy.Subscriber('/gurdy/imu/data', Imu, lambda m: None)]
        fast = _launch('spawn_gurdy.launch', 'real_time_factor:=0')
        rospy.wait_for_message('/gurdy/joint_states', JointState, timeout=60)
        pause = rospy.ServiceProxy('/gazebo/pause_physics', Empty)
        unpause = rospy.ServiceProxy('/gazebo/unpause_physics', Empty)
        time.sleep(1.0)
        server = _server_process(fast)
        fast_rtfs, fast_wall, fast_cpu = [], [], []
        for _ in range(runs):
            fast_rtf, _, cpu_s = _server_cpu_and_clock(clock, server, window / 2)
            pause()
            turn = bench_sim.measure(steps=5000, repeat=2)
            unpause()
            time.sleep(0.5)
            fast_rtfs.append(fast_rtf)
            fast_wall.append(fast_rtf / (turn['raw'] * dt))
            fast_cpu.append(fast_rtf * (window / 2) / cpu_s / (turn['raw_cpu'] * dt))
        _stop(fast)
        for s in subs:
            s.unregister()
        print('   %.1f x real time (%.1f-%.1f); fast / raw stepping (raw timed after each window, '
              'the server paused): %s, %s (sim s per server CPU s / per raw CPU s)'
              % ((_spread(fast_rtfs)[0],) + _spread(fast_rtfs)[1:]
                 + (_ratio('wall', fast_wall), _ratio('CPU', fast_cpu, GOALS['fast_vs_raw']))),
              flush=True)
        clock.close()

        print('5. robots in one world at real time (each with its 7 controllers)', flush=True)
        robots = robots_at_real_time(args.max_robots, window / 2)
        best = max([n for n, r in robots if r >= 0.99] or [0])
        print('   %d robots keep real time (goal >= %d)' % (best, GOALS['robots']), flush=True)

        from . import camera as bench_camera
        print(bench_camera.header(runs, window), flush=True)
        cam = bench_camera.measure(runs, window)
        for line in bench_camera.report(cam):
            print(line, flush=True)
    print()
    print('summary: raw %.1fx | calls/raw %.2f | loop/raw %.2f (CPU; wall %.2f) | '
          'fast/raw %.2f (CPU; wall %.2f) | '
          'scale (worst N) %.2f | rtf %.3f | server CPU %.1fx the physics | launch %.2f s | '
          'robots at real time %d | camera subscribed: rtf %.3f, %.1f images/s'
          % (raw, _spread(calls_cpu)[0], _spread(loop_cpu)[0], _spread(loop_wall)[0],
             _spread(fast_cpu)[0],
             _spread(fast_wall)[0], worst_scale, _spread(rtfs)[0], _spread(cpu_x)[0],
             timed['new']['ready'], best, _spread(cam['cam'])[0],
             _spread(cam['hz'])[0]))
    return 0


if __name__ == '__main__':
    sys.exit(main())
