<?xml version="1.0"?>
<package format="2">
  <name>gurdy_msgs</name>
  <version>0.1.0</version>
  <description>
    Services of the my_gurdy_description simulation that Gazebo has no ROS type for:
    StepPhysics (advance the paused world by exactly N physics steps).
  </description>
  <maintainer email="gurdy@example.com">my_gurdy_description maintainers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
</package>
