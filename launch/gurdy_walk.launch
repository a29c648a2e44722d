<?xml version="1.0"?>
<!-- Gurdy walking on /gurdy/cmd_vel: spawn_gurdy.launch (args passed through), the
     walker (gait/walk.py, config/gait/walk.yaml) and the fall monitor (config/gait/fall.yaml),
     which pauses the walker through /gurdy/recovering while it gets Gurdy back on its feet.
     The walking model is the yaw_joints variant by default (as gurdy_jump.launch has its jump
     model): the base model's legs swing only in their own planes and its wave gait does not
     walk where commanded (bench/walk.py measures both); yaw_joints:=false gives it. -->
<launch>
  <arg name="paused" default="false" doc="start the world paused"/>
  <arg name="gui" default="false" doc="pybullet GUI window (needs a display)"/>
  <arg name="web" default="false" doc="the live 3D view in a browser, http://127.0.0.1:8080/ (passed to spawn_gurdy.launch)"/>
  <arg name="world_tf" default="false" doc="world -> base_link on /tf from the ground truth, for rviz (passed to spawn_gurdy.launch)"/>
  <arg name="real_time_factor" default="1.0" doc="0 = as fast as possible"/>
  <arg name="namespace" default="gurdy" doc="robot namespace"/>
  <arg name="x" default="0.0" doc="spawn position x (m)"/>
  <arg name="y" default="0.0" doc="spawn position y (m)"/>
  <arg name="z" default="0.14" doc="spawn height (m)"/>
  <arg name="yaw" default="0.0" doc="spawn heading (rad)"/>
  <arg name="yaw_joints" default="true" doc="variant: a yaw joint per leg (the walking model; false = the base model, which walks only roughly)"/>
  <arg name="camera_arm" default="false" doc="variant: pan-tilt camera arm"/>
  <arg name="prismatic_feet" default="false" doc="variant: prismatic feet"/>
  <arg name="walk_config" default="$(find my_gurdy_description)/config/gait/walk.yaml" doc="gait parameters and limits"/>
  <arg name="fall_config" default="$(find my_gurdy_description)/config/gait/fall.yaml" doc="fall classifier and recovery routine"/>
  <arg name="fall_monitor" default="true" doc="run gurdy_fall_monitor"/>

  <include file="$(find my_gurdy_description)/launch/spawn_gurdy.launch">
    <arg name="web" value="$(arg web)"/>
    <arg name="world_tf" value="$(arg world_tf)"/>
    <arg name="paused" value="$(arg paused)"/>
    <arg name="gui" value="$(arg gui)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="namespace" value="$(arg namespace)"/>
    <arg name="x" value="$(arg x)"/>
    <arg name="y" value="$(arg y)"/>
    <arg name="z" value="$(arg z)"/>
    <arg name="yaw" value="$(arg yaw)"/>
    <arg name="yaw_joints" value="$(arg yaw_joints)"/>
    <arg name="camera_arm" value="$(arg camera_arm)"/>
    <arg name="prismatic_feet" value="$(arg prismatic_feet)"/>
  </include>

  <node name="gurdy_walker" pkg="my_gurdy_description" type="gurdy_walker" output="screen">
    <param name="namespace" value="/$(arg namespace)"/>
    <param name="config" value="$(arg walk_config)"/>
  </node>
  <node name="gurdy_fall_monitor" pkg="my_gurdy_description" type="gurdy_fall_monitor" output="screen"
        if="$(arg fall_monitor)">
    <param name="namespace" value="/$(arg namespace)"/>
    <param name="config" value="$(arg fall_config)"/>
  </node>
</launch>
