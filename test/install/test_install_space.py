"""The package as a ROS user installs it: `catkin_make install` in a scratch workspace (this
checkout's files, the msgs/ and compat/ packages in its src/), then, with only the install space sourced,
`roslaunch my_gurdy_description spawn_gurdy.launch`: Gurdy spawns, its six command topics and
/gurdy/joint_states exist, and everything comes from the install space (no source folder on any
path). Also: `source env.sh` gives rosbash's roscd and rosls.

Run by `make test` (test/run_all.sh). The build skips C++ message headers (ROS_LANG_DISABLE) and
the package's tests, which the install space does not hold; the rest is a user's build.
"""
import os
import shutil
import socket
import subprocess
import sys
import textwrap

import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))
PACKAGE = 'my_gurdy_description'
JOINTS = ['head_upperlegM%d_joint' % n for n in (1, 2, 3)] + \
         ['upperlegM%d_lowerlegM%d_joint' % (n, n) for n in (1, 2, 3)]
LAUNCH_TIMEOUT = 120.0      # wall s for Gurdy to spawn with its controllers
# What the checkout's env.sh (the devel space) sets: none of it may reach the install space.
DEVEL_VARIABLES = ('ROS_PACKAGE_PATH', 'CMAKE_PREFIX_PATH', 'PYTHONPATH', 'LD_LIBRARY_PATH',
                   'PKG_CONFIG_PATH', 'ROS_ROOT', 'ROS_ETC_DIR', 'ROS_DISTRO', 'ROS_VERSION',
                   'ROS_PYTHON_VERSION', 'ROSLISP_PACKAGE_DIRECTORIES', 'ROS_MASTER_URI')


def tracked_files():
    """The checkout's files as a clone has them (tracked, plus new ones not ignored)."""
    out = subprocess.run(['git', 'ls-files', '-co', '--exclude-standard', '-z'], cwd=ROOT,
                         capture_output=True, check=True)
    return [f for f in out.stdout.decode().split('\0') if f and os.path.exists(os.path.join(ROOT, f))]


def free_port():
    with socket.socket() as s:
        s.bind(('127.0.0.1', 0))
        return s.getsockname()[1]


def clean_env(**extra):
    """The environment without the devel space; the venv's bin (python3 with pybullet, xacro)
    stays first on PATH, as a user's PATH would have their interpreter."""
    env = {k: v for k, v in os.environ.items() if k not in DEVEL_VARIABLES}
    devel = os.path.join(ROOT, 'build', '.ws')
    env['PATH'] = os.pathsep.join(p for p in env['PATH'].split(os.pathsep)
                                  if not p.startswith(devel))
    env.update(ROS_IP='127.0.0.1', ROS_HOSTNAME='127.0.0.1', **extra)
    return env


def bash(script, env, timeout, **kw):
    return subprocess.run(['bash', '-c', script], env=env, timeout=timeout,
                          capture_output=True, text=True, **kw)


@pytest.fixture(scope='module')
def install_space(tmp_path_factory):
    ws = tmp_path_factory.mktemp('install_ws')
    src = ws / 'src'
    for f in tracked_files():
        if f.startswith(('msgs/', 'compat/')):
            continue
        dest = src / PACKAGE / f
        dest.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(os.path.join(ROOT, f), dest, follow_symlinks=True)
    for folder in ('msgs', 'compat'):       # the message packages, gazebo_ros, controller_manager
        for name in sorted(os.listdir(os.path.join(ROOT, folder))):
            if os.path.exists(os.path.join(ROOT, folder, name, 'package.xml')):
                shutil.copytree(os.path.join(ROOT, folder, name), src / name)
    env = clean_env(ROS_LANG_DISABLE='gencpp:geneus:genlisp:gennodejs',
                    ROS_HOME=str(ws / 'ros_home'))
    build = bash('catkin_make install -DCMAKE_INSTALL_PREFIX=%s -DCATKIN_ENABLE_TESTING=OFF '
                 '-DPYTHON_EXECUTABLE=%s -j2' % (ws / 'install', shutil.which('python3')),
                 env, 900, cwd=str(ws))
    (ws / 'catkin_make.log').write_text(build.stdout + build.stderr)
    assert build.returncode == 0, 'catkin_make install failed:\n' + \
        (build.stdout + build.stderr)[-3000:]
    return ws


