<?xml version="1.0"?>
<package format="2">
  <name>gazebo_msgs</name>
  <version>2.9.2</version>
  <description>
    Message and service data structures for interacting with Gazebo from ROS.
    Field-identical stand-in for gazebo_ros_pkgs/gazebo_msgs (noetic-devel), built here because
    Debian ships no gazebo_msgs; served by my_gurdy_description's pybullet simulator.
  </description>
  <maintainer email="gurdy@example.com">my_gurdy_description maintainers</maintainer>
  <license>BSD</license>
  <url type="website">http://gazebosim.org/tutorials?cat=connect_ros</url>

  <buildtool_depend>catkin</buildtool_depend>

  <build_depend>message_generation</build_depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>trajectory_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
</package>
