<?xml version="1.0"?>
<!-- The course's URDF tool: rviz on a model, with robot_state_publisher and joint sliders.
     roslaunch my_gurdy_description urdf_visualize.launch model:='$(find my_gurdy_description)/urdf/gurdy.urdf' -->
<launch>
  <arg name="model" default="$(find my_gurdy_description)/urdf/gurdy.urdf.xacro"
       doc="robot model to show: a URDF file, or a xacro file (ends in .xacro)"/>
  <arg name="meshes" default="" doc="xacro model only: false = the course's basic geometric model (no dae files); empty = the xacro's default"/>
  <arg name="yaw_joints" default="" doc="xacro model only: true = the variant with a yaw joint per leg"/>
  <arg name="camera_arm" default="" doc="xacro model only: true = the variant with a pan-tilt camera arm"/>
  <arg name="prismatic_feet" default="" doc="xacro model only: true = the variant with prismatic feet"/>
  <arg name="gui" default="true"
       doc="true: joint_state_publisher_gui sliders (patched for Debian 12); false: plain joint_state_publisher (zeros)"/>
  <arg name="rvizconfig" default="$(find my_gurdy_description)/config/urdf.rviz" doc="rviz configuration file"/>

  <include file="$(dirname)/inc/description.launch.xml">
    <arg name="model" value="$(arg model)"/>
    <arg name="meshes" value="$(arg meshes)"/>
    <arg name="yaw_joints" value="$(arg yaw_joints)"/>
    <arg name="camera_arm" value="$(arg camera_arm)"/>
    <arg name="prismatic_feet" value="$(arg prismatic_feet)"/>
  </include>

  <node if="$(arg gui)" name="joint_state_publisher_gui" pkg="my_gurdy_description" type="joint_state_publisher_gui"/>
  <node unless="$(arg gui)" name="joint_state_publisher" pkg="joint_state_publisher" type="joint_state_publisher"/>
  <node name="robot_state_publisher" pkg="robot_state_publisher" type="robot_state_publisher"/>
  <node name="rviz" pkg="rviz" type="rviz" args="-d $(arg rvizconfig)" required="true"/>
</launch>
