"""kill -9 faults for the reliability run (bench/soak.py), on gurdy_hop.launch at real time: each
node is killed with SIGKILL and started again with the command line roslaunch gave it; every
client must exit or recover with a clear line (no traceback) within its bound, and the world must
come back consistent (one Gurdy, its controllers running, joint_states and /tf flowing).

  server     killed while the mover runs: the spawner exits in one line (its controller manager
             is gone), the mover exits 1 in one line within its --wait-timeout, the
             robot_state_publisher waits; then the server, spawn_model and the spawner are
             started again: Gurdy is back, standing, with every controller running, and /tf
             flows again
  spawner    killed: the controllers run on; a spawner started again exits 1 in one line
             (they are still loaded)
  robot_state_publisher  killed and started again: /tf flows again
  mover      killed in the middle of its moves: the world keeps its state; started again, it
             does its moves and exits 0
"""
import math
import time

from ..sim_math import tilt_from_quaternion
from . import soak_graph as sg
from .soak import NS, Row, say

WAIT_TIMEOUT = 10.0          # the mover's --wait-timeout in this session (gurdy_hop.launch arg)
SLACK = 20.0                 # wall s a client may take beyond its own timeout


def _finished(proc, bound):
    """(exit code or None if it still runs after `bound` wall s, seconds taken)."""
    start = time.monotonic()
    try:
        code = proc.wait(timeout=bound)
    except Exception:            # subprocess.TimeoutExpired: it hangs
        code = None
    return code, time.monotonic() - start


def _log_lines(path, since):
    with open(path, errors='replace') as f:
        f.seek(since)
        return f.read().splitlines()


def _clear(lines, needle):
    """Exactly one line with `needle` and no traceback in the lines."""
    return sum(needle in l for l in lines) == 1 and not any('Traceback' in l for l in lines)


def _flowing(watch, seconds=2.0):
    count = watch.count
    time.sleep(seconds)
    return watch.count > count


def _standing(session):
    q = session.model_state().pose.orientation
    return math.degrees(tilt_from_quaternion((q.x, q.y, q.z, q.w)))


def _run_logged(session, node, name):
    log = sg.artifacts_log('soak_fault_%s.log' % name)
    return session.graph.run(node, log), log


def faults(session):
    from tf2_msgs.msg import TFMessage
    tf = sg.TopicWatch('/tf', TFMessage)
    rows = []
    try:
        rows += _server(session, tf)
        rows += _spawner(session)
        rows += _state_publisher(session, tf)
        rows += _mover(session)
    finally:
        tf.close()
    return rows


