"""The reliability run (`make soak`; `--quick` is the short version `make test` runs): on a private
ROS master, the package's launch files and nodes under flood, long running, spawn/delete cycles,
kill -9 faults and bad input; prints a table of every check with its figure and bound, exit 1 if
any failed.

    python3 -m my_gurdy_description.bench.soak [--quick] [--parts bad,spawn,soak,flood,faults]
        [--soak-seconds 3600] [--cycles 1000] [--flood-seconds 10] [--flood-rate 10000]

  bad     (fast mode) every /gazebo and controller_manager service, every controller's PID
          reconfiguration and every command topic with NaN, inf, huge finite values, wrong
          lengths, unknown and illegal names (bench/soak_input.py): nothing reported done that
          was not, the server alive, Gurdy where it was, its controllers running
  spawn   (fast mode) spawn + delete of a second Gurdy N times: 0 failures, the server's memory
          growth per cycle against a plain pybullet load/remove loop measured in the same run
          (bound 5 KiB per cycle above it), nothing of the model left on the graph
  soak    (fast mode) Gurdy standing, then hopping (gurdy_hop.launch loop:=true), each for
          --soak-seconds of sim time: the server's memory growth after a warm-up (bound 1 MiB),
          no NaN / inf in any message of any topic, standing drift (bounds 0.5 deg and 5 mm per
          10 min)
  flood   (real time) 10 kHz commands on one command topic for --flood-seconds: the real-time
          factor within 10 % of the baseline measured just before, joint_states' rate held,
          no memory growth (bound 1 MiB)
  faults  (real time) kill -9 of the server, the spawner, robot_state_publisher and the joint
          mover (gurdy_hop.launch's), each started again with the command line roslaunch gives
          it (bench/soak_faults.py): the world consistent, every client exits or recovers with
          a clear line within its bound

--quick (in `make test`) runs every part in one fast-mode session, shorter; there the figures
that depend on timing or on many cycles (real-time factor, joint_states rate, memory per cycle)
are printed but not judged: they would not hold on a loaded machine in a few seconds. Figures
are from this run only (the machine's speed varies day to day); logs go to
$GURDY_ARTIFACTS/soak_*.log.
"""
import argparse
import math
import os
import subprocess
import sys
import tempfile
import time
from typing import NamedTuple

from ..errors import GurdyError
from ..resources import artifacts_dir
from ..tools import ros_master
from . import markdown
from . import soak_graph as sg

KIB, MIB = 1024.0, 1024.0 * 1024.0
MODEL, NS = 'gurdy', '/gurdy'
READY = 120.0               # wall s for a launch to bring Gurdy up
SOAK_MODEL = 'soak_gurdy'   # the model of the spawn/delete cycles


class Row(NamedTuple):
    part: str
    check: str
    figure: str
    bound: str
    ok: bool


say = sg.say


