"""ros_util.init_node: a node is registered with the master when it returns, through rospy's own
init_node (nothing of rospy patched), and rospy's shutdown race is kept out of its log."""
import json
import os
import subprocess
import sys

from my_gurdy_description.tools import ros_master

from repo_paths import ROOT

NODE = r'''
import json, logging, time
import rosgraph, rospy
from rospy.impl import init as rospy_init
from my_gurdy_description.ros_util import init_node

init_node('probe_node', disable_signals=True)
uri = rosgraph.Master('/probe').lookupNode('/probe_node')
filters = [type(f).__name__ for f in logging.getLogger('rospy.internal').filters]
print(json.dumps({'registered': uri == rospy.get_node_uri(), 'filters': filters,
                  'rospy_time': rospy_init.time is time}))
rospy.signal_shutdown('done')
'''


def test_init_node_registers_with_rospy_untouched():
    with ros_master.ensure(private=True):
        env = dict(os.environ, PYTHONPATH=os.pathsep.join(
            [os.path.join(ROOT, 'src'), os.environ.get('PYTHONPATH', '')]))
        proc = subprocess.run([sys.executable, '-c', NODE], capture_output=True, text=True,
                              timeout=60, env=env)
    assert proc.returncode == 0, proc.stderr
    result = json.loads(proc.stdout.strip().splitlines()[-1])
    assert result['registered'] and result['rospy_time']
    assert result['filters'] == ['_ShutdownRace']