def _server(session, tf):
    say('faults: the server')
    mover, mover_log = _run_logged(session, 'gurdy_joint_mover', 'mover_server')
    sg.wait_for('mover running', lambda: sg.node_pid('/gurdy_joint_mover'), 30.0)
    time.sleep(1.0)
    graph = session.graph
    spawner_pid = sg.node_pid(graph.full_name('controller_spawner'))
    mark = _size(session.log)
    graph.kill9('gazebo')
    code, took = _finished(mover, WAIT_TIMEOUT + SLACK)
    with open(mover_log, errors='replace') as f:
        mover_lines = f.read().splitlines()
    rows = [Row('faults', 'server killed: the running mover exits',
                'exit %s in %.1f s' % (code, took), 'exit 1, one line, <= %.0f s'
                % (WAIT_TIMEOUT + SLACK), code == 1 and _clear(mover_lines, '[ERROR]'))]
    gone = sg.wait_for_or_none(lambda: not sg.alive(spawner_pid), 15.0) if spawner_pid else None
    lines = _log_lines(session.log, mark)
    rows.append(Row('faults', 'server killed: the spawner exits', 'exited' if gone else 'runs',
                    'one line, <= 15 s', bool(gone) and _clear(lines, 'controller manager')))
    rsp = sg.node_pid('/robot_state_publisher')
    rows.append(Row('faults', 'server killed: robot_state_publisher waits',
                    'alive' if rsp else 'gone', 'alive', bool(rsp)))
    # started again: the course's order, world, then the robot, then the controllers
    started = time.monotonic()
    graph.run('gazebo')
    sg.wait_for('server back', lambda: sg.node_pid('/gazebo'), 60.0)
    spawn, _ = _run_logged(session, 'spawn_gurdy', 'spawn_again')
    spawn_code, _ = _finished(spawn, 60.0)
    _run_logged(session, 'controller_spawner', 'spawner_again')
    back = sg.wait_for_or_none(session.controllers_running, 60.0)
    took = time.monotonic() - started
    rows += [
        Row('faults', 'server restarted: Gurdy spawned again', 'spawn_model exit %s' % spawn_code,
            'exit 0', spawn_code == 0),
        Row('faults', 'server restarted: controllers running', 'in %.1f s' % took if back
            else 'no', '<= 60 s', bool(back)),
        Row('faults', 'server restarted: one model, standing', '%s, tilt %.1f deg' % (
            ', '.join(session.world_models()), _standing(session)), 'gurdy, < 10 deg',
            session.world_models() == ['gurdy'] and _standing(session) < 10.0),
        Row('faults', 'server restarted: joint_states and /tf flow',
            'yes' if _flowing(session.joints) and _flowing(tf) else 'no', 'yes',
            _flowing(session.joints) and _flowing(tf)),
    ]
    return rows


def _spawner(session):
    say('faults: the spawner')
    graph = session.graph
    graph.kill9('controller_spawner')
    running = session.controllers_running() and _flowing(session.joints)
    proc, log = _run_logged(session, 'controller_spawner', 'spawner')
    code, took = _finished(proc, 30.0 + SLACK)
    with open(log, errors='replace') as f:
        lines = f.read().splitlines()
    return [
        Row('faults', 'spawner killed: controllers run on', 'yes' if running else 'no', 'yes',
            running),
        Row('faults', 'spawner started again: exits (all still loaded)',
            'exit %s in %.1f s' % (code, took), 'exit 1, one line', code == 1
            and _clear(lines, 'none of the controllers loaded')),
    ]


def _state_publisher(session, tf):
    say('faults: robot_state_publisher')
    session.graph.kill9('robot_state_publisher')
    time.sleep(0.5)
    quiet = not _flowing(tf, 1.0)
    session.graph.run('robot_state_publisher')
    back = sg.wait_for_or_none(lambda: _flowing(tf, 0.5), 20.0)
    return [Row('faults', 'robot_state_publisher killed and started again: /tf flows',
                'stopped, then back' if quiet and back else 'back' if back else 'not back',
                'back <= 20 s', bool(back))]


def _mover(session):
    say('faults: the mover')
    proc, _log = _run_logged(session, 'gurdy_joint_mover', 'mover_killed')
    sg.wait_for('mover running', lambda: sg.node_pid('/gurdy_joint_mover'), 30.0)
    time.sleep(1.5)                  # in the middle of its moves
    session.graph.kill9('gurdy_joint_mover')
    proc.wait()
    joints = session.joint_positions()
    consistent = all(math.isfinite(v) for v in joints.values()) and _flowing(session.joints) \
        and session.controllers_running()
    again, log = _run_logged(session, 'gurdy_joint_mover', 'mover_again')
    code, took = _finished(again, 120.0)
    with open(log, errors='replace') as f:
        text = f.read()
    return [
        Row('faults', 'mover killed mid-move: world consistent', 'yes' if consistent else 'no',
            'finite, flowing, controllers running', consistent),
        Row('faults', 'mover started again: does its moves', 'exit %s in %.1f s' % (code, took),
            'exit 0, <= 120 s', code == 0 and 'Traceback' not in text),
    ]


def _size(path):
    import os
    return os.path.getsize(path)
