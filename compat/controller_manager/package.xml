<?xml version="1.0"?>
<package format="2">
  <name>controller_manager</name>
  <version>0.20.0</version>
  <description>
    Stand-in for ros_control/controller_manager (noetic-devel): the spawner, unspawner and
    controller_manager command lines, talking to the controller managers that
    my_gurdy_description's simulator runs per robot (gazebo_ros_control's services).
  </description>
  <maintainer email="gurdy@example.com">my_gurdy_description maintainers</maintainer>
  <license>BSD</license>
  <url type="website">http://wiki.ros.org/controller_manager</url>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>my_gurdy_description</exec_depend>
  <exec_depend>controller_manager_msgs</exec_depend>
  <exec_depend>rospy</exec_depend>
</package>
