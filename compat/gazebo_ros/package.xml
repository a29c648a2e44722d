<?xml version="1.0"?>
<package format="2">
  <name>gazebo_ros</name>
  <version>2.9.2</version>
  <description>
    Stand-in for gazebo_ros_pkgs/gazebo_ros (noetic-devel): empty_world.launch with upstream's
    arguments, gzserver / gzclient / debug / spawn_model, served by my_gurdy_description's pybullet
    simulator, so launch files written for Gazebo run unchanged where Gazebo is not installed.
  </description>
  <maintainer email="gurdy@example.com">my_gurdy_description maintainers</maintainer>
  <license>BSD</license>
  <url type="website">http://gazebosim.org/tutorials?cat=connect_ros</url>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>my_gurdy_description</exec_depend>
  <exec_depend>gazebo_msgs</exec_depend>
  <exec_depend>rospy</exec_depend>
</package>
