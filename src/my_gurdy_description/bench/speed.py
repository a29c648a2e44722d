"""`make bench`: the simulator's speed goals, measured in one run, printed as ratios.

    python3 -m my_gurdy_description.bench.speed [--quick] [--max-robots N]

  1. raw pybullet stepping of Gurdy in this process (bench.stepping: raw / loop)
  2. fast mode (real_time_factor 0), one Gurdy, all ROS I/O on (controllers, joint_states,
     IMU, /clock, robot_state_publisher, subscribers): sim s per wall s, and ratio to raw
  3. real-time mode: achieved real-time factor and the server's CPU share of one core
  4. roslaunch spawn_gurdy.launch -> first /gurdy/joint_states with every controller running
  5. robots in one world at real time: the most robots (each with its controllers) that keep
     the real-time factor >= 0.99
Everything runs on a private ROS master on a free loopback port.
"""
import argparse
import os
import signal
import subprocess
import sys
import time

GOALS = {'fast_vs_raw': 0.8, 'loop_vs_raw': 0.9, 'scale': 0.7, 'fast_rtf': 25.0,
         'rtf': (0.99, 1.01), 'cpu_x': 2.0, 'launch_s': 3.0, 'robots': 16}


def _launch(*args):
    """roslaunch my_gurdy_description <args> in its own process group (killed by _stop)."""
    return subprocess.Popen(['roslaunch', 'my_gurdy_description'] + list(args),
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)


def _stop(proc):
    if proc.poll() is None:
        os.killpg(proc.pid, signal.SIGINT)
        try:
            proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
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
    from controller_manager_msgs.srv import ListControllers
    from sensor_msgs.msg import JointState
    got = []
    sub = rospy.Subscriber('/gurdy/joint_states', JointState, lambda m: got.append(time.perf_counter()))
    t0 = time.perf_counter()
    launch = _launch('spawn_gurdy.launch')
    deadline = t0 + timeout
    while time.perf_counter() < deadline:
        if got:
            try:
                states = rospy.ServiceProxy('/gurdy/controller_manager/list_controllers',
                                            ListControllers)().controller
            except rospy.ServiceException:
                states = []
            if len(states) == 7 and all(c.state == 'running' for c in states):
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
                r = spawn(ns, urdf, '/' + ns, pose, '')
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


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('--quick', action='store_true', help='shorter measuring windows')
    parser.add_argument('--max-robots', type=int, default=32, help='stop the robot count there')
    args = parser.parse_args(argv)
    window = 4.0 if args.quick else 10.0
    from ..tools import ros_master
    from . import stepping as bench_sim
    os.environ.pop('ROS_MASTER_URI', None)   # always a private master
    import logging
    logging.basicConfig(level=logging.ERROR)

    print('1. raw pybullet stepping (this process)', flush=True)
    sim = bench_sim.measure(steps=10000 if args.quick else 20000)
    dt = sim['time_step']
    raw = sim['raw'] * dt
    print('   raw %.1f x real time (%.0f steps/s); ROS-free loop with 6 PIDs %.1f x (%.2f of raw, '
          'goal >= %.1f)' % (raw, sim['raw'], sim['loop'] * dt, sim['loop'] / sim['raw'],
                            GOALS['loop_vs_raw']), flush=True)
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
        launch_s, launch = first_joint_states()
        print('   %.2f s wall (goal <= %.1f s)' % (launch_s, GOALS['launch_s']), flush=True)

        print('3. real time (real_time_factor 1), one Gurdy, all ROS I/O on', flush=True)
        clock = ClockWatch()
        rtf, cpu = clock.rate(window * 2, _server_process(launch))
        physics_cpu = 100.0 / raw     # % of a core the physics alone takes at real time
        print('   real-time factor %.3f (goal 1.00 +- 0.01), server CPU %.0f%% of one core = %.1fx '
              "the physics' own %.1f%% (raw stepping at real time; goal <= %.0fx)"
              % (rtf, cpu, cpu / physics_cpu, physics_cpu, GOALS['cpu_x']), flush=True)
        _stop(launch)

        print('4. fast mode (real_time_factor 0), one Gurdy, all ROS I/O on', flush=True)
        from sensor_msgs.msg import Imu, JointState
        subs = [rospy.Subscriber('/gurdy/joint_states', JointState, lambda m: None),
                rospy.Subscriber('/gurdy/imu/data', Imu, lambda m: None)]
        fast = _launch('spawn_gurdy.launch', 'real_time_factor:=0')
        rospy.wait_for_message('/gurdy/joint_states', JointState, timeout=60)
        time.sleep(1.0)
        fast_rtf, fast_cpu = clock.rate(window, _server_process(fast))
        _stop(fast)
        for s in subs:
            s.unregister()
        print('   %.1f x real time (goal >= %.0f x), %.2f of raw stepping (goal >= %.2f)'
              % (fast_rtf, GOALS['fast_rtf'], fast_rtf / raw, GOALS['fast_vs_raw']), flush=True)
        clock.close()

        print('5. robots in one world at real time (each with its 7 controllers)', flush=True)
        robots = robots_at_real_time(args.max_robots, window / 2)
        best = max([n for n, r in robots if r >= 0.99] or [0])
        print('   %d robots keep real time (goal >= %d)' % (best, GOALS['robots']), flush=True)
    print()
    print('summary: raw %.1fx | loop/raw %.2f | fast/raw %.2f | scale (worst N) %.2f | rtf %.3f | '
          'cpu %.1fx physics | launch %.2f s | robots at real time %d'
          % (raw, sim['loop'] / sim['raw'], fast_rtf / raw, worst_scale, rtf, cpu / physics_cpu,
             launch_s, best))
    return 0


if __name__ == '__main__':
    sys.exit(main())
