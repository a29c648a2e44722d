"""The simulation loop never waits on the ROS master: with a real master stopped (SIGSTOP),
spawning and deleting a model through connections made before keep the sim time advancing at
the pace it has with the master up (a real server process; the rospy log line of a spawn asked
the master each time), and so does spawning and deleting a model whose plugins register topics
and read a parameter (a contact sensor's tf_prefix): its reply waits for the master, the loop
does not. A model whose plugin's endpoint cannot be made (a service another model has) is not
spawned. A time step below the floor the loop keeps up with: the server exits 1 in one line."""
import signal
import subprocess
import sys
import threading
import time

import pytest

BOX = ('<robot name="box"><link name="b"><inertial><mass value="1"/><inertia ixx="0.01" '
       'iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial><collision><geometry><box '
       'size="0.1 0.1 0.1"/></geometry></collision></link></robot>')
ODOM_BOX = BOX.replace('</robot>', '<gazebo><plugin name="p3d" filename="libgazebo_ros_p3d.so">'
                       '<bodyName>b</bodyName><topicName>odom</topicName><updateRate>50'
                       '</updateRate></plugin></gazebo><gazebo reference="b"><sensor name="bump" '
                       'type="contact"><contact><collision>b_collision</collision></contact><plugin '
                       'name="bp" filename="libgazebo_ros_bumper.so"><bumperTopicName>bump'
                       '</bumperTopicName></plugin></sensor></gazebo></robot>')
IMU_BOX = BOX.replace('</robot>', '<gazebo><plugin name="imu" filename="libgazebo_ros_imu.so">'
                      '<bodyName>b</bodyName><topicName>imu</topicName><serviceName>/one_imu'
                      '</serviceName><updateRate>50</updateRate></plugin></gazebo></robot>')
SERVER = 'import sys; from my_gurdy_description.gazebo import server; sys.exit(server.main())'


@pytest.fixture
def master_and_server(monkeypatch):
    from my_gurdy_description.tools import ros_master
    port = ros_master.free_port()
    uri = 'http://127.0.0.1:%d' % port
    for key, value in (('ROS_MASTER_URI', uri), ('ROS_IP', '127.0.0.1')):
        monkeypatch.setenv(key, value)
    monkeypatch.delenv('ROS_HOSTNAME', raising=False)
    master = subprocess.Popen(['rosmaster', '--core', '-p', str(port)],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    server = None
    try:
        deadline = time.time() + 30
        while not ros_master.answers(uri):
            assert time.time() < deadline, 'the master did not start'
            time.sleep(0.1)
        bad = subprocess.run([sys.executable, '-c', SERVER, '__name:=gazebo_bad',
                              '_time_step:=1e-9'], capture_output=True, text=True, timeout=60)
        server = subprocess.Popen([sys.executable, '-c', SERVER, '__name:=gazebo',
                                   '_real_time_factor:=1'], stdout=subprocess.DEVNULL,
                                  stderr=subprocess.DEVNULL)
        yield master, bad
    finally:
        master.send_signal(signal.SIGCONT)
        for process in (server, master):
            if process is not None:
                process.terminate()
                try:
                    process.wait(10)
                except subprocess.TimeoutExpired:
                    process.kill()
                    process.wait()


def answer(call, timeout=5.0):
    """call()'s reply, failing when none comes within `timeout` s (the server is stuck)."""
    replies = []
    thread = threading.Thread(target=lambda: replies.append(call()), daemon=True)
    thread.start()
    thread.join(timeout)
    assert replies, 'no answer within %g s' % timeout
    return replies[0]


def test_spawn_and_delete_with_the_master_stopped(master_and_server):
    import rospy
    from gazebo_msgs import srv as gsrv
    from geometry_msgs.msg import Pose
    master, bad = master_and_server
    # a time step below the floor: the server exits 1 in one line (bounds.MIN_TIME_STEP)
    assert bad.returncode == 1
    said = [line for line in bad.stderr.splitlines() if not line.startswith('pybullet build')]
    assert len(said) == 1 and said[0].startswith('[FATAL] ['), bad.stderr
    assert said[0].endswith(']: gazebo: time_step must be in [0.0002, 0.1], got 1e-09')
    rospy.wait_for_service('/gazebo/delete_model', 60)

    def proxy(name, kind):
        return rospy.ServiceProxy('/gazebo/' + name, kind, persistent=True)
    world = proxy('get_world_properties', gsrv.GetWorldProperties)
    spawn, delete = proxy('spawn_urdf_model', gsrv.SpawnModel), proxy('delete_model',
                                                                      gsrv.DeleteModel)
    assert world().success                                   # every connection made
    assert spawn('before', BOX, '', Pose(), '').success
    assert delete('before').success
    # the loop's pace on this machine now, the master running: the bound below is relative to it
    # (a loaded machine runs the real-time loop slower; a loop waiting on the master not at all)
    start, wall = answer(world).sim_time, time.monotonic()
    time.sleep(0.5)
    pace = (answer(world).sim_time - start) / (time.monotonic() - wall)
    assert pace > 0.1, 'the loop runs at %.2fx real time with the master up' % pace
    for what, call in (
            ('spawn a box', lambda: spawn('box', BOX, '', Pose(), '')),
            ('delete it', lambda: delete('box')),
            ('spawn a box whose plugins register topics and read a parameter',
             lambda: spawn('odom_box', ODOM_BOX, '/odom_box', Pose(), '')),
            ('delete that one', lambda: delete('odom_box'))):
        replies = []
        thread = threading.Thread(target=lambda call=call: replies.append(call()), daemon=True)
        master.send_signal(signal.SIGSTOP)
        try:
            start, wall = answer(world).sim_time, time.monotonic()
            thread.start()
            time.sleep(0.5)
            advanced = answer(world).sim_time - start
            elapsed = time.monotonic() - wall
        finally:
            master.send_signal(signal.SIGCONT)
        thread.join(10)
        assert replies and replies[0].success, (what, replies)
        assert advanced > 0.5 * pace * elapsed, '%s: sim time %.2f s in %.2f s wall (%.2fx ' \
            'real time with the master up)' % (what, advanced, elapsed, pace)
    # the second model's IMU service is the first one's: rospy refuses it after the lock, and
    # the model goes again
    assert spawn('imu_a', IMU_BOX, '', Pose(), '').success
    reply = spawn('imu_b', IMU_BOX, '', Pose(), '')
    assert not reply.success and 'service [/one_imu] already registered' in reply.status_message
    assert world().model_names == ['ground_plane', 'imu_a'], world().model_names
