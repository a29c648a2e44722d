"""A camera's rendering beside the stepping loop: a process of its own with its own pybullet DIRECT
client holding a copy of the world's bodies, fed the poses of each due step.

pybullet's TinyRenderer draws on the CPU: a 640x480 frame of Gurdy takes ~50 ms here, so inside the
loop a subscribed 30 Hz camera held the physics at a real-time factor of ~0.15. Gazebo renders in
a thread of its own too (sensors::SensorManager's rendering thread, gazebo11 SensorManager.cc);
here a process, because Python runs one thread at a time.

What the loop does at a camera's due step (CameraFrames.due, under the server's lock): read every
model's base pose (pybullet's inertial frame) and joint positions and the camera link's pose
(`snapshot`), and hand them over with the step's sim time:
  paced (real time or any real_time_factor): the loop goes on at once. One frame renders at a
      time; a due step that finds one in progress replaces the one waiting (the latest due step
      wins, the older one is skipped: never a queue), and every frame is stamped with the sim
      time of its own step, whenever it comes out.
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
class CameraFrames:
    """One camera's rendering process and the thread that talks to it (see the module
    docstring). `publish(time, pixel bytes)` runs in that thread for every frame, in order;
    `name` labels the log lines."""

    def __init__(self, camera, publish, name=None, timeout=WAIT_TIMEOUT):
        self.camera, self._publish = camera, publish
        self.name = name or camera.name
        self.timeout = timeout
        self._cond = threading.Condition()
        self._pending = None          # (ticket, time, snapshot) not handed to the worker yet
        self._submitted = self._finished = 0
        self._thread = self._proc = self._conn = self._sock = None
        self._loaded = set()          # keys the worker holds
        self.failed = None            # why the camera stopped (one line), once it has
        self.closed = False
        self.rendered = self.skipped = 0
        self._window = None           # (sim time, rendered) at the start of the rate window

    @property
    def pid(self):
        return self._proc.pid if self._proc is not None else None

    def due(self, time, frame, wait):
        """Hand over the snapshot `frame` of sim time `time`; wait: until its image is out."""
        with self._cond:
            if self.failed or self.closed:
                return
            if self._pending is not None:
                self.skipped += 1
            self._submitted += 1
            ticket = self._submitted
            self._pending = (ticket, time, frame)
            if self._thread is None:
                self._thread = threading.Thread(target=self._run, daemon=True,
                                                name='camera %s' % self.name)
                self._thread.start()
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

    # -- the talking thread --------------------------------------------------------------
    def _run(self):
        try:
            self._start()
            done = None         # (ticket, time, pixels) received, not yet published
            while True:
                with self._cond:    # the next frame: waited for only with nothing to publish
                    if done is None:
                        self._cond.wait_for(lambda: self._pending is not None or self.closed)
                    if self.closed or self.failed:
                        return
                    job, self._pending = self._pending, None
                if job is not None:
                    self._send(job[0], job[2])    # rendered while the previous one goes out
                if done is not None:
                    self._publish(done[1], done[2])
                    with self._cond:
                        self.rendered += 1
                        self._finished = done[0]
                        self._cond.notify_all()
                done = None if job is None else (job[0], job[1], self._receive(job[0]))
        except (WorkerError, OSError, EOFError) as e:
            self._fail(self._exit_reason(e))
        except Exception as e:      # publishing failed: the camera stops, the loop runs on
            self._fail('%s: %s' % (type(e).__name__, e))

    def _start(self):
        ours, theirs = socket.socketpair()
        for end in (ours, theirs):      # blocking file descriptors, whatever the default timeout
            end.setblocking(True)       # (rospy sets one) made them
        package_root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(
            __file__))))
        env = dict(os.environ)
        env['PYTHONPATH'] = os.pathsep.join(
            [package_root] + [p for p in env.get('PYTHONPATH', '').split(os.pathsep) if p])
        try:
            self._proc = subprocess.Popen(
                [sys.executable, '-m', __name__, str(theirs.fileno()),
                 str(_BASE_NICE + WORKER_NICE)],
                pass_fds=(theirs.fileno(),), stdin=subprocess.DEVNULL,
                stdout=subprocess.DEVNULL, env=env)
        finally:
            theirs.close()
        self._sock = ours
        self._conn = Connection(os.dup(ours.fileno()))
        if self.closed:                     # closed while starting
            raise WorkerError('closed')
        self._conn.send(('camera', self.camera))

    def _send(self, ticket, frame):
        pos, q, bodies = frame
        conn = self._conn
        keys = set()
        for key, spec, _, _, _ in bodies:
            keys.add(key)
            if key not in self._loaded:
                conn.send(('load', key, spec))
                self._loaded.add(key)
        for key in self._loaded - keys:
            conn.send(('remove', key))
        self._loaded = keys
        conn.send(('render', ticket, (pos, q), [b[:1] + b[2:] for b in bodies]))

    def _receive(self, ticket):
        reply = self._conn.recv()
        if reply[0] == 'error':
            raise WorkerError(reply[1])
        if reply[:2] != ('frame', ticket):
            raise WorkerError('unexpected reply %r' % (reply[:2],))
        return reply[2]

    def _exit_reason(self, error):
        if isinstance(error, WorkerError) and str(error) != 'closed':
            return 'rendering failed: %s' % error
        code = None
        if self._proc is not None:
            try:
                code = self._proc.wait(1.0)
            except subprocess.TimeoutExpired:
                pass
        if code is not None and code < 0:
            return 'the rendering process was killed (signal %d)' % -code
        if code is not None:
            return 'the rendering process exited (status %d)' % code
        return 'lost the rendering process (%s)' % (error or type(error).__name__)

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
        self._stop_process()

    def _stop_process(self):
        if self._sock is not None:
            try:
                self._sock.shutdown(socket.SHUT_RDWR)   # wakes a blocked receive; worker: EOF
            except OSError:
                pass
        if self._proc is not None and self._proc.poll() is None:
            if threading.current_thread() is not self._thread:
                try:
                    self._proc.wait(2.0)
                    return
                except subprocess.TimeoutExpired:
                    pass
            self._proc.kill()

    def close(self):
        """Stop the worker and the thread (the camera's model was deleted, the server exits)."""
        with self._cond:
            if self.closed:
                return
            self.closed = True
            self._cond.notify_all()
        self._stop_process()
        if self._thread is not None and self._thread is not threading.current_thread():
            self._thread.join(5.0)
        self._stop_process()        # a worker the thread started meanwhile
        for handle in (self._conn, self._sock):
            if handle is not None:
                handle.close()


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
    return serve(Connection(int(args[0])))


if __name__ == '__main__':
    sys.exit(main())
