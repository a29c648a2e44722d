"""The web view's server: inside the simulation server, it reads every model's state the way the
server's plugins do (under the server's lock, from the world), and serves the page.

Why in the simulation server and not a separate node: only the simulator knows every model's
URDF (spawned from any parameter, file or stdin) and the pose of every model, and it can read
them at the view's rate without publishing /gazebo/model_states every step. Why server-sent
events and not a websocket: the stream is one-way (state out), controls are ordinary POSTs, and
both are plain HTTP served by Python's standard library, with the browser's EventSource
reconnecting by itself. The controls call the /gazebo services through ROS, as a user's
`rosservice call` would.

Parameters of the server node (`~x` = /gazebo/x): ~web (false), ~web_host (127.0.0.1),
~web_port (8080; 0 = any free port), ~web_rate (60 Hz wall: states sent per second);
once serving, ~web_url holds the page's address.
"""
import http.server
import json
import socket
import threading
import time
from urllib.parse import urlsplit

import rospy
from std_srvs.srv import Empty

from ..errors import GurdyError
from . import messages
from .site import Site, content_type, host_allowed

MAX_CLIENTS = 8             # streams served at once
MAX_BODY = 4096             # bytes of a control request
SERVICES = {'play': 'unpause_physics', 'pause': 'pause_physics', 'reset': 'reset_simulation'}
STEP_SERVICE = 'step_physics'


class Latest:
    """The newest state event, for every stream: a slow client skips states, it never queues
    them (what it shows stays as fresh as its own speed allows)."""

    def __init__(self):
        self.cond = threading.Condition()
        self.seq, self.version, self.data, self.closed = 0, -1, None, False

    def put(self, version, data):
        with self.cond:
            self.seq += 1
            self.version, self.data = version, data
            self.cond.notify_all()

    def get(self, after, timeout):
        """(seq, version, data) newer than `after`, or data None after `timeout` s or close."""
        with self.cond:
            self.cond.wait_for(lambda: self.seq > after or self.closed, timeout)
            if self.closed or self.seq <= after:
                return after, self.version, None
            return self.seq, self.version, self.data

    def close(self):
        with self.cond:
            self.closed = True
            self.cond.notify_all()


