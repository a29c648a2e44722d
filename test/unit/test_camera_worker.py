"""The camera's rendering process (sensors/camera_worker.py): its protocol, images identical to
in-loop rendering through spawns, deletes and resets, the latest due step winning when paced,
a crash stopping only the camera, no orphan when the server dies (real pybullet, no ROS)."""
import logging
import os
import signal
import socket
import subprocess
import sys
import textwrap
import time
from multiprocessing import Pipe

import numpy as np
import pytest

from my_gurdy_description.description.generate import run_xacro
from my_gurdy_description.sensors import camera_worker
from my_gurdy_description.sensors.camera import CameraModel
from my_gurdy_description.sensors.camera_worker import CameraFrames, serve, snapshot
from my_gurdy_description.sim.world import World

from repo_paths import ROOT

XACRO = os.path.join(ROOT, 'urdf', 'gurdy.urdf.xacro')
BOX = ('<robot name="box"><link name="b"><visual><geometry><box size="0.1 0.1 0.1"/></geometry>'
       '<material name="red"><color rgba="1 0 0 1"/></material></visual><inertial><mass '
       'value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/>'
       '</inertial></link></robot>')


@pytest.fixture(scope='module')
def gurdy_text():
    return run_xacro(XACRO, {'camera_arm': 'true'})


@pytest.fixture
def scene(gurdy_text):
    """A world with the ground and Gurdy with its camera arm, dropped from 0.2 m; sockets with a
    default timeout, as in a rospy node."""
    world = World()
    robot = world.spawn('gurdy', gurdy_text, pose=((0, 0, 0.2), (0, 0, 0)))
    camera = robot.gazebo.cameras[0]
    socket.setdefaulttimeout(60.0)
    yield world, robot, camera
    socket.setdefaulttimeout(None)
    world.close()


def in_loop(world, robot, camera):
    return camera.render_link(world.client, robot.body_id, robot.link_index[camera.link])


def image(camera, data):
    return np.frombuffer(data, np.uint8).reshape(camera.height, camera.width, camera.channels)


def steps(world, n):
    for _ in range(n):
        world.step()


def test_the_protocol_in_process():
    ours, theirs = Pipe()
    camera = CameraModel(width=32, height=24, near=0.01)
    ours.send(('camera', camera))
    ours.send(('load', 1, ('plane', (0.0, 0.0, 1.0))))
    ours.send(('render', 7, ((0, 0, 0.5), (0, 0.38, 0, 0.92)), [(1, (0, 0, 0), (0, 0, 0, 1), ())]))
    ours.send(('remove', 1))
    ours.send(('render', 8, ((0, 0, 0.5), (0, 0.38, 0, 0.92)), []))
    ours.send(('nonsense',))
    assert serve(theirs) == 1           # an error ends the worker
    kind, frame, ground = ours.recv()
    assert (kind, frame, len(ground)) == ('frame', 7, 32 * 24 * 3)
    kind, frame, empty = ours.recv()
    assert (kind, frame) == ('frame', 8) and set(empty) == {255}   # the plane removed
    assert set(ground) != {255}
    assert ours.recv() == ('error', "ValueError: unknown message 'nonsense'")


def test_images_are_those_of_in_loop_rendering(scene):
    world, robot, camera = scene
    out = []
    frames = CameraFrames(camera, lambda t, data: out.append((t, data)))
    try:
        expected = []

        def frame():
            expected.append((world.time, in_loop(world, robot, camera)))
            frames.due(world.time, snapshot(world, robot, camera.link), wait=True)
            assert len(out) == len(expected)       # waited: the image is out

        steps(world, 150)                 # falling, legs swinging
        frame()
        box = world.spawn('box', BOX, pose=((0.4, 0, 0.1), (0, 0, 0)), static=True)
        frame()
        steps(world, 40)
        frame()
        world.delete(box.name)
        frame()
        world.reset_simulation()
        frame()
        for (t, want), (stamp, data) in zip(expected, out):
            assert stamp == t
            assert np.array_equal(image(camera, data), want), 'at %.3f s' % t
        with_box, without = image(camera, out[1][1]), image(camera, out[3][1])
        assert np.mean(np.any(with_box != without, axis=2)) > 0.01   # the box was seen
    finally:
        frames.close()
    assert all(not _alive(pid) for pid in frames.pids)             # closed: the workers are gone


def test_paced_the_latest_due_step_wins(scene):
    world, robot, camera = scene
    out = []
    frames = CameraFrames(camera, lambda t, data: out.append((t, data)))
    try:
        expected = {}
        for _ in range(12):               # faster than the worker (still starting) renders
            steps(world, 5)
            expected[world.time] = in_loop(world, robot, camera)
            frames.due(world.time, snapshot(world, robot, camera.link), wait=False)
        frames.due(world.time, snapshot(world, robot, camera.link), wait=True)
    finally:
        frames.close()
    stamps = [t for t, _ in out]
    assert stamps == sorted(stamps) and stamps[-1] == world.time
    assert frames.skipped > 0 and frames.rendered + frames.skipped == 13
    for t, data in out:
        assert np.array_equal(image(camera, data), expected[t]), 'stamped %.3f s' % t


