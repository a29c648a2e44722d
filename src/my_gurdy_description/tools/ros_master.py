"""A ROS master for tools that launch things: the one ROS_MASTER_URI names if it answers, else a
private one on a free loopback port (ROS_MASTER_URI / ROS_IP set in os.environ while it runs).
"""
import contextlib
import os
import socket
import subprocess
import time
import xmlrpc.client

from my_gurdy_description.errors import GurdyError


def answers(uri, timeout=1.0):
    """True when a ROS master at ``uri`` answers getSystemState."""
    previous = socket.getdefaulttimeout()
    socket.setdefaulttimeout(timeout)
    try:
        code, _, _ = xmlrpc.client.ServerProxy(uri).getSystemState('/gurdy_probe')
        return code == 1
    except (OSError, xmlrpc.client.Error):
        return False
    finally:
        socket.setdefaulttimeout(previous)


def free_port():
    """A TCP port on 127.0.0.1 that nothing listens on right now."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as probe:
        probe.bind(('127.0.0.1', 0))
        return probe.getsockname()[1]


@contextlib.contextmanager
def ensure(timeout=20.0, private=False):
    """Yield the master URI: the running one, or a private ``rosmaster --core`` stopped on exit
    (always a private one with `private`: for tools that kill and restart nodes)."""
    uri = os.environ.get('ROS_MASTER_URI')
    if uri and answers(uri) and not private:
        yield uri
        return
    saved = {key: os.environ.get(key) for key in ('ROS_MASTER_URI', 'ROS_IP', 'ROS_HOSTNAME')}
    port = free_port()
    uri = 'http://127.0.0.1:%d' % port
    os.environ.update(ROS_MASTER_URI=uri, ROS_IP='127.0.0.1')
    os.environ.pop('ROS_HOSTNAME', None)
    master = subprocess.Popen(['rosmaster', '--core', '-p', str(port)],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        _wait_until_answering(uri, master, timeout)
        yield uri
    finally:
        master.terminate()
        try:
            master.wait(timeout=10)
        except subprocess.TimeoutExpired:
            master.kill()
            master.wait()
        for key, value in saved.items():
            if value is None:
                os.environ.pop(key, None)
            else:
                os.environ[key] = value


def _wait_until_answering(uri, master, timeout):
    deadline = time.monotonic() + timeout
    while not answers(uri):
        if master.poll() is not None:
            raise GurdyError('rosmaster exited with code %d' % master.returncode)
        if time.monotonic() > deadline:
            raise GurdyError('rosmaster at %s did not answer within %.0f s' % (uri, timeout))
        time.sleep(0.2)
