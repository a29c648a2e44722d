"""Benchmark: `roslaunch my_gurdy_description spawn_gurdy.launch` to ready (the first
/gurdy/joint_states with every controller running), in parts; optionally against another copy
of the package timed in turns with it in the same run.

    python3 -m my_gurdy_description.bench.launch [--repeat N] [--baseline DIR]

The parts (wall seconds from the roslaunch command): description (robot_description set: roslaunch
has parsed the launch files and run xacro), server (/gazebo/spawn_urdf_model offered), spawned
(the robot's controller manager offered), controllers (all of them running), ready; plus the
master (rosmaster --core until it answers; the bench starts one, as a user's roscore does) and the
xacro command alone. Ready should come within READY_GOAL s. With --baseline DIR (another copy of the
package, e.g. an older version checked out beside this one: `git worktree add ../old <commit>`),
DIR's package and messages are built once in build/.bench/launch-<key> (catkin_make, Python
only) and run with this checkout's venv; each launch runs on the same private master, new and
old in turns, after one untimed launch of each; the medians count.
"""
import argparse
import hashlib
import os
import shlex
import statistics
import subprocess
import sys
import time

from ..tools.screenshot import stop_process_group

READY_GOAL = 2.0    # s from roslaunch to a robot whose controllers run
PARTS = ('description', 'server', 'spawned', 'controllers', 'ready')


def _checkout():
    """The checkout this package comes from (the devel space links its files there)."""
    from ..resources import package_root
    return os.path.dirname(os.path.realpath(os.path.join(package_root(), 'package.xml')))


def _tree_key(tree):
    """A name for the baseline's build: its folder and its packages' definitions (what the
    build makes; the Python code is used from the folder as it is)."""
    digest = hashlib.sha1(os.path.realpath(tree).encode())
    for group in ('msgs', 'compat'):
        for folder, dirs, files in sorted(os.walk(os.path.join(tree, group))):
            dirs.sort()
            for name in sorted(files):
                if name.endswith(('.msg', '.srv', '.action', '.cfg', 'package.xml',
                                  'CMakeLists.txt')):
                    with open(os.path.join(folder, name), 'rb') as f:
                        digest.update(name.encode() + f.read())
    return digest.hexdigest()[:12]


def baseline_setup(tree, root=None):
    """The `source .../setup.bash` of a catkin workspace with the package and messages of the
    folder `tree` (another copy of this package: a release unpacked, or an older version checked
    out beside this one), built once in build/.bench/ (Python messages only). GurdyError when
    the folder is not the package or the build fails."""
    from ..errors import GurdyError
    root = root or _checkout()
    tree = os.path.realpath(tree)
    if not os.path.isfile(os.path.join(tree, 'package.xml')) or \
            not os.path.isdir(os.path.join(tree, 'msgs')):
        raise GurdyError('baseline %s: not a copy of this package (no package.xml and msgs/)'
                         % tree)
    base = os.path.join(root, 'build', '.bench', 'launch-' + _tree_key(tree))
    setup = os.path.join(base, 'ws', 'devel', 'setup.bash')
    if os.path.exists(os.path.join(base, 'built')):
        return setup
    # the workspace as make setup lays it out (setup/setup.sh): the package a folder of links to
    # the tree's entries but build/, .git and compat/, whose packages go beside it with msgs/'s
    src = os.path.join(base, 'ws', 'src')
    package = os.path.join(src, 'my_gurdy_description')
    os.makedirs(package, exist_ok=True)
    links = {os.path.join(package, name): os.path.join(tree, name) for name in os.listdir(tree)
             if name not in ('build', '.git', 'compat')}
    for group in ('msgs', 'compat'):
        folder = os.path.join(tree, group)
        for name in os.listdir(folder) if os.path.isdir(folder) else ():
            if os.path.exists(os.path.join(folder, name, 'package.xml')):
                links[os.path.join(src, name)] = os.path.join(folder, name)
    for link, target in links.items():
        if not os.path.lexists(link):
            os.symlink(target, link)
    # a workspace of its own: no underlay of this checkout's
    env = {k: v for k, v in os.environ.items() if k not in ('CMAKE_PREFIX_PATH', 'ROS_PACKAGE_PATH',
                                                           'PYTHONPATH', 'LD_LIBRARY_PATH',
                                                           'PKG_CONFIG_PATH')}
    env['ROS_LANG_DISABLE'] = 'gencpp:geneus:genlisp:gennodejs'
    build = subprocess.run(['catkin_make', '-C', os.path.join(base, 'ws'), '-DCATKIN_ENABLE_TESTING=OFF',
                            '-DPYTHON_EXECUTABLE=%s' % sys.executable],
                           cwd=os.path.join(base, 'ws'), env=env, capture_output=True, text=True)
    if build.returncode != 0:
        raise GurdyError('baseline %s: catkin_make failed: %s'
                         % (tree, (build.stdout + build.stderr)[-800:]))
    open(os.path.join(base, 'built'), 'w').close()
    return setup


