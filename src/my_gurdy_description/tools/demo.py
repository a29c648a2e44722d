"""`make demo`: Gurdy hops in the simulation, headless; numbers and pictures at the end.

    python3 -m my_gurdy_description.tools.demo [--fast | --real-time] [--out DIR] [--fps F]
        [--speed S] [--no-pictures] [--from-bag BAG] [gurdy_joint_mover options]

A private ROS master, spawn_gurdy.launch (real_time_factor 1 with --real-time, the default, as
Gazebo runs; 0 with --fast; its output in OUT/demo_sim.log), `rosbag record` into OUT/demo.bag
(/clock, joint_states, the IMU, /gurdy/odom, the six command topics, /tf, /tf_static), then the
joint mover in this process (any gurdy_joint_mover option: --mode, --hops, --angle-change,
--seed, ...; default init + 15 hops). It prints a line per move (wall clock, sim time), then the
summary (moves, time per move, upright share, end tilt, distance, real-time factor) and writes to
OUT (build/artifacts) the pictures, drawn from the bag: demo_hop.gif (the run replayed in
pybullet from a camera following the robot), demo_still.png, demo_joints.png (commanded vs
measured joint angles). --from-bag draws them (and the summary) from any bag with those topics,
e.g. one a user recorded with `rosbag record` (see record/bag.py).
Exit 1 when a move did not arrive, Gurdy ended upside down, or anything failed.
"""
import argparse
import contextlib
import copy
import os
import sys
import time

from my_gurdy_description.errors import GurdyError
from my_gurdy_description.resources import artifacts_dir, resource
from my_gurdy_description.tools import launching
from my_gurdy_description.record.recording import MoveRecord
from my_gurdy_description.record.stats import run_stats

DEFAULT_OUT = artifacts_dir()
DEFAULT_URDF = resource('urdf', 'gurdy.urdf')
LOG_FORMAT = '[${severity}] [${walltime:%H:%M:%S}${time:}] ${message}'   # [INFO] [wall, sim]
LEAD = 0.3                  # sim s recorded before the first move
TAIL = 0.5                  # sim s recorded after the last move (the robot settles)
FILES = {'gif': 'demo_hop.gif', 'still': 'demo_still.png', 'plot': 'demo_joints.png',
         'bag': 'demo.bag', 'sim_log': 'demo_sim.log'}
RECORD_LOG = 'demo_record.log'     # rosbag record's output
# bytes free in OUT before a run starts: several times what one writes (its pictures are
# ~1.2 MB, docs/images/; the bag and the logs a few MB), so a disk that fills up is said at once
FREE_SPACE = 50e6


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        raise GurdyError(message)


def build_parser():
    p = _Parser(prog='make demo ARGS=...', description=__doc__.split('\n\n')[0],
                epilog='Other options go to gurdy_joint_mover (rosrun my_gurdy_description '
                       'gurdy_joint_mover --help), e.g. --mode hop --hops 15 --angle-change 0.4 --seed 3.')
    speed = p.add_mutually_exclusive_group()
    speed.add_argument('--fast', dest='real_time', action='store_false',
                       help='simulate as fast as possible (real_time_factor 0; move times then '
                       'include the mover\'s own reaction in sim time)')
    speed.add_argument('--real-time', dest='real_time', action='store_true',
                       help='simulate at real time (real_time_factor 1; the default)')
    p.set_defaults(real_time=True)
    p.add_argument('--out', default=DEFAULT_OUT, metavar='DIR', help='where the files go (%(default)s)')
    p.add_argument('--urdf', default=DEFAULT_URDF, metavar='URDF', help='model for the pictures')
    p.add_argument('--fps', type=float, default=20.0, help='GIF frames per second (20)')
    p.add_argument('--speed', type=float, default=0.5,
                   help='GIF playback speed, sim s per GIF s (0.5: slow motion, the hops are quick)')
    p.add_argument('--size', default='320x240', metavar='WxH', help='GIF frame size (320x240)')
    p.add_argument('--no-pictures', action='store_true', help='numbers only')
    p.add_argument('--from-bag', metavar='BAG',
                   help='no simulation: summary and pictures from a bag (demo.bag, or one '
                        'recorded with rosbag record: joint_states, odom, the command topics)')
    return p


