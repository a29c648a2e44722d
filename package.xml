<?xml version="1.0"?>
<package format="3">
  <name>my_gurdy_description</name>
  <version>0.1.0</version>
  <description>
    The Gurdy robot (three-legged spider of the "URDF for ROS" course): description (xacro, URDF,
    meshes), URDF tools, and a pybullet-backed stand-in for Gazebo + gazebo_ros_control.
  </description>
  <maintainer email="gurdy@example.com">Gurdy maintainers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>rostest</build_depend>

  <exec_depend>rospy</exec_depend>
  <exec_depend>roslaunch</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>dynamic_reconfigure</exec_depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>joint_state_publisher</exec_depend>
  <exec_depend>joint_state_publisher_gui</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>gazebo_msgs</exec_depend>
  <exec_depend>controller_manager_msgs</exec_depend>
  <exec_depend>gurdy_msgs</exec_depend>
  <exec_depend>control_msgs</exec_depend>
  <exec_depend>gazebo_ros</exec_depend>
  <exec_depend>controller_manager</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>tf2_ros</test_depend>
</package>