def test_a_crash_is_one_log_line_and_the_camera_stops(scene, caplog):
    world, robot, camera = scene
    out = []
    frames = CameraFrames(camera, lambda t, data: out.append(t), name='cam')
    try:
        frames.due(world.time, snapshot(world, robot, camera.link), wait=True)
        assert len(frames.pids) == 2          # two frames in flight at most
        os.kill(frames.pids[0], signal.SIGKILL)
        _wait_gone(frames.pids[0])
        with caplog.at_level(logging.ERROR, logger=camera_worker.__name__):
            for _ in range(3):
                steps(world, 100)
                frames.due(world.time, snapshot(world, robot, camera.link), wait=True)
        assert [r.getMessage() for r in caplog.records] == [
            'camera cam: the rendering process was killed (signal 9); the camera stops, the '
            'simulation runs on']
        # the frame before the kill, and at most one the other process had rendered by then
        assert frames.failed and 1 <= len(out) <= 2, out
        seen = list(out)
        steps(world, 100)
        frames.due(world.time, snapshot(world, robot, camera.link), wait=True)
        assert out == seen                    # stopped: nothing more comes out
    finally:
        frames.close()
    assert world.steps == 400


def test_the_worker_exits_with_the_server(tmp_path):
    """The process holding the camera is killed outright: its worker does not outlive it."""
    script = tmp_path / 'server.py'
    script.write_text(textwrap.dedent('''
        import sys, time
        from my_gurdy_description.sensors.camera_worker import CameraFrames, snapshot
        from my_gurdy_description.sim.world import World
        world = World()
        robot = world.spawn('box', open(sys.argv[1]).read())
        from my_gurdy_description.sensors.camera import CameraModel
        frames = CameraFrames(CameraModel(name='c', link='b', width=16, height=12), print)
        frames.due(0.0, snapshot(world, robot, 'b'), wait=True)
        print(*frames.pids, flush=True)
        time.sleep(60)
    '''))
    urdf = tmp_path / 'box.urdf'
    urdf.write_text(BOX)
    server = subprocess.Popen([sys.executable, str(script), str(urdf)], stdout=subprocess.PIPE,
                              text=True)
    try:
        server.stdout.readline()                    # the frame
        pids = [int(pid) for pid in server.stdout.readline().split()]
        assert pids and all(_alive(pid) for pid in pids)
    finally:
        server.kill()
        server.wait()
    for pid in pids:
        _wait_gone(pid)
        assert not _alive(pid), 'a camera worker outlived its server'


def _wait_gone(pid, timeout=10.0):
    deadline = time.monotonic() + timeout
    while _alive(pid) and time.monotonic() < deadline:
        time.sleep(0.02)


def _alive(pid):
    try:
        with open('/proc/%d/stat' % pid) as f:
            return f.read().rsplit(')', 1)[1].split()[0] != 'Z'
    except FileNotFoundError:
        return False


def test_paced_the_rate_published_is_logged_every_10_s_sim(scene, caplog):
    world, robot, camera = scene
    frames = CameraFrames(camera, lambda t, data: None, name='cam', processes=1)
    frame = snapshot(world, robot, camera.link)
    try:
        with caplog.at_level(logging.INFO, logger=camera_worker.__name__):
            for k in range(23):             # 0 .. 11 s sim, a frame due every 0.5 s
                frames.due(0.5 * k, frame, wait=False)
    finally:
        frames.close()
    lines = [r.getMessage() for r in caplog.records]
    assert len(lines) == 1, lines           # at 10 s
    rate = float(lines[0].split(': ')[1].split()[0])
    assert lines[0] == ('camera cam: %.1f images/s published of 10 requested (160x120, rendered '
                        'beside the physics; a frame not out in time is skipped)' % rate)
    assert 0 <= rate <= 2.0


def test_an_error_in_the_worker_is_one_log_line_and_the_camera_stops(caplog):
    camera = CameraModel(name='c', width=16, height=12)
    frames = CameraFrames(camera, lambda t, data: None, name='cam', processes=1)
    bad = ((0, 0, 1), (0, 0, 0, 1), [(-1, ('urdf', 'bad', '<robot name="bad">', False),
                                       (0, 0, 0), (0, 0, 0, 1), ())])
    try:
        with caplog.at_level(logging.ERROR, logger=camera_worker.__name__):
            frames.due(0.0, bad, wait=True)
            frames.due(0.1, bad, wait=True)
    finally:
        frames.close()
    lines = [r.getMessage() for r in caplog.records]
    assert len(lines) == 1 and lines[0].startswith('camera cam: rendering failed: '), lines
    assert lines[0].endswith('; the camera stops, the simulation runs on')
    assert frames.failed and frames.rendered == 0