class WebView:
    """Serves the page of `server` (a GazeboServer: .lock, .world, .paused) on host:port."""

    def __init__(self, server, host='127.0.0.1', port=8080, rate=60.0, site=None):
        if not rate > 0:
            raise GurdyError('web view: web_rate must be > 0, got %r' % (rate,))
        self.server, self.world = server, server.world
        self.site = site or Site.of_package()
        missing = self.site.missing()
        if missing:
            raise GurdyError('web view: %s missing (made by make setup)' % ', '.join(missing))
        self.period = 1.0 / float(rate)
        self.version, self._scene = 0, None
        self.latest = Latest()
        self.clients, self.closed = 0, False
        self._clients_lock = threading.Lock()
        self._wake = threading.Event()
        self._step_name = rospy.resolve_name('~' + STEP_SERVICE)
        try:
            self.httpd = _HttpServer((host, int(port)), _Handler)
        except (OSError, OverflowError, ValueError) as e:
            raise GurdyError('web view: cannot serve on %s:%s: %s' % (host, port, e)) from None
        self.httpd.view = self
        self.host, self.port = host, self.httpd.server_address[1]
        self.world.subscribe(self._world_event)
        self._threads = [threading.Thread(target=self.httpd.serve_forever, name='web_http', daemon=True),
                         threading.Thread(target=self._sample_loop, name='web_sampler', daemon=True)]
        for t in self._threads:
            t.start()

    @property
    def url(self):
        host = '[%s]' % self.host if ':' in self.host else self.host
        return 'http://%s:%d/' % (host, self.port)

    # ---- what the page shows ----------------------------------------------------------------
    def _world_event(self, event, robot):
        if event in ('spawn', 'delete'):     # called under the server's lock
            self.version += 1
            self._scene = None

    def scene(self):
        """The scene message (models' visual URDFs), rebuilt after a spawn or delete. Only the
        models are read under the server's lock: the URDFs are made and the master asked about
        the stepping service outside it, so the loop never waits for either."""
        scene = self._scene
        if scene is not None and scene['version'] == self.version:
            return scene
        with self.server.lock:
            version = self.version
            held = [(name, robot.parsed.root_link, list(robot.moving_joints), robot.parsed.xml)
                    for name, robot in self.world.models.items()]
        models = []
        for name, root, joints, xml in held:
            urdf, hidden = messages.visual_urdf(xml, self.site.mesh_url)
            models.append({'name': name, 'root': root, 'joints': joints, 'urdf': urdf,
                           'hidden_meshes': hidden})
        scene = messages.scene_message(version, models, self._step_available())
        self._scene = scene
        return scene

    def sample(self):
        """The state message now: every model's root pose and joints, read under the lock."""
        with self.server.lock:
            if self.closed:
                return None
            states = []
            for robot in self.world.models.values():
                joints = robot.joint_positions()
                pos, q = robot.base_pose()
                states.append(messages.model_state(pos, q, [joints[j] for j in robot.moving_joints]))
            return messages.state_message(self.version, self.world.time, time.time(),
                                          self.server.paused, states)

    def _sample_loop(self):
        deadline = time.monotonic()
        while not self.closed:
            if self.clients == 0:
                self._wake.wait(0.5)
                self._wake.clear()
                deadline = time.monotonic()
                continue
            state = self.sample()
            if state is None:
                break
            self.latest.put(state['v'], messages.sse_event('state', state))
            deadline += self.period
            delay = deadline - time.monotonic()
            if delay > 0:
                time.sleep(delay)
            else:
                deadline = time.monotonic()   # late (a loaded machine): do not try to catch up

    # ---- controls ---------------------------------------------------------------------------
    def _step_service_type(self):
        try:
            from gurdy_msgs.srv import StepPhysics
        except ImportError:
            return None
        return StepPhysics

    def _step_available(self):
        if self._step_service_type() is None:
            return False
        try:
            import rosgraph
            rosgraph.Master(rospy.get_name()).lookupService(self._step_name)
            return True
        except Exception:   # not registered (yet), or no master
            return False

    def control(self, command):
        """(ok, message) after calling the service for a messages.Control."""
        try:
            if command.action == 'step':
                srv_type = self._step_service_type()
                if srv_type is None or not self._step_available():
                    return False, 'the simulator has no %s service' % self._step_name
                reply = rospy.ServiceProxy(self._step_name, srv_type)(steps=command.steps)
                return bool(reply.success), reply.status_message
            name = rospy.resolve_name('~' + SERVICES[command.action])
            rospy.ServiceProxy(name, Empty)()
            return True, 'called %s' % name
        except (rospy.ServiceException, rospy.ROSException) as e:
            return False, 'service call failed: %s' % e

    # ---- streams ----------------------------------------------------------------------------
    def add_client(self):
        with self._clients_lock:
            if self.clients >= MAX_CLIENTS:
                return False
            self.clients += 1
        self._wake.set()
        return True

    def remove_client(self):
        with self._clients_lock:
            self.clients -= 1

    def close(self):
        """Stop serving. Call without holding the server's lock (the sampler may wait for it)."""
        if self.closed:
            return
        self.closed = True
        self._wake.set()
        self.latest.close()
        self.httpd.shutdown()
        self.httpd.server_close()


class _HttpServer(http.server.ThreadingHTTPServer):
    daemon_threads = True

    def __init__(self, address, handler):
        if ':' in address[0]:
            self.address_family = socket.AF_INET6
        super().__init__(address, handler)


