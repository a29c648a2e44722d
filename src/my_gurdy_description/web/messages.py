"""What the web view sends and accepts, as plain data (ROS-free).

Server-sent events on /api/stream:
  event `scene`  {"version": n, "step": bool, "models": [{"name", "root", "joints": [...],
                  "urdf": text, "hidden_meshes": [...]}, ...]}
                 sent first and whenever a model is spawned or deleted; `urdf` is the model's
                 visual URDF (only what the page draws: DRAWN in description/urdf_edit.py)
                 with each mesh at the URL the view serves it, at most MAX_URDF characters; a
                 visual whose mesh the view does not serve is dropped and named in
                 hidden_meshes. `step`: whether the simulator has the stepping service.
  event `state`  {"v": scene version, "t": sim time, "w": wall time (s since the epoch) when the
                  state was read, "paused": bool,
                  "m": [[x, y, z, qx, qy, qz, qw, joint..., ] per model in scene order]}
                 the root link's world pose and the joint positions in the scene's joint order;
                 a value that is not finite is null.
POST /api/control with a JSON body {"action": "play"|"pause"|"reset"|"step", "steps": n}.
"""
import json
import math
from collections import namedtuple

from ..description import urdf_edit

ACTIONS = ('play', 'pause', 'reset', 'step')
MAX_STEPS = 100000
DIGITS = 6          # metres and radians to 1e-6 in the stream

Control = namedtuple('Control', 'action steps')


# characters of one model's visual URDF on a page: Gurdy's is ~6 000; a larger one goes as its
# links and joints only (nothing drawn), named in `hidden_meshes` as "(visuals: N characters)"
MAX_URDF = 1000000


def visual_urdf(xml_text, mesh_url):
    """(the model's URDF with only what the page draws (description/urdf_edit.py's DRAWN), at
    most MAX_URDF characters, meshes named by URL; hidden mesh filenames). mesh_url(filename)
    gives the served URL or None."""
    return urdf_edit.visual_urdf(xml_text, mesh_url, MAX_URDF)


def scene_message(version, models, step_available):
    """models: dicts with name, root, joints, urdf, hidden_meshes."""
    return {'version': version, 'step': bool(step_available), 'models': list(models)}


def _num(value):
    value = float(value)
    return round(value, DIGITS) if math.isfinite(value) else None


def model_state(position, orientation, joint_values):
    """One model's entry of a state message."""
    return [_num(v) for v in position] + [_num(v) for v in orientation] + \
        [_num(v) for v in joint_values]


def state_message(version, sim_time, wall_time, paused, model_states):
    return {'v': version, 't': round(float(sim_time), 9), 'w': round(float(wall_time), 6),
            'paused': bool(paused), 'm': list(model_states)}


def sse_event(name, payload):
    """One server-sent event (bytes), its data one line of compact JSON."""
    data = json.dumps(payload, separators=(',', ':'), allow_nan=False)
    return ('event: %s\ndata: %s\n\n' % (name, data)).encode()


def parse_control(body):
    """A Control from a POST body (bytes); ValueError with a one-line reason when malformed."""
    try:
        request = json.loads(body.decode('utf-8'))
    except (UnicodeDecodeError, ValueError):
        raise ValueError('the body is not JSON') from None
    if not isinstance(request, dict):
        raise ValueError('the body must be a JSON object')
    action = request.get('action')
    if action not in ACTIONS:
        raise ValueError('action must be one of %s, got %r' % (', '.join(ACTIONS), action))
    steps = request.get('steps', 1)
    if action == 'step':
        if isinstance(steps, bool) or not isinstance(steps, int) or not 1 <= steps <= MAX_STEPS:
            raise ValueError('steps must be a whole number from 1 to %d, got %r' % (MAX_STEPS, steps))
    else:
        steps = 0
    return Control(action, steps)