# ------------------------------------------------------------------------------------ sessions
class Session:
    """One launch of the package on the private master, Gurdy up, and the helpers the parts use."""

    def __init__(self, launch, args, name, mover_wait=10.0):
        self.name = name
        self.log = artifacts_dir('soak_%s.log' % name)
        os.makedirs(os.path.dirname(self.log), exist_ok=True)
        open(self.log, 'w').close()
        self.fast = 'real_time_factor:=0' in args
        self.mover_wait = mover_wait       # the mover's --wait-timeout (the faults' mover)
        self.graph = sg.LaunchedGraph(launch, args, self.log, extra=(
            'gurdy_hop.launch', list(args) + ['hops:=4', 'wait_timeout:=%g' % mover_wait]))

    def __enter__(self):
        import threading
        import rospy
        from sensor_msgs.msg import JointState
        self.graph.start()
        # the nodes' command lines (roslaunch's configuration runs xacro: seconds) meanwhile
        threading.Thread(target=self.graph.command, args=('gazebo',), daemon=True).start()
        self.clock = sg.SimClock()
        self.joints = sg.TopicWatch(NS + '/joint_states', JointState, keep_times=True)
        try:
            sg.wait_for('Gurdy up (joint_states; see %s)' % self.log,
                        lambda: self.joints.count > 0 or self._exited(), READY)
            if self._exited():
                raise GurdyError('%s exited; see %s' % (self.graph.launch, self.log))
            sg.wait_for('controllers running', self.controllers_running, READY)
        except BaseException:
            self.__exit__()
            raise
        self.rospy = rospy
        return self

    def _exited(self):
        return self.graph.proc.poll() is not None

    def __exit__(self, *exc):
        for watch in (getattr(self, 'joints', None), getattr(self, 'clock', None)):
            if watch is not None:
                watch.sub.unregister()
        self.graph.stop()

    def service(self, name, cls, timeout=30.0):
        import rospy
        rospy.wait_for_service(name, timeout)
        return rospy.ServiceProxy(name, cls)

    def server_pid(self):
        return sg.wait_for('the server', lambda: sg.node_pid('/gazebo'), 30.0)

    def controllers(self):
        from controller_manager_msgs.srv import ListControllers
        try:
            return {c.name: c.state for c in self.service(
                NS + '/controller_manager/list_controllers', ListControllers, 5.0)().controller}
        except Exception:        # the service is gone or going: no controllers
            return {}

    def controllers_running(self):
        states = self.controllers()
        return len(states) >= 7 and all(s == 'running' for s in states.values())

    def model_state(self):
        from gazebo_msgs.srv import GetModelState
        return self.service('/gazebo/get_model_state', GetModelState)(MODEL, '')

    def world_models(self):
        """The models in the world but the empty world's own ground_plane (listed, as Gazebo
        lists it, by get_world_properties)."""
        from gazebo_msgs.srv import GetWorldProperties
        return [name for name in self.service('/gazebo/get_world_properties',
                                              GetWorldProperties)().model_names
                if name != 'ground_plane']

    def joint_positions(self):
        msg = self.joints.last
        return dict(zip(msg.name, msg.position))


def _pose(state):
    from ..sim_math import rpy_from_quaternion
    p, q = state.pose.position, state.pose.orientation
    return (p.x, p.y, p.z), math.degrees(rpy_from_quaternion((q.x, q.y, q.z, q.w))[2])


def _yaw_diff(a, b):
    return (a - b + 180.0) % 360.0 - 180.0


def gurdy_unaffected(session, before_state, before_joints, part):
    """Rows: Gurdy where it was (5 mm, 1 deg), joints where they were (0.05 rad), all finite,
    its controllers running."""
    (p0, y0), (p1, y1) = _pose(before_state), _pose(session.model_state())
    moved = 1000 * math.dist(p0, p1)
    turned = abs(_yaw_diff(y1, y0))
    joints = session.joint_positions()
    worst = max(abs(joints[j] - before_joints[j]) for j in before_joints)
    finite = all(math.isfinite(v) for v in list(p1) + list(joints.values()))
    return [
        Row(part, 'Gurdy where it was', '%.2f mm, %.2f deg' % (moved, turned), '<= 5 mm, 1 deg',
            moved <= 5.0 and turned <= 1.0),
        Row(part, 'joints where they were', 'max %.4f rad' % worst, '<= 0.05 rad',
            worst <= 0.05 and finite),
        Row(part, 'controllers running', ', '.join('%s %s' % kv for kv in sorted(
            session.controllers().items()) if kv[1] != 'running') or 'all 7',
            'all running', session.controllers_running()),
    ]