CHECK = textwrap.dedent('''
    import sys, time
    import rosgraph, rospy
    from gazebo_msgs.srv import GetWorldProperties
    from sensor_msgs.msg import JointState
    import my_gurdy_description
    print('module', my_gurdy_description.__file__)
    rospy.init_node('install_check', anonymous=True)
    msg = rospy.wait_for_message('/gurdy/joint_states', JointState, timeout=%(timeout)r)
    print('joint_states', ' '.join(sorted(msg.name)))
    rospy.wait_for_service('/gazebo/get_world_properties', timeout=10)
    world = rospy.ServiceProxy('/gazebo/get_world_properties', GetWorldProperties)()
    print('models', ' '.join(world.model_names))
    deadline = time.time() + 30
    wanted = ['/gurdy/%%s_position_controller/command' %% j for j in %(joints)r]
    while True:
        _, subs, _ = rosgraph.Master('/install_check').getSystemState()
        subscribed = {topic for topic, nodes in subs if nodes}
        if all(t in subscribed for t in wanted) or time.time() > deadline:
            break
        time.sleep(0.2)
    print('commands', ' '.join(t for t in wanted if t in subscribed))
''')


def test_spawn_gurdy_from_the_install_space(install_space):
    ws = install_space
    install = ws / 'install'
    share = install / 'share' / PACKAGE
    for sub in ('launch/spawn_gurdy.launch', 'config/sim.yaml', 'config/gurdy_control.yaml',
                'urdf/gurdy.urdf.xacro', 'models/gurdy/meshes/gurdy_head_v2.dae'):
        assert (share / sub).is_file() and not (share / sub).is_symlink(), sub
    env = clean_env(ROS_MASTER_URI='http://127.0.0.1:%d' % free_port(),
                    ROS_HOME=str(ws / 'ros_home'))
    setup = 'source %s/setup.bash && ' % install
    where = bash(setup + 'rospack find %s' % PACKAGE, env, 60)
    assert where.stdout.strip() == str(share), where.stdout + where.stderr
    log = open(ws / 'roslaunch.log', 'w')
    launch = subprocess.Popen(['bash', '-c', setup + 'exec roslaunch %s spawn_gurdy.launch'
                               % PACKAGE], env=env, stdout=log, stderr=subprocess.STDOUT,
                              start_new_session=True)
    try:
        check = bash(setup + 'exec python3 -', env, LAUNCH_TIMEOUT + 60,
                     input=CHECK % {'timeout': LAUNCH_TIMEOUT, 'joints': JOINTS})
        output = check.stdout + check.stderr
        assert check.returncode == 0, output + '\n' + (ws / 'roslaunch.log').read_text()[-3000:]
        lines = dict(line.split(' ', 1) for line in check.stdout.splitlines() if ' ' in line)
        assert lines['module'].startswith(str(install / 'lib')), output
        assert lines['joint_states'].split() == sorted(JOINTS), output
        assert 'gurdy' in lines['models'].split(), output
        assert len(lines.get('commands', '').split()) == 6, output
        assert launch.poll() is None, 'roslaunch ended early'
    finally:
        os.killpg(launch.pid, 2)
        try:
            launch.wait(30)
        except subprocess.TimeoutExpired:
            os.killpg(launch.pid, 9)
            launch.wait()
        log.close()


def test_env_sh_gives_rosbash():
    out = bash('source %s/env.sh && roscd %s && pwd && rosls %s' % (ROOT, PACKAGE, PACKAGE),
               dict(os.environ), 60)
    assert out.returncode == 0, out.stderr
    lines = out.stdout.splitlines()
    assert lines[0].endswith('/' + PACKAGE) and 'package.xml' in lines[1:], out.stdout


if __name__ == '__main__':
    sys.exit(pytest.main([__file__, '-q']))
