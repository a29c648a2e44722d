"""Recordings read from rosbags (no roscore): joint states, base poses from odom, model_states or
tf, commands grouped into sends, moves and their arrival derived as the mover judges them."""
import rosbag
import pytest
import rospy
from geometry_msgs.msg import TransformStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64
from tf2_msgs.msg import TFMessage

from my_gurdy_description.errors import GurdyError
from my_gurdy_description.record.bag import move_targets, recording_from_bag

from repo_paths import ROOT

URDF = ROOT + '/urdf/gurdy.urdf'
HIP, KNEE = 'head_upperlegM1_joint', 'upperlegM1_lowerlegM1_joint'


def t(sec):
    return rospy.Time.from_sec(sec)


def write_bag(path, base='odom', commands=True, joints=True):
    """2 s of a hip moving to -1.0 (arriving at 1.3 s) and a knee command beyond its limit."""
    with rosbag.Bag(str(path), 'w') as bag:
        for k in range(101):
            now = k * 0.02
            hip = 0.0 if now < 1.0 else max(-1.0, -(now - 1.0) * 4.0)
            if joints:
                js = JointState(name=[HIP, KNEE], position=[hip, -2.85])
                js.header.stamp = t(now)
                bag.write('/gurdy/joint_states', js, t(now))
            if base == 'odom':
                odom = Odometry()
                odom.header.stamp = t(now)
                odom.pose.pose.position.x, odom.pose.pose.orientation.w = 0.01 * now, 1.0
                bag.write('/gurdy/odom', odom, t(now))
            elif base == 'tf':
                tr = TransformStamped()
                tr.header.stamp, tr.header.frame_id, tr.child_frame_id = t(now), 'world', 'base_link'
                tr.transform.rotation.w = 1.0
                bag.write('/tf', TFMessage([tr]), t(now))
        if commands:
            for when, hip, knee in ((1.0, -1.0, -3.5), (1.001, None, None), (1.5, -1.0, -3.5),
                                    (1.8, -0.2, -3.5)):
                if hip is None:
                    continue
                bag.write('/gurdy/%s_position_controller/command' % HIP, Float64(hip), t(when))
                bag.write('/gurdy/%s_position_controller/command' % KNEE, Float64(knee),
                          t(when + 0.001))
            bag.write('/other/x_position_controller/command', Float64(5.0), t(1.2))   # not ours


def test_a_bag_gives_joints_base_commands_and_moves(tmp_path):
    write_bag(tmp_path / 'run.bag')
    rec = recording_from_bag(str(tmp_path / 'run.bag'), URDF)
    assert rec.joint_names == [HIP, KNEE] and len(rec.joint_t) == 101
    assert len(rec.base_t) == 101 and rec.base_pos[-1][0] == pytest.approx(0.02)
    assert [c[1] for c in rec.commands] == [{HIP: -1.0}, {KNEE: -3.5}] * 2 + [{HIP: -0.2},
                                                                              {KNEE: -3.5}]
    first, second = rec.moves                  # the resend at 1.5 s is no new move
    assert (first.name, first.start, first.arrived) == ('move 1', 1.0, True)
    assert first.duration == pytest.approx(0.24)   # hip within 0.1 at 1.24 s; knee -3.5 -> -2.9
    assert (second.name, second.arrived) == ('move 2', False)     # the hip never went back
    assert rec.session == (1.0, pytest.approx(2.0))
    assert rec.commanded(KNEE)[1].tolist() == [-2.9] * 3            # clamped to the URDF limit


def test_base_from_tf_when_there_is_no_odom(tmp_path):
    write_bag(tmp_path / 'tf.bag', base='tf')
    rec = recording_from_bag(str(tmp_path / 'tf.bag'))
    assert len(rec.base_t) == 101 and rec.base_quat[0] == (0.0, 0.0, 0.0, 1.0)


def test_target_changes_close_together_are_one_move_resends_none():
    out = move_targets([(1.0, 'a', 1.0), (1.01, 'b', 2.0), (1.02, 'a', 1.0), (1.02, 'b', 2.0),
                        (1.5, 'a', 1.0), (2.0, 'b', 4.0), (2.01, 'a', 3.0), (2.01, 'b', 4.0)])
    assert out == [(1.0, {'a': 1.0, 'b': 2.0}), (2.0, {'a': 3.0, 'b': 4.0})]


@pytest.mark.parametrize('kwargs, message', [
    ({'joints': False}, 'has no /gurdy/joint_states'),
    ({'base': None}, 'has no base pose'),
])
def test_bags_without_what_the_pictures_need_are_refused(tmp_path, kwargs, message):
    write_bag(tmp_path / 'x.bag', **kwargs)
    with pytest.raises(GurdyError, match=message):
        recording_from_bag(str(tmp_path / 'x.bag'))


def test_a_file_that_is_no_bag_is_refused(tmp_path):
    (tmp_path / 'x.bag').write_text('not a bag')
    with pytest.raises(GurdyError, match='cannot read bag'):
        recording_from_bag(str(tmp_path / 'x.bag'))
