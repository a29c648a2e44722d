"""The world -> base_link transform is the ground-truth odometry's pose (gazebo/world_tf.py)."""
import rospy
from nav_msgs.msg import Odometry

from my_gurdy_description.gazebo.world_tf import transform_from_odometry


def odometry():
    odom = Odometry()
    odom.header.stamp = rospy.Time(12, 345000000)
    odom.header.frame_id = 'world'
    odom.child_frame_id = 'base_link'
    odom.pose.pose.position.x, odom.pose.pose.position.y, odom.pose.pose.position.z = 0.5, -0.25, 0.137
    q = odom.pose.pose.orientation
    q.x, q.y, q.z, q.w = 0.0, 0.0, 0.38268343, 0.92387953
    odom.twist.twist.linear.x = 3.0     # not part of a transform
    return odom


def test_pose_and_frames_as_the_p3d_block_names_them():
    t = transform_from_odometry(odometry())
    assert (t.header.frame_id, t.child_frame_id) == ('world', 'base_link')
    assert t.header.stamp == rospy.Time(12, 345000000)
    tr, rot = t.transform.translation, t.transform.rotation
    assert (tr.x, tr.y, tr.z) == (0.5, -0.25, 0.137)
    assert (rot.x, rot.y, rot.z, rot.w) == (0.0, 0.0, 0.38268343, 0.92387953)


def test_frames_can_be_renamed_and_lose_leading_slashes():
    odom = odometry()
    odom.header.frame_id, odom.child_frame_id = '/world', '/base_link'
    t = transform_from_odometry(odom)
    assert (t.header.frame_id, t.child_frame_id) == ('world', 'base_link')
    t = transform_from_odometry(odom, frame_id='map', child_frame_id='gurdy/base_link')
    assert (t.header.frame_id, t.child_frame_id) == ('map', 'gurdy/base_link')


def test_empty_frames_get_gazebo_names():
    odom = odometry()
    odom.header.frame_id = odom.child_frame_id = ''
    t = transform_from_odometry(odom)
    assert (t.header.frame_id, t.child_frame_id) == ('world', 'base_link')
