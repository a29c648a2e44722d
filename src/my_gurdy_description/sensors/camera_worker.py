"""A camera's rendering beside the stepping loop: processes of its own (PROCESSES, two where two
cores are), each with a pybullet DIRECT client holding a copy of the world's bodies, fed the poses
of each due step.

pybullet's TinyRenderer draws on the CPU: a 640x480 frame of Gurdy takes ~50 ms here, so inside the
loop a subscribed 30 Hz camera kept the physics far from real time. Gazebo renders
beside its physics too: image sensors update in gzserver's main thread (Server::Run ->
sensors::run_once -> SensorManager::Update -> ImageSensorContainer::Update, gazebo11
gazebo/sensors/SensorManager.cc), the physics in the world's own thread. Here processes, because
Python runs one thread at a time.

What the loop does at a camera's due step (CameraFrames.due, under the server's lock): read every
model's base pose (pybullet's inertial frame) and joint positions and the camera link's pose
(`snapshot`), and hand them over with the step's sim time:
  paced (real time or any real_time_factor): the loop goes on at once. A frame renders in each
      process at most; a due step that finds them all busy replaces the one waiting (the latest
      due step wins, the older one is skipped: never a queue). Frames come out in the order of
      their steps, each stamped with the sim time of its own step.
  deterministic (fast mode, stepped while paused): the loop waits for the frame, so the images
      are those of in-loop rendering, bit for bit (the worker's bodies are loaded from the same
      URDF text and set to the same base poses and joint positions; tested).
The worker learns the models from the snapshots: a model it has not seen is loaded (the URDF
text pybullet got, or the ground plane), a model gone is removed, so spawns, deletes and
reset_simulation reach it with the next frame. Visuals are those loadURDF gives (the world never
changes a visual shape afterwards).

Protocol (pickled over a socket pair; parent -> worker):
  ('camera', CameraModel)                                  first
  ('load', key, ('urdf', name, text, fixed) | ('plane', normal))
  ('remove', key)
  ('render', frame, (position, quaternion), [(key, base position, base quaternion, joints)])
worker -> parent: ('frame', frame, pixel bytes) | ('error', one line).
The worker exits at the end of its socket (the server exited, however it ended; so no orphan),
after reporting an error, and ignores SIGINT (a terminal's Ctrl-C reaches the server, which
closes it). A worker that fails or exits is one error line in the server's log: that camera stops
publishing, the simulation runs on.

    python3 -m my_gurdy_description.bench.camera    (real-time factor with and without a
                                                     subscribed 640x480 camera, achieved rate)
"""
import collections
import itertools
import logging
import os
import signal
import socket
import subprocess
import sys
import threading
import weakref
from multiprocessing.connection import Connection
from types import SimpleNamespace

LOG = logging.getLogger(__name__)
# s of wall time the loop waits for a frame in deterministic mode before it declares the worker
# hung (the first frame includes the worker's start, ~0.3 s of CPU)
WAIT_TIMEOUT = 30.0
# the worker's niceness above the server's: on a loaded machine the physics gets the CPU first
WORKER_NICE = 10
# processes per camera: two frames in flight, ~30 Hz of 640x480 (a frame ~50 ms) where a second
# core is free
PROCESSES = min(2, os.cpu_count() or 1)
RATE_LOG_PERIOD = 10.0      # s sim between two lines with the achieved rate (paced)
_BASE_NICE = os.nice(0)
_KEYS = weakref.WeakKeyDictionary()     # model object -> key in the workers' copies
_NEXT_KEY = itertools.count(1)


# ---------------------------------------------------------------------------------- snapshots
def _key(model):
    key = _KEYS.get(model)
    if key is None:
        key = _KEYS[model] = next(_NEXT_KEY)
    return key


def _body_spec(model):
    """How the worker loads a model: the ground plane, or the URDF text pybullet got."""
    from ..sim.ground import GroundPlane
    if isinstance(model, GroundPlane):
        return ('plane', model.normal)
    return ('urdf', model.parsed.name, model.parsed.xml, model.static)