def _baseline_bin(setup):
    """A folder with the `xacro` command as the baseline had it (PyPI xacro's own console
    script; this checkout's venv command caches its output)."""
    folder = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(setup))), 'bin')
    os.makedirs(folder, exist_ok=True)
    script = os.path.join(folder, 'xacro')
    with open(script, 'w') as f:
        f.write('#!%s\nimport sys\nfrom xacro import main\nsys.exit(main())\n' % sys.executable)
    os.chmod(script, 0o755)
    return folder


def _launch(setup, log):
    """roslaunch spawn_gurdy.launch (in the workspace of `setup`, or this one) in its own
    process group."""
    command = 'exec roslaunch my_gurdy_description spawn_gurdy.launch'
    if setup:
        # the other workspace, this venv's interpreter (pybullet, numba), the environment of
        # then: PyPI's xacro command, setuptools' distutils shim, the system's roscore.xml
        # (a copy with its own xacro package, compat/xacro, runs that one)
        ws = os.path.dirname(os.path.dirname(setup))
        path = [os.path.dirname(sys.executable)]
        if not os.path.exists(os.path.join(ws, 'src', 'xacro')):
            path.insert(0, _baseline_bin(setup))
        command = ('unset SETUPTOOLS_USE_DISTUTILS ROS_ETC_DIR; source %s && export PATH=%s:$PATH '
                   '&& %s') % (shlex.quote(setup), ':'.join(shlex.quote(d) for d in path), command)
    return subprocess.Popen(['bash', '-c', command], stdout=log, stderr=subprocess.STDOUT,
                            start_new_session=True)


def _clear_params():
    import rospy
    for name in ('/robot_description', '/gurdy', '/gazebo'):
        if rospy.has_param(name):
            rospy.delete_param(name)


def gurdy_controllers_running(count=7):
    """True when /gurdy's controller manager runs `count` controllers, all of them running."""
    import rospy
    from controller_manager_msgs.srv import ListControllers
    try:
        states = rospy.ServiceProxy('/gurdy/controller_manager/list_controllers',
                                    ListControllers)().controller
    except rospy.ServiceException:
        return False
    return len(states) == count and all(c.state == 'running' for c in states)


def time_launch(setup=None, timeout=90.0, poll=0.005):
    """{part: wall s from the roslaunch command} for one launch (see the module docstring)."""
    import rosgraph
    import rospy
    from sensor_msgs.msg import JointState
    _clear_params()
    master = rosgraph.Master('/gurdy_bench_launch')
    got = []
    sub = rospy.Subscriber('/gurdy/joint_states', JointState,
                           lambda _m: got.append(time.perf_counter()))
    marks = {}
    log = open(os.devnull, 'w')
    t0 = time.perf_counter()
    launch = _launch(setup, log)
    try:
        while time.perf_counter() - t0 < timeout:
            now = time.perf_counter() - t0
            if 'description' not in marks and rospy.has_param('/robot_description'):
                marks['description'] = now
            _, _, services = master.getSystemState()
            names = {name for name, _ in services}
            if 'server' not in marks and '/gazebo/spawn_urdf_model' in names:
                marks['server'] = now
            if '/gurdy/controller_manager/list_controllers' in names:
                marks.setdefault('spawned', now)
                if gurdy_controllers_running():
                    marks['controllers'] = time.perf_counter() - t0
                    del got[:]
                    while not got and time.perf_counter() - t0 < timeout:
                        time.sleep(0.001)
                    if got:
                        marks['ready'] = got[0] - t0
                    break
            time.sleep(poll)
    finally:
        sub.unregister()
        stop_process_group(launch, grace=30.0)
        log.close()
    for part in PARTS:           # a part not seen: not reached within the timeout
        marks.setdefault(part, float('nan'))
    for a, b in zip(PARTS, PARTS[1:]):   # polled marks may share a poll: keep them in order
        marks[b] = max(marks[b], marks[a])
    return marks


