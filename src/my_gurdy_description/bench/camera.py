"""Benchmark: the real-time factor with a subscribed 640x480 ~30 Hz camera, against the same run's
factor without a subscriber, and the images per sim second the camera publishes.

    python3 -m my_gurdy_description.bench.camera [--runs N] [--window S]

roslaunch spawn_gurdy.launch camera_arm:=true (real time, a private master) with the description's
camera made 640x480 at 30 Hz (at the 1 ms step, a frame at the first step at or after each due
time, as Gazebo's sensors). Per run: a window with nobody on the camera's topics (baseline), then one
with a subscriber on image_raw: the real-time factor of each (sim s per wall s of /clock), the
images received per sim second (by their stamps) and the CPU of the server and of its camera
processes (sensors/camera_worker.py). Medians over the runs, the spread (min-max) beside them.
"""
import argparse
import os
import re
import sys
import tempfile
import time

from . import speed
from ..sensors.camera_worker import WORKER_NICE

GOAL_RTF = 0.9                  # the factor with the camera subscribed
SIZE = (640, 480)
RATE = 30.0                     # Hz
IMAGE_TOPIC = '/gurdy/camera/image_raw'


def camera_urdf(path):
    """Gurdy with the camera arm, its camera SIZE at RATE, written to path."""
    from ..description.generate import run_xacro
    from ..resources import resource
    text = run_xacro(resource('urdf', 'gurdy.urdf.xacro'), {'camera_arm': 'true'})
    rate = repr(RATE)
    sensor = re.search(r'<sensor [^>]*type="camera".*?</sensor>', text, re.S).group(0)
    changed = sensor
    for tag, value in (('width', SIZE[0]), ('height', SIZE[1]), ('update_rate', rate),
                       ('updateRate', rate)):
        changed = re.sub(r'<%s>[^<]*</%s>' % (tag, tag), '<%s>%s</%s>' % (tag, value, tag),
                         changed)
    with open(path, 'w') as f:
        f.write(text.replace(sensor, changed))
    return float(rate)


class Images:
    """Stamps of the images received on IMAGE_TOPIC while subscribed."""

    def __init__(self):
        import rospy
        from sensor_msgs.msg import Image
        self.stamps = []
        self.sub = rospy.Subscriber(IMAGE_TOPIC, Image, self._cb, queue_size=1,
                                    buff_size=1 << 24)

    def _cb(self, msg):
        self.stamps.append(msg.header.stamp.to_sec())

    def wait_first(self, timeout=60.0):
        deadline = time.monotonic() + timeout
        while not self.stamps and time.monotonic() < deadline:
            time.sleep(0.05)
        if not self.stamps:
            raise RuntimeError('no image on %s within %.0f s' % (IMAGE_TOPIC, timeout))

    def close(self):
        self.sub.unregister()


def _cpu(proc):
    times = proc.cpu_times()
    return times.user + times.system


def _workers(server):
    return [child for child in server.children()
            if 'my_gurdy_description.sensors.camera_worker' in child.cmdline()]


def measure(runs, window):
    """{'rate': requested Hz, 'base': [factor], 'cam': [factor], 'hz': [images per sim s],
    'base_cpu', 'server_cpu': [% of a core, the server without / with the subscriber],
    'worker_cpu': [% of a core, all its camera processes], 'frame_cpu': [their ms per image],
    'processes': how many} (rospy initialised)."""
    out = {'base': [], 'base_cpu': [], 'cam': [], 'hz': [], 'server_cpu': [], 'worker_cpu': [],
           'frame_cpu': []}
    path = os.path.join(tempfile.gettempdir(), 'gurdy_bench_camera_%d.urdf' % os.getpid())
    out['rate'] = camera_urdf(path)
    launch = speed._launch('spawn_gurdy.launch', 'camera_arm:=true', 'model:=' + path)
    try:
        import rospy
        from sensor_msgs.msg import JointState
        rospy.wait_for_message('/gurdy/joint_states', JointState, timeout=60)
        clock = speed.ClockWatch()
        time.sleep(2.0)
        server = speed._server_process(launch)
        for _ in range(runs):
            rtf, cpu = clock.rate(window, server)
            out['base'].append(rtf)
            out['base_cpu'].append(cpu)
            images = Images()
            images.wait_first()
            time.sleep(1.0)                            # the camera process has started
            workers = _workers(server)
            c0, w0 = _cpu(server), sum(map(_cpu, workers))
            s0, t0 = clock.sim, time.perf_counter()
            rtf, _ = clock.rate(window)
            s1, t1 = clock.sim, time.perf_counter()
            c1, w1 = _cpu(server), sum(map(_cpu, workers))
            images.close()
            out['cam'].append(rtf)
            count = sum(1 for s in images.stamps if s0 < s <= s1)
            out['hz'].append(count / (s1 - s0))
            out['frame_cpu'].append(1e3 * (w1 - w0) / max(1, count))
            out['server_cpu'].append(100.0 * (c1 - c0) / (t1 - t0))
            out['worker_cpu'].append(100.0 * (w1 - w0) / (t1 - t0))
            out['processes'] = len(workers)
            time.sleep(1.0)                            # the server sees the subscriber gone
        clock.close()
    finally:
        speed._stop(launch)
        os.remove(path)
    return out


def report(out):
    med = lambda key: speed._spread(out[key])
    ratio = [c / b for c, b in zip(out['cam'], out['base'])]
    lines = [
        '   real-time factor without a subscriber %.3f (%.3f-%.3f), with %s subscribed %.3f '
        '(%.3f-%.3f; goal >= %.1f); %s'
        % (med('base') + (IMAGE_TOPIC,) + med('cam') + (GOAL_RTF,
           speed._ratio('with / without', ratio))),
        '   images %.1f per sim s (%.1f-%.1f) of %.1f requested; CPU: server %.0f%% of a core '
        '(%.0f%% without the subscriber), its %d camera processes %.0f%% (at nice +%d; the '
        'machine\'s load average %.1f)'
        % (med('hz') + (out['rate'], med('server_cpu')[0], med('base_cpu')[0], out['processes'],
                        med('worker_cpu')[0], WORKER_NICE, os.getloadavg()[0])),
        '   an image costs its process %.0f ms of CPU (%.0f-%.0f): %d processes with a core each '
        'would render %.0f a second'
        % (med('frame_cpu') + (out['processes'], out['processes'] * 1e3 / med('frame_cpu')[0]))]
    return lines


def header(runs, window):
    return ('6. a subscribed camera, %dx%d at %.1f Hz, real time, one Gurdy, %d windows of %g s '
            'each without and with the subscriber' % (SIZE + (RATE,
                                                      runs, window)))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('--runs', type=int, default=3, help='windows of each kind')
    parser.add_argument('--window', type=float, default=10.0, help='s of wall time per window')
    args = parser.parse_args(argv)
    from ..tools import ros_master
    os.environ.pop('ROS_MASTER_URI', None)   # always a private master
    with ros_master.ensure():
        import rospy
        rospy.init_node('gurdy_bench', disable_signals=True)
        print(header(args.runs, args.window), flush=True)
        for line in report(measure(max(1, args.runs), args.window)):
            print(line, flush=True)
    return 0


if __name__ == '__main__':
    sys.exit(main())