def snapshot(world, robot, link):
    """What a frame needs, read now: the camera link's world pose and, per model of the world,
    (key, spec, base position, base quaternion, joint positions in pybullet index order)."""
    import pybullet as p
    from .camera import link_frame_pose
    cid = world.client
    bodies = []
    for model in world.models.values():
        pos, q = p.getBasePositionAndOrientation(model.body_id, physicsClientId=cid)
        indices = sorted(model.joint_index.values())
        joints = tuple(s[0] for s in p.getJointStates(model.body_id, indices,
                                                      physicsClientId=cid)) if indices else ()
        bodies.append((_key(model), _body_spec(model), pos, q, joints))
    pose = link_frame_pose(cid, robot.body_id, robot.link_index[link])
    return tuple(pose[0]), tuple(pose[1]), bodies


class WorkerError(Exception):
    """The worker reported an error or went away."""


# ------------------------------------------------------------------------------ parent side
class _Process:
    """One rendering process, the parent's end of its socket and the models it holds."""

    def __init__(self, camera):
        ours, theirs = socket.socketpair()
        for end in (ours, theirs):      # blocking file descriptors, whatever the default timeout
            end.setblocking(True)       # (rospy sets one) made them
        package_root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(
            __file__))))
        env = dict(os.environ)
        env['PYTHONPATH'] = os.pathsep.join(
            [package_root] + [p for p in env.get('PYTHONPATH', '').split(os.pathsep) if p])
        try:
            self.proc = subprocess.Popen(
                [sys.executable, '-m', __name__, str(theirs.fileno()),
                 str(_BASE_NICE + WORKER_NICE)],
                pass_fds=(theirs.fileno(),), stdin=subprocess.DEVNULL,
                stdout=subprocess.DEVNULL, env=env)
        except OSError:
            ours.close()
            raise
        finally:
            theirs.close()
        self.sock = ours
        self.conn = Connection(os.dup(ours.fileno()))
        self.loaded = set()             # keys of the models it holds
        self.conn.send(('camera', camera))

    def send(self, ticket, frame):
        """The models it lacks or holds in vain, then the frame's poses."""
        pos, q, bodies = frame
        conn = self.conn
        keys = set()
        for key, spec, _, _, _ in bodies:
            keys.add(key)
            if key not in self.loaded:
                conn.send(('load', key, spec))
                self.loaded.add(key)
        for key in self.loaded - keys:
            conn.send(('remove', key))
        self.loaded = keys
        conn.send(('render', ticket, (pos, q), [b[:1] + b[2:] for b in bodies]))

    def receive(self, ticket):
        reply = self.conn.recv()
        if reply[0] == 'error':
            raise WorkerError('rendering failed: %s' % reply[1])
        if reply[:2] != ('frame', ticket):
            raise WorkerError('rendering failed: unexpected reply %r' % (reply[:2],))
        return reply[2]

    def exited(self):
        """True once the process has ended (a zombie counts): os.waitid without reaping it, so
        no other thread's wait on the same Popen can hide it (Popen.poll answers None while
        another thread holds its wait lock)."""
        if self.proc.returncode is not None:
            return True
        try:
            return os.waitid(os.P_PID, self.proc.pid,
                             os.WEXITED | os.WNOHANG | os.WNOWAIT) is not None
        except ChildProcessError:
            return True

    def exit_reason(self, error=None, timeout=1.0):
        """Why it is gone, in a few words (None while it runs)."""
        if isinstance(error, WorkerError):
            return str(error)
        try:
            code = self.proc.wait(timeout) if timeout else self.proc.poll()
        except subprocess.TimeoutExpired:
            code = None
        if code is None:
            return None if error is None else 'lost the rendering process (%s)' % (
                error or type(error).__name__)
        if code < 0:
            return 'the rendering process was killed (signal %d)' % -code
        return 'the rendering process exited (status %d)' % code

    def stop(self, grace):
        """End of its socket (it exits at once when idle), then kill it after `grace` s."""
        try:
            self.sock.shutdown(socket.SHUT_RDWR)      # also wakes a receive blocked on it
        except OSError:
            pass
        try:
            self.proc.wait(grace)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()

    def close(self):
        self.conn.close()
        self.sock.close()


