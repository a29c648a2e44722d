"""ROS adapters that give the pybullet simulation Gazebo's ROS API (gazebo_ros + gazebo_ros_control)."""
