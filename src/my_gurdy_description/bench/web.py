"""The browser view's speed: frames per second the page draws and how far behind the simulation
the picture is, in headless Chromium (Debian's, software rendering: no GPU here), at real time.

    python3 -m my_gurdy_description.bench.web [--seconds 10] [--size 960x720] [--gpu]
        [--page-options '?scale=1']

spawn_gurdy.launch web:=true on a private master, the legs commanded back and forth so the
robot moves; the page open in web/driver/browser.cjs's Chromium. Printed in one run: the page's
frame rate beside the frame rate the same browser gives an empty page (its ceiling here), the
latency (wall time a frame is drawn minus the wall time the server read the state it shows:
mean, p95, max), the states received per second, the browser's CPU time per frame drawn (all its
processes), and the simulation's real-time factor with the page open beside the one without it.
"""
import argparse
import os
import sys
import threading
import time

from my_gurdy_description.errors import GurdyError
from my_gurdy_description.resources import artifacts_dir
from my_gurdy_description.tools import launching, ros_master, screenshot

GOAL_FPS, GOAL_LATENCY_MS = 30.0, 100.0
LEGS = ['head_upperlegM%d_joint' % n for n in (1, 2, 3)]


def say(text):
    print('bench_web: %s' % text, flush=True)


def sim_time():
    import rospy
    from gazebo_msgs.srv import GetWorldProperties
    return rospy.ServiceProxy('/gazebo/get_world_properties', GetWorldProperties)().sim_time


def real_time_factor(seconds):
    w0, t0 = time.monotonic(), sim_time()
    time.sleep(seconds)
    return (sim_time() - t0) / (time.monotonic() - w0)


def swing_legs(stop):
    """Command the upper legs between two angles every second of wall time until `stop`."""
    import rospy
    from std_msgs.msg import Float64
    pubs = [rospy.Publisher('/gurdy/%s_position_controller/command' % j, Float64, queue_size=1)
            for j in LEGS]
    angle = -0.8
    while not stop.wait(1.0):
        for pub in pubs:
            pub.publish(angle)
        angle = -0.2 if angle < -0.5 else -0.8


def cpu_seconds(pid):
    """CPU time (user + system) of a process and all its children: the browser's."""
    import psutil
    root, total = psutil.Process(pid), 0.0
    for proc in [root] + root.children(recursive=True):
        try:
            t = proc.cpu_times()
            total += t.user + t.system
        except psutil.Error:
            pass
    return total


def measure(seconds, size, disable_gpu, query=''):
    import rospy
    from my_gurdy_description.web.browser import Browser
    log_path = artifacts_dir('bench_web.log')
    os.makedirs(os.path.dirname(log_path), exist_ok=True)
    os.environ.pop('ROS_MASTER_URI', None)                  # always a private master
    with ros_master.ensure() as uri:
        say('private ROS master at %s' % uri)
        sim = launching.start_launch('spawn_gurdy.launch', ['web:=true', 'web_port:=0'], log_path, say)
        stop = threading.Event()
        try:
            launching.wait_sim_time_param(sim, log_path)
            rospy.init_node('gurdy_web_bench', disable_signals=True)
            launching.wait_ready(sim, log_path, say=say)
            url = rospy.get_param('/gazebo/web_url')
            threading.Thread(target=swing_legs, args=(stop,), daemon=True).start()
            rtf_without = real_time_factor(min(seconds, 5.0))
            with Browser(disable_gpu=disable_gpu) as browser:
                version = browser.open('about:blank', *size)
                empty_fps = browser.frame_rate(3.0)
                browser.goto(url + query)
                browser.wait('window.gurdyView && gurdyView.ready', timeout=60)
                time.sleep(1.0)
                cpu0 = cpu_seconds(browser.proc.pid)
                browser.eval('gurdyView.resetStats()')
                rtf_with = real_time_factor(seconds)
                stats = browser.eval('gurdyView.stats()')
                cpu = cpu_seconds(browser.proc.pid) - cpu0
            return dict(stats, chromium=version, empty_fps=empty_fps, rtf_with=rtf_with, cpu=cpu,
                        rtf_without=rtf_without, size=size, disable_gpu=disable_gpu)
        finally:
            stop.set()
            rospy.signal_shutdown('bench done')
            screenshot.stop_process_group(sim)


def report(r):
    lat = r['latency_ms']
    lines = [
        'chromium %s headless%s, %dx%d, WebGL renderer %s, antialias %s, drawn at %.2f of the '
        'resolution' % (r['chromium'], ' --disable-gpu' if r['disable_gpu'] else '', r['size'][0],
                        r['size'][1], r['renderer'], 'on' if r['antialias'] else 'off', r['scale']),
        'page %.1f fps (an empty page: %.1f frames/s in the same browser) over %.1f s; %.0f states/s received'
        % (r['fps'], r['empty_fps'], r['seconds'], r['states_per_s']),
        "the browser's CPU: %.1f ms per frame drawn, %.2f cores"
        % (1000 * r['cpu'] / max(1, r['frames']), r['cpu'] / r['seconds']),
        'behind the sim: mean %.0f ms, p50 %.0f ms, p95 %.0f ms, max %.0f ms (%d frames)'
        % (lat['mean'], lat['p50'], lat['p95'], lat['max'], lat['n']),
        'simulation real-time factor with the page open %.3f, without %.3f' % (r['rtf_with'], r['rtf_without']),
        'goals: >= %.0f fps: %s; <= %.0f ms behind (mean): %s' % (
            GOAL_FPS, 'yes' if r['fps'] >= GOAL_FPS else 'no',
            GOAL_LATENCY_MS, 'yes' if lat['mean'] <= GOAL_LATENCY_MS else 'no'),
    ]
    return lines


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--seconds', type=float, default=10.0, help='wall s measured')
    parser.add_argument('--size', default='960x720', help='browser viewport WxH')
    parser.add_argument('--page-options', default='', metavar='QUERY',
                        help="the page's address options, e.g. '?scale=1' (full resolution) or "
                             "'?antialias=1'")
    parser.add_argument('--gpu', action='store_true',
                        help='leave out --disable-gpu (chromium composites with SwiftShader)')
    args = parser.parse_args(argv)
    try:
        size = tuple(int(v) for v in args.size.lower().split('x'))
        if len(size) != 2 or min(size) < 100:
            raise ValueError
    except ValueError:
        print('bench_web: --size must be WxH, e.g. 960x720', file=sys.stderr)
        return 2
    try:
        result = measure(args.seconds, size, not args.gpu, args.page_options)
    except GurdyError as exc:
        print('bench_web: %s' % exc, file=sys.stderr)
        return 1
    for line in report(result):
        say(line)
    return 0


if __name__ == '__main__':
    sys.exit(main())