class CameraFrames:
    """One camera's rendering processes and the threads that talk to them, one each (see the
    module docstring). `publish(time, pixel bytes)` runs in those threads for every frame, one
    at a time, in the order of the frames' steps; `name` labels the log lines."""

    def __init__(self, camera, publish, name=None, processes=PROCESSES, timeout=WAIT_TIMEOUT):
        self.camera, self._publish = camera, publish
        self.name = name or camera.name
        self.processes, self.timeout = processes, timeout
        self._cond = threading.Condition()
        self._pending = None          # (ticket, time, snapshot) not handed to a worker yet
        self._submitted = self._finished = 0
        self._order = collections.deque()   # tickets handed out, not yet published, in order
        self._threads, self._workers = [], []
        self.failed = None            # why the camera stopped (one line), once it has
        self.closed = False
        self.rendered = self.skipped = 0
        self._window = None           # (sim time, rendered, last due time): the rate window

    @property
    def pids(self):
        return [w.proc.pid for w in self._workers]

    def due(self, time, frame, wait):
        """Hand over the snapshot `frame` of sim time `time`; wait: until its image is out."""
        with self._cond:
            if self.failed or self.closed:
                return
            for worker in self._workers:
                if worker.exited():
                    self._fail_locked(worker.exit_reason())
                    return
            if self._pending is not None:
                self.skipped += 1
            self._submitted += 1
            ticket = self._submitted
            self._pending = (ticket, time, frame)
            if not self._threads:
                for k in range(self.processes):
                    self._threads.append(threading.Thread(
                        target=self._run, daemon=True, name='camera %s %d' % (self.name, k)))
                    self._threads[-1].start()
            self._cond.notify_all()
            if wait and not self._cond.wait_for(
                    lambda: self._finished >= ticket or self.failed or self.closed,
                    self.timeout):
                self._fail_locked('no image within %.0f s' % self.timeout)
        if not wait:
            self._account(time)

    def _account(self, time):
        """The achieved rate in a log line every RATE_LOG_PERIOD s of sim time (paced)."""
        if self._window is None or time < self._window[0] or \
                time - self._window[2] > 1.0:   # a reset, or a pause in subscribing
            self._window = (time, self.rendered, time)
            return
        start, rendered, _ = self._window
        self._window = (start, rendered, time)
        if time - start >= RATE_LOG_PERIOD:
            rate = self.camera.publish_rate
            LOG.info('camera %s: %.1f images/s published of %s requested (%dx%d, rendered '
                     'beside the physics; a frame not out in time is skipped)', self.name,
                     (self.rendered - rendered) / (time - start),
                     '%g' % rate if rate else 'every step', self.camera.width,
                     self.camera.height)
            self._window = (time, self.rendered, time)

    # -- the talking threads ------------------------------------------------------------
    def _run(self):
        worker = None
        try:
            worker = _Process(self.camera)  # started here: the loop never waits for a start
            with self._cond:
                self._workers.append(worker)
                if self.closed:
                    return
            while True:
                with self._cond:
                    self._cond.wait_for(lambda: self._pending is not None or self.closed
                                        or self.failed)
                    if self.closed or self.failed:
                        return
                    (ticket, time, frame), self._pending = self._pending, None
                    self._order.append(ticket)
                worker.send(ticket, frame)
                pixels = worker.receive(ticket)
                with self._cond:            # the frames before it out first
                    self._cond.wait_for(lambda: self._order[0] == ticket or self.closed
                                        or self.failed)
                    if self.closed or self.failed:
                        return
                self._publish(time, pixels)
                with self._cond:
                    self._order.popleft()
                    self.rendered += 1
                    self._finished = ticket
                    self._cond.notify_all()
        except (WorkerError, OSError, EOFError) as e:
            self._fail(worker.exit_reason(e) if worker is not None
                       else 'cannot start the rendering process (%s)' % e)
        except Exception as e:      # publishing failed: the camera stops, the loop runs on
            self._fail('%s: %s' % (type(e).__name__, e))

    # -- stopping -----------------------------------------------------------------------
    def _fail(self, reason):
        with self._cond:
            self._fail_locked(reason)

    def _fail_locked(self, reason):
        if self.failed or self.closed:
            return
        self.failed = reason
        self._cond.notify_all()
        LOG.error('camera %s: %s; the camera stops, the simulation runs on', self.name, reason)
        for worker in self._workers:
            try:
                worker.sock.shutdown(socket.SHUT_RDWR)   # the threads' receives return
            except OSError:
                pass

    def close(self):
        """Stop the workers and the threads (the camera's model was deleted, the server exits)."""
        with self._cond:
            if self.closed:
                return
            self.closed = True
            self._cond.notify_all()
            workers = list(self._workers)
        for worker in workers:
            worker.stop(2.0)
        for thread in self._threads:
            if thread is not threading.current_thread():
                thread.join(5.0)
        for worker in self._workers:    # those a thread started meanwhile too
            worker.stop(2.0)
            worker.close()