class _Handler(http.server.BaseHTTPRequestHandler):
    server_version = 'gurdy-web-view'
    timeout = 10.0          # s: a client that stops reading is dropped

    def log_message(self, fmt, *args):
        rospy.logdebug('web view: ' + fmt, *args)

    @property
    def view(self):
        return self.server.view

    def _host_ok(self):
        if host_allowed(self.headers.get('Host'), self.view.host, self.view.port):
            return True
        self._reply_json(403, {'ok': False, 'message': 'unknown Host header'})
        return False

    def _reply(self, code, body, ctype):
        self.send_response(code)
        self.send_header('Content-Type', ctype)
        self.send_header('Content-Length', str(len(body)))
        self.send_header('Cache-Control', 'no-cache')
        self.send_header('X-Content-Type-Options', 'nosniff')
        self.end_headers()
        self.wfile.write(body)

    def _reply_json(self, code, payload):
        self._reply(code, json.dumps(payload).encode(), 'application/json')

    def do_GET(self):
        if not self._host_ok():
            return
        path = urlsplit(self.path).path
        if path == '/api/stream':
            return self._stream()
        if path == '/api/scene':
            return self._reply_json(200, self.view.scene())
        if path == '/api/state':
            return self._reply_json(200, self.view.sample())
        filename = self.view.site.resolve(self.path)
        if filename is None:
            return self._reply_json(404, {'ok': False, 'message': 'not found'})
        with open(filename, 'rb') as f:
            body = f.read()
        self._reply(200, body, content_type(filename))

    def do_POST(self):
        if not self._host_ok():
            return
        if urlsplit(self.path).path != '/api/control':
            return self._reply_json(404, {'ok': False, 'message': 'not found'})
        if self.headers.get_content_type() != 'application/json':
            return self._reply_json(415, {'ok': False, 'message': 'send application/json'})
        try:
            length = int(self.headers.get('Content-Length', ''))
        except ValueError:
            return self._reply_json(411, {'ok': False, 'message': 'Content-Length needed'})
        if not 0 <= length <= MAX_BODY:
            return self._reply_json(413, {'ok': False, 'message': 'body too long'})
        try:
            command = messages.parse_control(self.rfile.read(length))
        except ValueError as e:
            return self._reply_json(400, {'ok': False, 'message': str(e)})
        ok, message = self.view.control(command)
        self._reply_json(200, {'ok': ok, 'message': message})

    def _stream(self):
        view = self.view
        if not view.add_client():
            return self._reply_json(503, {'ok': False, 'message': 'too many viewers'})
        try:
            self.send_response(200)
            self.send_header('Content-Type', 'text/event-stream')
            self.send_header('Cache-Control', 'no-cache')
            self.end_headers()
            seq, shown = 0, None
            while not view.closed:
                seq, version, data = view.latest.get(seq, timeout=1.0)
                if data is None:
                    self.wfile.write(b': idle\n\n')
                    self.wfile.flush()
                    continue
                if version != shown:
                    scene = view.scene()
                    self.wfile.write(messages.sse_event('scene', scene))
                    shown = scene['version']
                    if shown != version:
                        continue        # the state is older than the scene: wait for the next
                self.wfile.write(data)
                self.wfile.flush()
        except (OSError, ValueError):
            pass                        # the page went away
        finally:
            view.remove_client()


def start_from_params():
    """The server node's ~web* parameters -> (host, port, rate), or None when ~web is false."""
    if not rospy.get_param('~web', False):
        return None
    return (str(rospy.get_param('~web_host', '127.0.0.1')), int(rospy.get_param('~web_port', 8080)),
            float(rospy.get_param('~web_rate', 60.0)))


def start(server):
    """The web view of a GazeboServer if its parameters ask for one (None otherwise, or when it
    cannot serve: one error line, the simulation runs on)."""
    options = start_from_params()
    if options is None:
        return None
    try:
        view = WebView(server, *options)
    except GurdyError as e:
        rospy.logerr('%s', e)
        return None
    rospy.set_param('~web_url', view.url)
    rospy.loginfo('web view: %s', view.url)
    return view
