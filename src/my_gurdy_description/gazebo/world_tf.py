"""The world -> base_link transform on /tf, from the simulator's ground truth.

A Gazebo user gets the robot's true pose in the world from libgazebo_ros_p3d (nav_msgs/Odometry,
frame_id = the block's frameName `world`, child_frame_id = its bodyName `base_link`) and turns it
into tf with a relay such as hector's message_to_tf; this node is that relay. With
robot_state_publisher's base_link -> links, rviz with fixed frame `world` shows the robot moving.

Node `world_tf_publisher` (started in the robot's namespace by spawn_gurdy.launch world_tf:=true):
  subscribes  odom (nav_msgs/Odometry; ~odom_topic)
  publishes   /tf: <frame_id> -> <child_frame_id>, stamped with the odometry's sim time
  params      ~frame_id, ~child_frame_id: '' (default) = the odometry's own frames
"""
from geometry_msgs.msg import TransformStamped


def transform_from_odometry(odom, frame_id='', child_frame_id=''):
    """The TransformStamped of an Odometry's pose (tf frame names carry no leading '/')."""
    t = TransformStamped()
    t.header.stamp = odom.header.stamp
    t.header.frame_id = (frame_id or odom.header.frame_id or 'world').lstrip('/')
    t.child_frame_id = (child_frame_id or odom.child_frame_id or 'base_link').lstrip('/')
    p, q = odom.pose.pose.position, odom.pose.pose.orientation
    t.transform.translation.x, t.transform.translation.y, t.transform.translation.z = p.x, p.y, p.z
    t.transform.rotation = q
    return t


def main():
    import rospy
    import tf2_ros
    from nav_msgs.msg import Odometry

    rospy.init_node('world_tf_publisher')
    frame_id = rospy.get_param('~frame_id', '')
    child_frame_id = rospy.get_param('~child_frame_id', '')
    topic = rospy.get_param('~odom_topic', 'odom')
    broadcaster = tf2_ros.TransformBroadcaster()
    last = [None]

    def relay(odom):
        t = transform_from_odometry(odom, frame_id, child_frame_id)
        if t.header.stamp == last[0]:
            return      # tf2 warns about a repeated stamp (a reset restarts time: that is new)
        last[0] = t.header.stamp
        broadcaster.sendTransform(t)

    rospy.Subscriber(topic, Odometry, relay, queue_size=10)
    rospy.loginfo('world_tf_publisher: %s -> tf', rospy.resolve_name(topic))
    rospy.spin()
    return 0
