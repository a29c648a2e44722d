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
  <!-- setup.py: catkin_python_setup -->
  <buildtool_depend>python3-setuptools</buildtool_depend>
  <build_depend>python3-catkin-pkg</build_depend>
  <build_depend>rostest</build_depend>

  <!-- ROS 1 (Debian 12: python3-rospy, ..., rosout, ros-robot-state-publisher, rviz) -->
  <exec_depend>rospy</exec_depend>
  <exec_depend>roslaunch</exec_depend>
  <exec_depend>rosparam</exec_depend>
  <exec_depend>rosgraph</exec_depend>
  <exec_depend>rosout</exec_depend>
  <exec_depend>python3-rospkg</exec_depend>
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
  <exec_depend>liburdfdom-tools</exec_depend>   <!-- check_urdf, urdf_to_graphiz -->
  <exec_depend>graphviz</exec_depend>           <!-- dot, for make graph -->
  <!-- this repository's msgs/ packages (field-identical stand-ins, Debian has none) -->
  <exec_depend>gazebo_msgs</exec_depend>
  <exec_depend>controller_manager_msgs</exec_depend>
  <exec_depend>gurdy_msgs</exec_depend>
  <exec_depend>control_msgs</exec_depend>
  <exec_depend>control_toolbox</exec_depend>
  <!-- this repository's compat/ packages: Gazebo's and ros_control's command lines over this one -->
  <exec_depend>gazebo_ros</exec_depend>
  <exec_depend>controller_manager</exec_depend>
  <!-- Python libraries with rosdep keys -->
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-lxml</exec_depend>
  <exec_depend>python3-pil</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-psutil</exec_depend>
  <!-- From pip, pinned in requirements.txt (no Debian 12 package at these versions): pybullet
       (the physics), xacro 2.1.1 (PyPI's build; the package supplies ROS 1's $(find)), trimesh
       and pycollada (tools/meshes.py). `make setup` installs them into the venv. -->

  <test_depend>rostest</test_depend>
  <test_depend>rosservice</test_depend>
  <test_depend>rostopic</test_depend>
  <test_depend>tf2_ros</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-pytest-xdist</test_depend>  <!-- the unit tests in two processes (pip, requirements.txt) -->
  <test_depend>xvfb</test_depend>          <!-- rviz screenshots under a virtual display -->
  <test_depend>imagemagick</test_depend>   <!-- import: the screenshot grabber -->
  <test_depend>x11-utils</test_depend>     <!-- xwininfo -->
</package>
