"""my_gurdy_description: the Gurdy robot and a pybullet stand-in for Gazebo + gazebo_ros_control."""