# ------------------------------------------------------------------------------ worker side
def _load(cid, spec):
    """A model's body in the worker's client: (body id, moving joints in index order)."""
    import pybullet as p
    if spec[0] == 'plane':
        from ..sim.ground import plane_body
        return plane_body(cid, spec[1], (0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0)), []
    from ..sim.urdf_loader import written
    _, name, text, fixed = spec
    # The inertial frames from the file, as sim/robot.py loads the model: pybullet's base pose
    # is the root's inertial frame, and the poses sent are the world's.
    with written(SimpleNamespace(name=name, xml=text)) as path:
        body = p.loadURDF(path, flags=p.URDF_USE_INERTIA_FROM_FILE, useFixedBase=fixed,
                          physicsClientId=cid)
    moving = [i for i in range(p.getNumJoints(body, physicsClientId=cid))
              if p.getJointInfo(body, i, physicsClientId=cid)[2] != p.JOINT_FIXED]
    return body, moving


def serve(conn):
    """The worker's loop over the protocol (see the module docstring), until EOF."""
    import pybullet as p
    cid = p.connect(p.DIRECT)
    camera, bodies = None, {}
    try:
        while True:
            try:
                message = conn.recv()
            except (EOFError, OSError):
                return 0
            kind = reply = None
            try:
                kind = message[0]
                if kind == 'camera':
                    camera = message[1]
                elif kind == 'load':
                    bodies[message[1]] = _load(cid, message[2])
                elif kind == 'remove':
                    p.removeBody(bodies.pop(message[1])[0], physicsClientId=cid)
                elif kind == 'render':
                    _, frame, (pos, q), poses = message
                    for key, base_pos, base_q, joints in poses:
                        body, moving = bodies[key]
                        p.resetBasePositionAndOrientation(body, base_pos, base_q,
                                                          physicsClientId=cid)
                        for index, value in zip(moving, joints):
                            p.resetJointState(body, index, value, 0.0, physicsClientId=cid)
                    reply = ('frame', frame, camera.render(cid, pos, q).tobytes())
                else:
                    raise ValueError('unknown message %r' % (kind,))
            except Exception as e:
                reply = ('error', ('%s: %s' % (type(e).__name__, e)).splitlines()[0])
            if reply is not None:
                try:
                    conn.send(reply)
                except OSError:
                    return 0
                if reply[0] == 'error':
                    return 1
    finally:
        p.disconnect(physicsClientId=cid)


def main(argv=None):
    args = sys.argv[1:] if argv is None else argv
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        os.setpriority(os.PRIO_PROCESS, 0, max(int(args[1]), os.nice(0)))
    except (OSError, IndexError, ValueError):
        pass
    _quiet_import('pybullet')   # its build-time banner: the server's log has it once already
    return serve(Connection(int(args[0])))


def _quiet_import(module):
    """Import `module` with file descriptor 2 (C-level stderr) on /dev/null meanwhile."""
    saved, devnull = os.dup(2), os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 2)
        __import__(module)
    finally:
        os.dup2(saved, 2)
        os.close(saved)
        os.close(devnull)


if __name__ == '__main__':
    sys.exit(main())
