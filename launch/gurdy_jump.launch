<?xml version="1.0"?>
<!-- Gurdy jumping: spawn_gurdy.launch with the jump model (xacro jump:=true: hips and knees with
     config/gurdy/joints.yaml's jump_limits, 3 N m and 30 rad/s instead of the course's 1 N m and
     0.005 rad/s) and the jump gains (config/control/jump.yaml: p 10 instead of the course's 3),
     then the jump controller (config/control/jump_controller.yaml, the phases of jump_config),
     started by the behaviour spawner in place of legs_controller. It runs in the simulator's
     control loop: every leg target changes in the same control update. Figures:
     bench/jump.py. -->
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
  <arg name="control_config" default="$(find my_gurdy_description)/config/control/jump.yaml" doc="controllers and gains for jumping"/>
  <arg name="jump_config" default="$(find my_gurdy_description)/config/gait/jump.yaml" doc="the jump phases (targets and durations)"/>
  <arg name="jumps" default="0" doc="number of jumps (0 = keep jumping)"/>
  <arg name="controller_config" default="$(find my_gurdy_description)/config/control/jump_controller.yaml" doc="the jump controller: gains"/>
  <arg name="fall_config" default="$(find my_gurdy_description)/config/gait/fall.yaml" doc="fall classifier and recovery routine"/>
  <arg name="fall_recovery" default="true" doc="recover a landing on the side (then jump on)"/>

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
    <arg name="control_config" value="$(arg control_config)"/>
    <arg name="xacro_args" value="jump:=true"/>
  </include>

  <rosparam file="$(arg controller_config)" command="load"/>
  <group ns="$(arg namespace)/jump_controller">
    <rosparam file="$(arg jump_config)" command="load" ns="jump"/>
    <rosparam file="$(arg fall_config)" command="load" ns="fall"/>
    <param name="jumps" value="$(arg jumps)"/>
    <param name="fall_recovery" value="$(arg fall_recovery)"/>
  </group>
  <node name="jump_controller_spawner" pkg="my_gurdy_description" type="behaviour_spawner"
        output="screen" ns="/$(arg namespace)" args="--timeout 30 jump_controller"/>
</launch>