def time_master(repeat=3):
    """Median wall s for `rosmaster --core` on a free port to answer."""
    from ..tools import ros_master
    times = []
    for _ in range(repeat):
        port = ros_master.free_port()
        uri = 'http://127.0.0.1:%d' % port
        t0 = time.perf_counter()
        proc = subprocess.Popen(['rosmaster', '--core', '-p', str(port)],
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            while not ros_master.answers(uri, timeout=0.5):
                time.sleep(0.01)
            times.append(time.perf_counter() - t0)
        finally:
            proc.terminate()
            proc.wait()
    return statistics.median(times)


def time_xacro(repeat=3):
    """(median wall s of the xacro command spawn_gurdy.launch runs, from its cache; the same
    with an empty cache, i.e. xacro running)."""
    import tempfile
    from ..resources import resource
    out = []
    for home in (None, 'empty'):
        times = []
        for _ in range(repeat):
            with tempfile.TemporaryDirectory() as tmp:
                env = dict(os.environ, ROS_HOME=tmp) if home else None
                t0 = time.perf_counter()
                subprocess.run(['xacro', resource('urdf', 'gurdy.urdf.xacro')], check=True,
                               stdout=subprocess.DEVNULL, env=env)
                times.append(time.perf_counter() - t0)
        out.append(statistics.median(times))
    return tuple(out)


def measure(repeat=3, baseline=None):
    """{'new': {part: median s}, 'old': {...} or None, 'master': s, 'xacro': s, 'runs': n};
    needs a master (ROS_MASTER_URI) and an initialised node."""
    setup = baseline_setup(baseline) if baseline else None
    runs = {'new': [], 'old': []}
    time_launch()                     # untimed: numba's cache, the xacro cache, the disk cache
    if setup:
        time_launch(setup)
    for _ in range(repeat):
        runs['new'].append(time_launch())
        if setup:
            runs['old'].append(time_launch(setup))
    out = {'master': time_master(), 'xacro': time_xacro(), 'runs': repeat, 'old': None,
           'spread': {}}
    for key, rows in runs.items():
        if rows:
            out[key] = {part: statistics.median(r[part] for r in rows) for part in PARTS}
            out['spread'][key] = (min(r['ready'] for r in rows), max(r['ready'] for r in rows))
    return out


def report(result, goal=0.5):
    """Lines describing a measure() result."""
    new, old = result['new'], result['old']
    lines = ['   master (rosmaster --core until it answers) %.2f s; the xacro command alone %.2f s '
             '(cached; %.2f s running xacro)' % ((result['master'],) + result['xacro'])]
    for label, parts in (('now', new), ('before', old)):
        if parts:
            previous, cells = 0.0, []
            for part in PARTS:
                cells.append('%s +%.2f' % (part, parts[part] - previous))
                previous = parts[part]
            lines.append('   %-6s ready %.2f s (median of %d; %s)'
                         % (label, parts['ready'], result['runs'], ', '.join(cells)))
    lines.append('   ready within %.1f s: %s (runs %.2f-%.2f s)'
                 % ((READY_GOAL, 'yes' if new['ready'] <= READY_GOAL else 'NO')
                    + result['spread']['new']))
    if old:
        lines.append('   ready now / before = %.2f (goal <= %.1f); runs: now %.2f-%.2f s, before '
                     '%.2f-%.2f s' % ((new['ready'] / old['ready'], goal)
                                     + result['spread']['new'] + result['spread']['old']))
    return lines


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('--repeat', type=int, default=3, help='launches of each (default 3)')
    parser.add_argument('--baseline', default=None, metavar='DIR',
                        help='another copy of the package (a folder) to time in turns with it')
    args = parser.parse_args(argv)
    from ..errors import GurdyError
    from ..tools import ros_master
    os.environ.pop('ROS_MASTER_URI', None)
    with ros_master.ensure():
        import rospy
        rospy.init_node('gurdy_bench_launch', disable_signals=True)
        try:
            result = measure(args.repeat, args.baseline)
        except GurdyError as exc:
            print('bench.launch: error: %s' % exc, file=sys.stderr)
            return 1
    print('roslaunch spawn_gurdy.launch -> first joint_states, every controller running')
    for line in report(result):
        print(line)
    return 0


if __name__ == '__main__':
    sys.exit(main())
