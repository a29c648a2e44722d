"""Recording a live run as a rosbag with `rosbag record` (the program a user runs), started and
stopped from Python: `BagRecorder(path, topics).start()` returns once the recorder has
subscribed to every topic and opened its bag (`<path>.active`, which its writer thread opens
after subscribing); `stop()` ends it (SIGINT, as Ctrl-C) and waits for the bag to close: until
every process of the recorder has ended, since `rosbag` leaves the writing to a child `record`
process that renames `<path>.active` to `<path>` after the `rosbag` process itself has exited.

`demo_topics(ns, joints)` are the topics `make demo` keeps: /clock, <ns>/joint_states,
<ns>/imu/data, <ns>/odom, the commands of the joints' position controllers, /tf, /tf_static.
"""
import os
import signal
import subprocess
import time

import rosgraph

from ..errors import GurdyError

NODE = 'demo_rosbag_record'


def demo_topics(namespace, joints):
    ns = '/' + namespace.strip('/')
    return (['/clock', ns + '/joint_states', ns + '/imu/data', ns + '/odom', '/tf', '/tf_static']
            + ['%s/%s_position_controller/command' % (ns, j) for j in joints])


class BagRecorder:
    def __init__(self, path, topics, node=NODE, log=None):
        self.path, self.topics, self.node = path, list(topics), '/' + node
        self.log = log
        self.proc = None

    def start(self, timeout=30.0):
        if os.path.exists(self.path):
            os.remove(self.path)
        self.proc = subprocess.Popen(
            ['rosbag', 'record', '-O', self.path, '__name:=' + self.node.lstrip('/')]
            + self.topics, stdout=self.log or subprocess.DEVNULL, stderr=subprocess.STDOUT,
            start_new_session=True)
        master = rosgraph.Master('/demo')
        deadline = time.monotonic() + timeout
        while True:
            if self.proc.poll() is not None:
                raise GurdyError('rosbag record exited (%d) before recording%s' % (
                    self.proc.returncode, self._last_words()))
            _, subscribers, _ = master.getSystemState()
            subscribed = {topic for topic, nodes in subscribers if self.node in nodes}
            opened = os.path.exists(self.path + '.active')
            if subscribed >= set(self.topics) and opened:
                return self
            if time.monotonic() > deadline:
                self.stop()
                missing = sorted(set(self.topics) - subscribed)
                raise GurdyError('rosbag record did not %s within %.0f s' % (
                    'subscribe to ' + ', '.join(missing) if missing else 'open ' + self.path
                    + '.active', timeout))
            time.sleep(0.05)

    def _last_words(self):
        """': <the last line rosbag wrote to its log>', or '' (no log, or nothing in it)."""
        name = getattr(self.log, 'name', None)
        if not isinstance(name, str):
            return ''
        try:
            self.log.flush()
            with open(name, errors='replace') as f:
                lines = [line.strip() for line in f if line.strip()]
        except OSError:
            return ''
        return ': %s (%s)' % (lines[-1], name) if lines else ''

    def stop(self, timeout=30.0):
        """End the recording; the path of the closed bag."""
        if self.proc is None:
            return self.path
        group = self.proc.pid
        if self.proc.poll() is None:
            os.killpg(group, signal.SIGINT)
        deadline = time.monotonic() + timeout
        while _group_alive(group):
            if time.monotonic() > deadline:
                os.killpg(group, signal.SIGKILL)
                break
            if self.proc.poll() is None:
                try:
                    self.proc.wait(0.05)
                except subprocess.TimeoutExpired:
                    pass
            else:
                time.sleep(0.05)
        self.proc.wait()
        self.proc = None
        if not os.path.exists(self.path):
            raise GurdyError('rosbag record left no %s' % self.path)
        return self.path


def _group_alive(group):
    """Is a process of the process group `group` still running (not a zombie waiting for
    whoever reaps it: the `record` child is left to init when `rosbag` exits first)?"""
    for entry in os.listdir('/proc'):
        if not entry.isdigit():
            continue
        try:
            with open('/proc/%s/stat' % entry) as f:
                fields = f.read().rsplit(')', 1)[1].split()
        except OSError:
            continue
        if int(fields[2]) == group and fields[0] != 'Z':
            return True
    return False
