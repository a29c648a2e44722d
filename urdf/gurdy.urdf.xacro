<?xml version="1.0"?>
<!-- Gurdy, the three-legged spider of the "URDF for ROS" course (Unit 3).
     All numbers live in config/gurdy/*.yaml; the macros live in inc/.
     Regenerate urdf/gurdy.urdf with `make urdf` after any change. -->
<robot name="gurdy" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <!-- gazebo:=false drops the simulation-only tags (transmissions, <gazebo>), as ur_description does -->
  <xacro:arg name="gazebo" default="true"/>
  <!-- meshes:=false is the course's first stage: a basic geometric model, no dae files -->
  <xacro:arg name="meshes" default="true"/>
  <!-- variants, combinable: an extra yaw joint per leg about the head's Z; a pan-tilt
       arm with a camera on the head; prismatic feet that change the legs' length -->
  <xacro:arg name="yaw_joints" default="false"/>
  <xacro:arg name="camera_arm" default="false"/>
  <xacro:arg name="prismatic_feet" default="false"/>
  <!-- jump:=true (gurdy_jump.launch only): the hips and knees get joints.yaml's jump_limits (a
       stronger, faster actuator) instead of the course's limits -->
  <xacro:arg name="jump" default="false"/>

  <!-- the ROS namespace of the robot's plugins (controllers, IMU, odometry, camera): another one
       for each Gurdy spawned beside the first, e.g. namespace:=gurdy2 -->
  <xacro:arg name="namespace" default="gurdy"/>
  <!-- the robot's numbers: the package's YAML files unless a path to a copy is given
       (e.g. inertial_params:=/path/to/my_inertial.yaml; each file keeps the package's keys) -->
  <xacro:arg name="geometry_params" default="$(find my_gurdy_description)/config/gurdy/geometry.yaml"/>
  <xacro:arg name="joints_params" default="$(find my_gurdy_description)/config/gurdy/joints.yaml"/>
  <xacro:arg name="inertial_params" default="$(find my_gurdy_description)/config/gurdy/inertial.yaml"/>
  <xacro:arg name="gazebo_params" default="$(find my_gurdy_description)/config/gurdy/gazebo.yaml"/>
  <xacro:arg name="visual_params" default="$(find my_gurdy_description)/config/gurdy/visual.yaml"/>

  <!-- through $(find): a copy of this file anywhere on disk still finds the macros -->
  <xacro:include filename="$(find my_gurdy_description)/urdf/inc/gurdy.xacro"/>

  <xacro:gurdy gazebo="$(arg gazebo)" meshes="$(arg meshes)" yaw_joints="$(arg yaw_joints)"
               camera_arm="$(arg camera_arm)" prismatic_feet="$(arg prismatic_feet)"
               jump="$(arg jump)" namespace="$(arg namespace)" geometry_params="$(arg geometry_params)"
               joints_params="$(arg joints_params)" inertial_params="$(arg inertial_params)"
               gazebo_params="$(arg gazebo_params)" visual_params="$(arg visual_params)"/>
</robot>