def parse_args(argv):
    args, mover_argv = build_parser().parse_known_args(argv)
    try:
        width, height = (int(v) for v in args.size.lower().split('x'))
    except ValueError:
        raise GurdyError('--size must be WxH, e.g. 320x240, got %r' % args.size) from None
    if width < 16 or height < 16 or not (args.fps > 0 and args.speed > 0):
        raise GurdyError('--size must be at least 16x16, --fps and --speed > 0')
    args.size = (width, height)
    if '--loop' in mover_argv:
        raise GurdyError('--loop never ends; the demo needs a session that does')
    if not any(a.startswith('--wait-timeout') for a in mover_argv):
        mover_argv += ['--wait-timeout', '60']
    return args, mover_argv


def say(text):
    print('demo: %s' % text, flush=True)


# ----------------------------------------------------------------------------------- simulation
def start_simulation(real_time, log_path):
    return launching.start_launch('spawn_gurdy.launch', [
        'gui:=false', 'real_time_factor:=%s' % ('1.0' if real_time else '0')], log_path, say)


# ----------------------------------------------------------------------------------- session
def timed_mover(mover_args):
    """A JointMoverNode that notes the (sim, wall) time of its first command."""
    import rospy
    from my_gurdy_description.gait.ros_mover import JointMoverNode

    class TimedMover(JointMoverNode):
        first_send = None

        def send(self, targets):
            if self.first_send is None:
                self.first_send = (rospy.get_time(), time.time())
            super().send(targets)

    return TimedMover(mover_args)


def attach_moves(recording, results):
    """The mover's results as the recording's moves, started where the bag's moves start."""
    starts = [m.start for m in recording.moves]
    if len(starts) != len(results):          # two moves in a row with the same targets
        starts, t = [], recording.commands[0][0] if recording.commands else 0.0
        for r in results:
            starts.append(t)
            t += r.duration
    recording.moves = [MoveRecord(r.name, s, r.duration, r.arrived)
                       for r, s in zip(results, starts)]


class Session:
    """What a live run gives besides the bag: the mover's results and its sim / wall span."""

    def __init__(self, results, span, wall, error):
        self.results, self.span, self.wall, self.error = results, span, wall, error


def run_session(mover_argv, real_time, out):
    """Simulation up, the mover's session recorded into OUT/demo.bag, simulation down."""
    import rospy
    from my_gurdy_description.gait import ros_mover
    from my_gurdy_description.record.ros_recorder import BagRecorder, demo_topics
    from my_gurdy_description.tools import ros_master, screenshot

    mover_args = ros_mover.parse_args(mover_argv)
    log_path = os.path.join(out, FILES['sim_log'])
    os.environ.pop('ROS_MASTER_URI', None)                 # always a private master
    os.environ.setdefault('ROSCONSOLE_FORMAT', LOG_FORMAT)
    with ros_master.ensure() as uri, open(os.path.join(out, RECORD_LOG), 'w') as record_log:
        say('private ROS master at %s' % uri)
        sim = start_simulation(real_time, log_path)
        recorder = None
        try:
            launching.wait_sim_time_param(sim, log_path)
            rospy.init_node('gurdy_demo', disable_signals=True)     # now on sim time
            launching.wait_ready(sim, log_path, say=say)
            mover = timed_mover(mover_args)
            recorder = BagRecorder(os.path.join(out, FILES['bag']),
                                   demo_topics(mover.ns, mover.table.names), log=record_log)
            recorder.start()
            _wait_connected(mover, 2)            # each command topic: its controller and rosbag
            _let_sim_run(LEAD)                   # the GIF starts a little before the first move
            say('recording %s with rosbag record; moving (log lines: [level] [wall clock, sim '
                'time s])' % FILES['bag'])
            error = None
            try:
                summary = mover.run_session()
            except GurdyError as exc:
                error, summary = str(exc), None
            end = (rospy.get_time(), time.time())
            _let_sim_run(TAIL)
            first = mover.first_send or end
            return Session(summary.results if summary else [], (first[0], end[0]),
                           (first[1], end[1]), error)
        finally:
            try:
                if recorder is not None:
                    recorder.stop()
            finally:                             # the simulation stops even when the bag failed
                rospy.signal_shutdown('demo done')
                screenshot.stop_process_group(sim)


def _wait_connected(mover, subscribers, timeout=30.0):
    """Until every command publisher of the mover reaches `subscribers` subscribers (commands
    sent before rosbag has connected are not in the bag)."""
    deadline = time.monotonic() + timeout
    while any(p.get_num_connections() < subscribers for p in mover._pubs.values()):
        if time.monotonic() > deadline:
            raise GurdyError('rosbag record did not connect to the command topics within %.0f s'
                             % timeout)
        time.sleep(0.02)


