"""The ROS etc folder env.sh points ROS_ETC_DIR at (made by `make setup`).

    python3 -m my_gurdy_description.tools.etc_ros OUT_DIR

roslaunch loads $ROS_ETC_DIR/roscore.xml (default /etc/ros) for every launch, even with a
master running, and Debian's sets /rosversion and /rosdistro with `command="rosversion ..."`:
two Python processes (~0.15 s) before any node of the launch starts. OUT_DIR gets the same
roscore.xml with each command's output captured once, now, in a file of its own read with
`textfile=` (the parameter keeps the command's exact output, newline included), and a link to
every other entry of the system's folder (python_logging.conf, ...).
`python3 -m my_gurdy_description.bench.launch` times roslaunch with it.
"""
import os
import shlex
import subprocess
import sys
import xml.etree.ElementTree as ET

from ..errors import GurdyError


SYSTEM_ETC_ROS = '/etc/ros'        # what roslaunch reads without env.sh's ROS_ETC_DIR


def _roscore_source(etc):
    path = os.path.join(etc, 'roscore.xml')
    if os.path.isfile(path):
        return path
    import rospkg
    return os.path.join(rospkg.RosPack().get_path('roslaunch'), 'resources', 'roscore.xml')


def build(out_dir, etc=None, run=None):
    """Write OUT_DIR (see the module docstring); returns the roscore.xml written. GurdyError when
    a parameter's command fails."""
    etc = etc or SYSTEM_ETC_ROS
    run = run or (lambda argv: subprocess.run(argv, capture_output=True, timeout=60))
    os.makedirs(out_dir, exist_ok=True)
    tree = ET.parse(_roscore_source(etc))
    for n, param in enumerate(tree.iter('param')):
        command = param.attrib.pop('command', None)
        if command is None:
            continue
        done = run(shlex.split(command))
        if done.returncode != 0:
            raise GurdyError('roscore.xml: %r failed: %s'
                             % (command, done.stderr.decode(errors='replace').strip()))
        path = os.path.join(out_dir, 'param%d-%s' % (n, param.get('name', 'value').strip('/')
                                                       .replace('/', '_')))
        with open(path, 'wb') as f:
            f.write(done.stdout)
        param.set('textfile', path)
    if os.path.isdir(etc):
        for name in os.listdir(etc):
            link = os.path.join(out_dir, name)
            if name != 'roscore.xml' and not os.path.lexists(link):
                os.symlink(os.path.join(etc, name), link)
    roscore = os.path.join(out_dir, 'roscore.xml')
    tree.write(roscore + '.new', encoding='unicode')
    os.replace(roscore + '.new', roscore)
    return roscore


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 1:
        print('usage: python3 -m my_gurdy_description.tools.etc_ros OUT_DIR', file=sys.stderr)
        return 2
    try:
        build(argv[0])
    except (GurdyError, OSError, ET.ParseError) as exc:
        print('etc_ros: %s' % exc, file=sys.stderr)
        return 1
    return 0


if __name__ == '__main__':
    sys.exit(main())