# --------------------------------------------------------------------------------- bad input
def part_bad(session, quick):
    import rosgraph
    import rospy
    from . import soak_input
    world = _world_facts(session)
    master = rosgraph.Master(sg.CALLER)
    _, _, services = master.getSystemState()
    names = sorted(n for n, _ in services if n.startswith(('/gazebo/', NS + '/controller_manager/')))
    import rosservice
    typed = [(n, rosservice.get_service_type(n)) for n in names]
    before_state, before_joints = session.model_state(), session.joint_positions()
    xml = rospy.get_param('/robot_description')
    pids = sorted(n for n, _ in services if n.startswith(NS + '/') and
                  n.endswith('/pid/set_parameters'))
    accepted, harmless = [], []
    with tempfile.TemporaryDirectory(prefix='soak_meshes_') as tmpdir:
        cases = (soak_input.named_cases(world, xml) + soak_input.generic_cases(typed, world)
                 + soak_input.physics_cases(world, tmpdir) + soak_input.reconfigure_cases(pids))
        for what, call in cases:
            if call() is not False:
                (harmless if what.endswith('=' + soak_input.HUGE) else accepted).append(what)
    rows = [Row('bad', 'service calls refused', '%d of %d' % (
        len(cases) - len(accepted) - len(harmless), len(cases)), 'all but harmless huge values',
        not accepted)]
    rows += [Row('bad', '  accepted: %s' % what, 'success', 'refused', False) for what in accepted]
    rows += [Row('bad', '  taken (finite, checked below): %s' % what, 'success', '-', True)
             for what in harmless]
    topics = [(t, k) for t, k in master.getTopicTypes() if t.endswith(('/command', '/cmd_vel'))]
    publishes = soak_input.topic_cases(topics)
    for _what, pub, _msg in publishes:
        sg.wait_for('%s connected' % pub.name, lambda pub=pub: pub.get_num_connections(), 10.0)
    for _what, pub, msg in publishes:
        pub.publish(msg)
    session.clock.wait_advance(0.5, 60.0)
    for _what, pub, _msg in publishes:
        pub.unregister()
    rows.append(Row('bad', 'command topics fed NaN/inf/wrong lengths', '%d messages on %d topics'
                    % (len(publishes), len(topics)), '-', bool(publishes)))
    rows.append(Row('bad', 'server alive, one model', ', '.join(session.world_models()),
                    MODEL, session.world_models() == [MODEL]))
    rows += gurdy_unaffected(session, before_state, before_joints, 'bad')
    return rows


def _world_facts(session):
    joints = session.joint_positions()
    names = sorted(joints)
    return {'model': MODEL, 'namespace': NS, 'root_link': 'base_link', 'joints': names,
            'positions': [joints[n] for n in names], 'z': 0.14,
            'controllers': sorted(session.controllers())}


