<?xml version="1.0"?>
<package format="2">
  <name>xacro</name>
  <version>1.14.20</version>
  <description>
    Stand-in for ROS 1's xacro package: `$(find xacro)/xacro FILE`, `rosrun xacro xacro FILE` and
    a plain `xacro FILE` all run my_gurdy_description's ROS 1-aware xacro (its $(find) knows ROS 1
    packages; errors are one line), so launch files written for Gazebo run unchanged.
  </description>
  <maintainer email="gurdy@example.com">my_gurdy_description maintainers</maintainer>
  <license>BSD</license>
  <url type="website">http://wiki.ros.org/xacro</url>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>my_gurdy_description</exec_depend>
</package>
