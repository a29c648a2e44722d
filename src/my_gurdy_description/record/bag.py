"""A Recording from a rosbag: what `make demo` records, or what a user records with
`rosbag record` while Gurdy moves (the same pictures come out of both).

Read from the bag (any other topic is skipped):
  <ns>/joint_states                      joint angles (header stamps)
  <ns>/odom                              the base pose (header stamps); else /gazebo/model_states
                                         (the model's entry, at the record time); else /tf
                                         world -> base_link
  <ns>/<joint>_position_controller/command (std_msgs/Float64)  the commands, at their record time
                                         (sim time: rosbag record follows /use_sim_time)
A move starts when a command changes what a joint is commanded to (changes within SEND_WINDOW
of sim time are one move; resending the same targets is none), named `move k`. A move arrived
when a joint_states sample has every commanded joint within `tolerance` of its target (clamped
to the URDF limits, as the controller clamps it); its duration is from its start to that sample,
or to the next move's start (not arrived). The session runs from the first move to the end of
the last.
"""
import re

from ..errors import GurdyError
from .recording import MoveRecord, Recording

SEND_WINDOW = 0.05          # s of sim time: target changes closer together are one move
COMMAND = re.compile(r'^(?P<ns>.*)/(?P<joint>[^/]+)_position_controller/command$')
WORLD_FRAMES = ('world', 'odom', 'map')


def _open(path):
    import rosbag
    try:
        return rosbag.Bag(path)
    except (OSError, rosbag.ROSBagException) as exc:
        raise GurdyError('cannot read bag %s: %s' % (path, exc)) from None


def urdf_limits(urdf_path):
    """joint -> (lower, upper) of the URDF's limited joints."""
    from ..description.urdf_model import load_urdf
    model = load_urdf(urdf_path)
    return {j.name: (j.limit.lower, j.limit.upper) for j in model.joints.values()
            if j.limit is not None and j.type in ('revolute', 'prismatic')}


def recording_from_bag(path, urdf_path=None, namespace='/gurdy', model='gurdy', tolerance=0.1):
    """The Recording of a bag (see the module docstring); GurdyError when it holds no joint
    states or no base pose."""
    ns = '/' + namespace.strip('/')
    limits = urdf_limits(urdf_path) if urdf_path else {}
    joints, odom, states, tf, commands = [], [], [], [], []
    with _open(path) as bag:
        for topic, msg, stamp in bag.read_messages():
            if topic == ns + '/joint_states':
                joints.append((msg.header.stamp.to_sec(), dict(zip(msg.name, msg.position))))
            elif topic == ns + '/odom':
                odom.append((msg.header.stamp.to_sec(), msg.pose.pose))
            elif topic == '/gazebo/model_states' and model in msg.name:
                states.append((stamp.to_sec(), msg.pose[msg.name.index(model)]))
            elif topic == '/tf':
                tf += [(t.header.stamp.to_sec(), t.transform) for t in msg.transforms
                       if t.child_frame_id.lstrip('/') == 'base_link'
                       and t.header.frame_id.lstrip('/') in WORLD_FRAMES]
            else:
                match = COMMAND.match(topic)
                if match and match.group('ns') == ns and hasattr(msg, 'data'):
                    commands.append((stamp.to_sec(), match.group('joint'), float(msg.data)))
    if not joints:
        raise GurdyError('bag %s has no %s/joint_states' % (path, ns))
    names = list(joints[0][1])
    rec = Recording(names, {n: limits[n] for n in names if n in limits})
    for t, positions in sorted(joints, key=lambda s: s[0]):
        rec.add_joints(t, positions)
    base = _base_poses(odom, states, tf)
    if not base:
        raise GurdyError('bag %s has no base pose (%s/odom, /gazebo/model_states or /tf '
                         'world -> base_link)' % (path, ns))
    for t, pos, quat in base:
        rec.add_base(t, pos, quat)
    commands.sort(key=lambda c: c[0])
    for t, joint, value in commands:
        rec.add_command(t, {joint: value})
    rec.moves = derive_moves(rec, commands, tolerance)
    if rec.moves:
        last = rec.moves[-1]
        rec.session = (rec.moves[0].start, last.start + last.duration)
    rec.info = {'bag': path}
    return rec


def _base_poses(odom, states, tf):
    if odom or states:
        poses = odom or states
        return sorted(((t, (p.position.x, p.position.y, p.position.z),
                        (p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w))
                       for t, p in poses), key=lambda s: s[0])
    return sorted(((t, (tr.translation.x, tr.translation.y, tr.translation.z),
                    (tr.rotation.x, tr.rotation.y, tr.rotation.z, tr.rotation.w))
                   for t, tr in tf), key=lambda s: s[0])


def move_targets(commands, window=SEND_WINDOW):
    """[(start, {joint: target})]: where the commanded targets (time-sorted commands (time,
    joint, value)) change, and every joint's target once the changes of that move are in."""
    moves, state = [], {}
    for t, joint, value in commands:
        if state.get(joint) != value:
            if not moves or t - moves[-1][0] > window:
                moves.append((t, None))
            state[joint] = value
        if moves and t - moves[-1][0] <= window:
            moves[-1] = (moves[-1][0], dict(state))
    return moves


def derive_moves(rec, commands, tolerance):
    """MoveRecords of time-sorted commands and a Recording's joint samples (module docstring)."""
    t_joint, q = rec.joints_array()
    index = {n: i for i, n in enumerate(rec.joint_names)}
    end_of_data = float(t_joint[-1]) if len(t_joint) else 0.0
    targets = move_targets(commands)
    moves = []
    for k, (start, goal) in enumerate(targets):
        until = targets[k + 1][0] if k + 1 < len(targets) else end_of_data
        goal = {j: _clamp(v, rec.limits.get(j)) for j, v in goal.items() if j in index}
        arrival = next((float(t_joint[i]) for i in range(len(t_joint))
                        if start <= t_joint[i] <= until
                        and all(abs(q[i, index[j]] - v) <= tolerance for j, v in goal.items())),
                       None)
        name = 'move %d' % (k + 1)
        moves.append(MoveRecord(name, start, until - start, False) if arrival is None else
                     MoveRecord(name, start, arrival - start, True))
    return moves


def _clamp(value, limits):
    if not limits:
        return value
    return min(max(value, limits[0]), limits[1])