# ------------------------------------------------------------------------------- spawn/delete
def part_spawn(session, cycles, judge_memory=True):
    import rospy
    from ..description.namespaces import with_robot_namespace
    from gazebo_msgs import msg as gmsg, srv as gsrv
    spawn = session.service('/gazebo/spawn_urdf_model', gsrv.SpawnModel)
    delete = session.service('/gazebo/delete_model', gsrv.DeleteModel)
    # the robot's description with its plugins in the second robot's namespace
    xml = with_robot_namespace(rospy.get_param('/robot_description'), '/' + SOAK_MODEL)
    pose = gmsg.ModelState().pose
    pose.position.x, pose.position.z, pose.orientation.w = 2.0, 0.14, 1.0
    pid = session.server_pid()
    warm = max(5, cycles // 10)
    failures, samples = [], []
    started = time.monotonic()
    for k in range(cycles):
        r = spawn(SOAK_MODEL, xml, '/' + SOAK_MODEL, pose, '')
        if not r.success:
            failures.append('spawn %d: %s' % (k, r.status_message))
        r = delete(SOAK_MODEL)
        if not r.success:
            failures.append('delete %d: %s' % (k, r.status_message))
        if k + 1 >= warm and (k + 1 - warm) % max(1, cycles // 50) == 0 or k + 1 == cycles:
            samples.append((k + 1, sg.rss(pid)))
    wall = time.monotonic() - started
    ours = _slope(samples)
    raw = raw_pybullet_growth(cycles, warm) if judge_memory else math.nan
    left = sg.graph_names('/' + SOAK_MODEL)
    return [
        Row('spawn', 'spawn + delete cycles', '%d, %d failures (%.0f ms per cycle)'
            % (cycles, len(failures), 1000 * wall / cycles), '0 failures', not failures),
        Row('spawn', 'server memory growth per cycle', '%.2f KiB (plain pybullet %.2f KiB)%s'
            % (ours / KIB, raw / KIB, '' if judge_memory else ' (too few cycles: not judged)'),
            '<= plain + 5 KiB', not judge_memory or ours - raw <= 5 * KIB),
        Row('spawn', 'left on the graph', ', '.join(left) or 'nothing', 'nothing', not left),
        Row('spawn', 'world', ', '.join(session.world_models()), MODEL,
            session.world_models() == [MODEL]),
    ] + [Row('spawn', '  ' + f, '', '', False) for f in failures[:5]]


def _slope(samples):
    """Least-squares growth per cycle (bytes) of (cycle, rss) samples."""
    if len(samples) < 2:
        return 0.0
    n = len(samples)
    mx = sum(c for c, _ in samples) / n
    my = sum(r for _, r in samples) / n
    var = sum((c - mx) ** 2 for c, _ in samples)
    return sum((c - mx) * (r - my) for c, r in samples) / var if var else 0.0


def raw_pybullet_growth(cycles, warm):
    """Memory growth per cycle (bytes) of a plain pybullet loadURDF/removeBody loop of Gurdy's
    prepared URDF, in a fresh process (`--raw-pybullet`)."""
    out = subprocess.run([sys.executable, '-m', 'my_gurdy_description.bench.soak',
                          '--raw-pybullet', str(cycles), str(warm)],
                         capture_output=True, text=True, timeout=1800)
    if out.returncode != 0:
        raise GurdyError('plain pybullet loop failed: %s' % out.stderr.strip()[-300:])
    return float(out.stdout.split()[-1])


def _raw_pybullet(cycles, warm):
    import logging
    import pybullet as p
    from ..resources import gurdy_urdf_text
    from ..sim.urdf_loader import prepare_for_pybullet, written
    logging.basicConfig(level=logging.ERROR)
    parsed = prepare_for_pybullet(gurdy_urdf_text())
    cid = p.connect(p.DIRECT)
    p.createMultiBody(0, p.createCollisionShape(p.GEOM_PLANE, physicsClientId=cid),
                      physicsClientId=cid)
    samples = []
    pid = os.getpid()
    with written(parsed) as path:
        for k in range(cycles):
            body = p.loadURDF(path, (2.0, 0.0, 0.14), flags=p.URDF_USE_INERTIA_FROM_FILE,
                              physicsClientId=cid)
            p.removeBody(body, physicsClientId=cid)
            if k + 1 >= warm and (k + 1 - warm) % max(1, cycles // 50) == 0 or k + 1 == cycles:
                samples.append((k + 1, sg.rss(pid)))
    print(_slope(samples))
    return 0


# ------------------------------------------------------------------------------------- soak
def part_soak(session, seconds, standing):
    """Rows for one fast-mode soak of `seconds` sim s (Gurdy standing, or hopping)."""
    label = 'soak %s' % ('standing' if standing else 'hopping')
    watches = sg.watch_all_topics(exclude=('/gazebo/model_states',))
    pid = session.server_pid()
    warm = min(60.0, max(5.0, 0.1 * seconds))
    session.clock.wait_advance(warm, READY)
    state0, rss0, t0 = session.model_state(), sg.rss(pid), session.clock.now
    peak, wall0 = rss0, time.monotonic()
    sampled_states = 0
    while session.clock.now - t0 < seconds:
        time.sleep(2.0)
        peak = max(peak, sg.rss(pid))
        if session.graph.proc.poll() is not None:
            raise GurdyError('the launch exited during the soak; see %s' % session.log)
        sampled_states += _sample_model_states()
    state1, rss1, t1 = session.model_state(), sg.rss(pid), session.clock.now
    wall = time.monotonic() - wall0
    bad = [(w.topic, w.nonfinite_count, w.nonfinite[0]) for w in watches if w.nonfinite_count]
    received = sum(w.count for w in watches)
    for w in watches:
        w.close()
    rows = [
        Row(label, 'sim time', '%.0f s in %.0f s wall (%.1fx)' % (t1 - t0, wall,
                                                                  (t1 - t0) / wall),
            '>= %.0f s' % seconds, t1 - t0 >= seconds),
        Row(label, 'server memory growth after %.0f s warm-up' % warm,
            '%+.2f MiB (peak %+.2f)' % ((rss1 - rss0) / MIB, (peak - rss0) / MIB), '<= 1 MiB',
            rss1 - rss0 <= MIB),
        Row(label, 'NaN / inf in messages', '%d of %d on %d topics%s' % (
            sum(b[1] for b in bad), received + sampled_states, len(watches) + 1,
            '' if not bad else ' (%s: %s)' % (bad[0][0], bad[0][2])), 'none', not bad),
    ]
    if standing:
        (p0, y0), (p1, y1) = _pose(state0), _pose(state1)
        per10 = 600.0 / (t1 - t0)
        yaw = abs(_yaw_diff(y1, y0)) * per10
        shift = 1000 * math.hypot(p1[0] - p0[0], p1[1] - p0[1]) * per10
        rows += [Row(label, 'yaw drift per 10 min', '%.3f deg' % yaw, '<= 0.5 deg', yaw <= 0.5),
                 Row(label, 'position drift per 10 min', '%.3f mm' % shift, '<= 5 mm',
                     shift <= 5.0)]
    return rows


def _sample_model_states():
    """One /gazebo/model_states message (published every step while subscribed, so it is
    sampled rather than watched); GurdyError if it carries NaN / inf. Returns 1."""
    import rospy
    from gazebo_msgs.msg import ModelStates
    msg = rospy.wait_for_message('/gazebo/model_states', ModelStates, timeout=30.0)
    bad = sg._float_checker(ModelStates)(msg)
    if bad:
        raise GurdyError('/gazebo/model_states carries NaN / inf: %s' % bad)
    return 1


# ------------------------------------------------------------------------------------ flood
def part_flood(session, seconds, rate):
    """At real time, the figures the bounds are about; in fast mode (the short version) the
    real-time factor means nothing and only what does not depend on timing is checked: the
    flood gets through (the last command is the one applied), no backlog in memory, Gurdy and
    its joint_states go on."""
    from control_msgs.msg import JointControllerState
    pid = session.server_pid()
    session.clock.wait_advance(1.0, READY)
    controller = NS + '/head_upperlegM1_joint_position_controller'
    topic = controller + '/command'
    base_rtf, base_rate = _window(session, seconds)
    rss0 = sg.rss(pid)
    flooder = subprocess.Popen([sys.executable, '-m', 'my_gurdy_description.bench.soak',
                                '--flood', topic, str(rate), str(seconds + 2.0)],
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    time.sleep(1.5)          # connected and at full rate
    rtf, js_rate = _window(session, seconds)
    out, _ = flooder.communicate(timeout=seconds + 60)
    sent = float(out.split()[-1]) if flooder.returncode == 0 and out.split() else 0.0
    session.clock.wait_advance(0.5, 30.0)
    last = session.rospy.wait_for_message(controller + '/state', JointControllerState, 30.0)
    rss1 = sg.rss(pid)
    timed = '' if not session.fast else ' (fast mode: not judged)'
    return [
        # The send rate is the sender's (this process's share of the CPU): judged at real time,
        # where the full run measures it on a quiet machine.
        Row('flood', 'commands sent', '%.0f per s on %s%s' % (sent, topic, timed),
            '>= %d per s' % rate, sent > 0 and (session.fast or sent >= 0.9 * rate)),
        Row('flood', 'the last command is the one applied', 'set point %.3f' % last.set_point,
            '-0.050 or -0.060', round(last.set_point, 3) in (-0.05, -0.06)),
        Row('flood', 'real-time factor', '%.3f (baseline %.3f)%s' % (rtf, base_rtf, timed),
            'within 10 % of baseline', session.fast or abs(rtf - base_rtf) <= 0.1 * base_rtf),
        Row('flood', 'joint_states rate', '%.1f Hz wall (baseline %.1f)%s'
            % (js_rate, base_rate, timed), '>= 90 % of baseline',
            js_rate > 0 if session.fast else js_rate >= 0.9 * base_rate),
        Row('flood', 'server memory growth', '%+.2f MiB' % ((rss1 - rss0) / MIB), '<= 1 MiB',
            rss1 - rss0 <= MIB),
    ]


def _window(session, seconds):
    """(real-time factor, joint_states per wall s) over `seconds` of wall time."""
    t0, w0 = session.clock.now, time.monotonic()
    time.sleep(seconds)
    t1, w1 = session.clock.now, time.monotonic()
    return (t1 - t0) / (w1 - w0), session.joints.rate(w0)


def _flood(topic, rate, seconds):
    """Publish std_msgs/Float64 on `topic` at `rate` per wall second (a flooder process);
    prints the rate achieved."""
    import warnings
    import rospy
    from std_msgs.msg import Float64
    from ..ros_util import init_node
    init_node('soak_flooder', anonymous=True, disable_signals=True)
    with warnings.catch_warnings():
        warnings.simplefilter('ignore')
        pub = rospy.Publisher(topic, Float64, queue_size=None, tcp_nodelay=True)
    sg.wait_for('%s connected' % topic, pub.get_num_connections, 30.0)
    msgs = (Float64(-0.05), Float64(-0.06))
    period, n = 1.0 / rate, 0
    start = time.perf_counter()
    end = start + seconds
    now = start
    while now < end:
        pub.publish(msgs[n & 1])
        n += 1
        due = start + n * period
        while now < due:
            now = time.perf_counter()
    print(n / (time.perf_counter() - start))
    rospy.signal_shutdown('done')
    return 0


# ----------------------------------------------------------------------------------- faults
def part_faults(session, quick=False):
    from .soak_faults import faults
    return faults(session, quick)


# ------------------------------------------------------------------------------------- main
PARTS = ('bad', 'spawn', 'soak', 'flood', 'faults')


def run(args):
    """The parts asked for, in their sessions: the short version runs all in one fast-mode
    session; the full one soaks standing and hopping in fast mode and floods and kills at real
    time."""
    import rospy
    parts = set(args.parts)
    rows = []
    with ros_master.ensure(private=True):
        rospy.init_node('gurdy_soak', anonymous=True, disable_signals=True)
        fast = ['real_time_factor:=0']
        if args.quick:
            with Session('spawn_gurdy.launch', fast, 'quick', mover_wait=3.0) as s:
                rows += _parts(s, args, parts)
        else:
            if parts & {'bad', 'spawn', 'soak'}:
                say('fast mode: spawn_gurdy.launch')
                with Session('spawn_gurdy.launch', fast, 'standing') as s:
                    rows += _parts(s, args, parts & {'bad', 'spawn', 'soak'})
            if 'soak' in parts:
                say('fast mode: gurdy_hop.launch loop:=true, %.0f s sim' % args.soak_seconds)
                with Session('gurdy_hop.launch', fast + ['loop:=true'], 'hopping') as s:
                    rows += part_soak(s, args.soak_seconds, standing=False)
            if parts & {'flood', 'faults'}:
                say('real time: spawn_gurdy.launch')
                with Session('spawn_gurdy.launch', [], 'real_time') as s:
                    rows += _parts(s, args, parts & {'flood', 'faults'})
        rospy.signal_shutdown('done')
    return rows


def _parts(session, args, parts):
    rows = []
    if 'bad' in parts:
        say('bad input')
        rows += part_bad(session, args.quick)
    if 'spawn' in parts:
        say('spawn/delete x %d' % args.cycles)
        rows += part_spawn(session, args.cycles, judge_memory=not args.quick)
    if 'soak' in parts:
        say('standing %.0f s sim' % args.soak_seconds)
        rows += part_soak(session, args.soak_seconds, standing=True)
    if 'flood' in parts:
        say('flood: %d per s for %.0f s' % (args.flood_rate, args.flood_seconds))
        rows += part_flood(session, args.flood_seconds, args.flood_rate)
    if 'faults' in parts:
        say('faults: kill -9 and restart')
        rows += part_faults(session, args.quick)
    return rows


def table(rows):
    width = [max([len(h)] + [len(getattr(r, f)) for r in rows]) for h, f in (
        ('part', 'part'), ('check', 'check'), ('figure', 'figure'), ('bound', 'bound'))]
    line = '%%-%ds  %%-%ds  %%-%ds  %%-%ds  %%s' % tuple(width)
    out = [line % ('part', 'check', 'figure', 'bound', 'ok')]
    out += [line % (r.part, r.check, r.figure, r.bound, 'yes' if r.ok else 'NO') for r in rows]
    failed = sum(not r.ok for r in rows)
    out.append('%d checks, %d failed' % (len(rows), failed))
    return out


def build_parser():
    p = argparse.ArgumentParser(prog='python3 -m my_gurdy_description.bench.soak',
                                description=__doc__.split('\n\n')[0])
    p.add_argument('--quick', action='store_true',
                   help='the short version (make test): every part in one fast-mode session, '
                   'a 10 s standing soak, 10 cycles, 2 s of flood, the faults without the '
                   "mover's and without starting the server again; the memory-per-cycle and "
                   'real-time figures are printed but not judged')
    p.add_argument('--write', metavar='FILE',
                   help='also write the table as a Markdown page (docs/reliability.md)')
    p.add_argument('--parts', default=','.join(PARTS), help='comma-separated: %s' % ', '.join(PARTS))
    p.add_argument('--soak-seconds', type=float, default=None, help='sim s per soak (3600)')
    p.add_argument('--cycles', type=int, default=None, help='spawn/delete cycles (1000)')
    p.add_argument('--flood-seconds', type=float, default=None, help='wall s of flood (10)')
    p.add_argument('--flood-rate', type=int, default=10000, help='commands per s (10000)')
    p.add_argument('--raw-pybullet', nargs=2, type=int, help=argparse.SUPPRESS)
    p.add_argument('--flood', nargs=3, help=argparse.SUPPRESS)
    return p


def main(argv=None):
    args = build_parser().parse_args(argv)
    if args.raw_pybullet:
        return _raw_pybullet(*args.raw_pybullet)
    if args.flood:
        return _flood(args.flood[0], int(args.flood[1]), float(args.flood[2]))
    args.parts = [p for p in args.parts.split(',') if p]
    unknown = [p for p in args.parts if p not in PARTS]
    if unknown:
        print('soak: error: unknown part %s (parts: %s)' % (', '.join(unknown), ', '.join(PARTS)),
              file=sys.stderr)
        return 2
    quick = args.quick
    args.soak_seconds = args.soak_seconds or (10.0 if quick else 3600.0)
    args.cycles = args.cycles or (10 if quick else 1000)
    args.flood_seconds = args.flood_seconds or (2.0 if quick else 10.0)
    try:
        rows = run(args)
    except GurdyError as exc:
        print('soak: error: %s' % exc, file=sys.stderr)
        return 1
    command = ' '.join(['python3 -m my_gurdy_description.bench.soak'] + list(
        sys.argv[1:] if argv is None else argv))
    with markdown.written(args.write, 'Reliability: a run of make soak', command):
        print('\n'.join(table(rows)))
    return 0 if all(r.ok for r in rows) else 1


if __name__ == '__main__':
    sys.exit(main())
