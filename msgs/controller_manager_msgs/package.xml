<?xml version="1.0"?>
<package format="2">
  <name>controller_manager_msgs</name>
  <version>0.20.0</version>
  <description>
    Messages and services for the controller manager.
    Field-identical stand-in for ros_control/controller_manager_msgs (noetic-devel), built here because
    Debian ships no controller_manager_msgs; served by my_gurdy_description's controller manager.
  </description>
  <maintainer email="gurdy@example.com">my_gurdy_description maintainers</maintainer>
  <license>BSD</license>
  <url type="website">https://github.com/ros-controls/ros_control/wiki</url>

  <buildtool_depend>catkin</buildtool_depend>

  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
</package>
