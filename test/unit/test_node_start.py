"""ros_util.init_node: a node is registered with the master when it returns, and rospy's wait
for that registration polls every REGISTRATION_POLL s, not every 0.1 s (private master)."""
import json
import os
import subprocess
import sys
import time

from my_gurdy_description import ros_util
from my_gurdy_description.tools import ros_master

from repo_paths import ROOT

NODE = r'''
import json, sys, time
import rosgraph, rospy
from rospy.impl import init as rospy_init
from my_gurdy_description.ros_util import init_node

waits, real_sleep = [], time.sleep


def sleep(seconds):          # records the sleeps made on behalf of rospy's start_node
    frame = sys._getframe(1)
    while frame is not None:
        if frame.f_code.co_name == 'start_node' and frame.f_code.co_filename == rospy_init.__file__:
            waits.append(seconds)
            break
        frame = frame.f_back
    real_sleep(seconds)


time.sleep = sleep
init_node('probe_node', disable_signals=True)
uri = rosgraph.Master('/probe').lookupNode('/probe_node')
print(json.dumps({'registered': uri == rospy.get_node_uri(), 'waits': waits,
                  'time_restored': rospy_init.time is time}))
rospy.signal_shutdown('done')
'''


def test_init_node_registers_and_polls_quickly():
    with ros_master.ensure(private=True):
        env = dict(os.environ, PYTHONPATH=os.pathsep.join(
            [os.path.join(ROOT, 'src'), os.environ.get('PYTHONPATH', '')]))
        proc = subprocess.run([sys.executable, '-c', NODE], capture_output=True, text=True,
                              timeout=60, env=env)
    assert proc.returncode == 0, proc.stderr
    result = json.loads(proc.stdout.strip().splitlines()[-1])
    assert result['registered'] and result['time_restored']
    assert max(result['waits'], default=0.0) <= ros_util.REGISTRATION_POLL


def test_the_quick_poll_caps_sleeps_only(monkeypatch):
    slept = []
    monkeypatch.setattr(time, 'sleep', slept.append)
    poll = ros_util._QuickRegistrationPoll()
    poll.sleep(0.1)                      # rospy's registration wait: one short poll instead
    poll.sleep(0.00001)                  # its wait for the XML-RPC server: as it was
    assert slept == [ros_util.REGISTRATION_POLL, 0.00001]
    assert poll.time is time.time and poll.monotonic is time.monotonic