def _let_sim_run(seconds, wall_cap=10.0):
    import rospy
    start, wall = rospy.get_time(), time.monotonic()
    while rospy.get_time() < start + seconds and time.monotonic() - wall < wall_cap:
        time.sleep(0.01)


# ----------------------------------------------------------------------------------- output
def check_free_space(out, needed=FREE_SPACE):
    """GurdyError (one line) unless the file system of `out` has `needed` bytes free."""
    try:
        st = os.statvfs(out)
    except OSError as exc:
        raise GurdyError('cannot use %s: %s' % (out, exc.strerror)) from None
    free = st.f_bavail * st.f_frsize
    if free < needed:
        raise GurdyError('%s has %.1f MB free: the demo needs %.0f MB (its bag, pictures and '
                         'logs); free some space or give --out DIR elsewhere'
                         % (out, free / 1e6, needed / 1e6))


def writing(path, write):
    """write() (which writes `path`), a failure said in one line naming the file; a partial
    file is removed."""
    try:
        return write()
    except OSError as exc:
        with contextlib.suppress(OSError):
            if os.path.isfile(path):
                os.remove(path)
        raise GurdyError('cannot write %s: %s' % (path, exc.strerror or exc)) from None


def make_pictures(recording, args):
    from my_gurdy_description.record import plot, render
    paths = {k: os.path.join(args.out, v) for k, v in FILES.items()}
    started = time.monotonic()
    frames = render.render_frames(recording, args.urdf, fps=args.fps, speed=args.speed,
                                  size=args.size)
    writing(paths['gif'], lambda: render.write_gif(frames, paths['gif'], fps=args.fps))
    say('wrote %s (%d frames, %dx%d, %g fps, x%g speed) in %.1f s'
        % (paths['gif'], len(frames), args.size[0], args.size[1], args.fps, args.speed,
           time.monotonic() - started))
    say('wrote %s' % writing(paths['still'], lambda: render.write_still(
        recording, args.urdf, paths['still'])))
    say('wrote %s' % writing(paths['plot'], lambda: plot.write_plot(recording, paths['plot'])))


def _main(argv):
    from my_gurdy_description.record.bag import recording_from_bag
    args, mover_argv = parse_args(argv)
    try:
        os.makedirs(args.out, exist_ok=True)
    except OSError as exc:
        raise GurdyError('cannot make %s: %s' % (args.out, exc.strerror)) from None
    check_free_space(args.out)
    started = time.monotonic()
    error = None
    if args.from_bag:
        recording = recording_from_bag(args.from_bag, args.urdf)
        measured = recording
    else:
        session = run_session(mover_argv, args.real_time, args.out)
        error = session.error
        bag = os.path.join(args.out, FILES['bag'])
        say('wrote %s (%.1f MB)' % (bag, os.path.getsize(bag) / 1e6))
        recording = recording_from_bag(bag, args.urdf)       # the pictures come from the bag
        measured = copy.copy(recording)                      # the summary: the mover's moves
        measured.session, measured.wall = session.span, session.wall
        attach_moves(measured, session.results)
    stats = run_stats(measured)
    if not args.no_pictures and recording.session:
        make_pictures(recording, args)
    print('\n=== Gurdy demo summary ===')
    for line in stats.lines():
        print('  ' + line)
    print('  wall time of the demo: %.1f s' % (time.monotonic() - started))
    failures = ([error] if error else []) + \
        (['not every move arrived'] if not stats.all_arrived else []) + \
        (['Gurdy ended upside down'] if stats.upside_down else [])
    if failures:
        raise GurdyError('the run failed: %s' % '; '.join(failures))


def main(argv=None):
    try:
        _main(sys.argv[1:] if argv is None else list(argv))
    except GurdyError as exc:
        print('demo: error: %s' % exc, file=sys.stderr)
        return 1
    except OSError as exc:      # a file the steps above did not name (a log, the output dir)
        print('demo: error: %s%s' % (exc.strerror or exc, ': %s' % exc.filename
                                     if exc.filename else ''), file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print('demo: interrupted', file=sys.stderr)
        return 130
    return 0


if __name__ == '__main__':
    sys.exit(main())
