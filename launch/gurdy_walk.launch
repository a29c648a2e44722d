<?xml version="1.0"?>
<!-- Gurdy walking on /gurdy/cmd_vel: spawn_gurdy.launch (args passed through), then the walking
     controller (config/control/walk_controller.yaml: my_gurdy_description/WalkController, with the
     gait numbers of walk_config and the fall routine of fall_config), started by the behaviour
     spawner, which stops the position controllers on the leg joints in the same switch. The
     controller runs in the simulator's control loop: the same walking at any real_time_factor.
     The walking model is the yaw_joints variant by default (as gurdy_jump.launch has its jump
     model): the base model's legs swing only in their own planes and it only turns on the spot;
     yaw_joints:=false gives it. -->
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
  <arg name="yaw_joints" default="true" doc="variant: a yaw joint per leg (the walking model; false = the base model, which only turns on the spot)"/>
  <arg name="camera_arm" default="false" doc="variant: pan-tilt camera arm"/>
  <arg name="prismatic_feet" default="false" doc="variant: prismatic feet"/>
  <arg name="controller_config" default="$(find my_gurdy_description)/config/control/walk_controller.yaml" doc="the walking controller: gains, cmd_vel timeout, velocity and acceleration limits"/>
  <arg name="walk_config" default="$(find my_gurdy_description)/config/gait/walk.yaml" doc="gait numbers"/>
  <arg name="fall_config" default="$(find my_gurdy_description)/config/gait/fall.yaml" doc="fall classifier and recovery routine"/>
  <arg name="fall_recovery" default="true" doc="detect falls on the IMU and get back on the feet (pre-empting walking)"/>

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

  <rosparam file="$(arg controller_config)" command="load"/>
  <group ns="$(arg namespace)/walk_controller">
    <rosparam file="$(arg walk_config)" command="load" ns="gait"/>
    <rosparam file="$(arg fall_config)" command="load" ns="fall"/>
    <param name="fall_recovery" value="$(arg fall_recovery)"/>
  </group>
  <node name="walk_controller_spawner" pkg="my_gurdy_description" type="behaviour_spawner"
        output="screen" ns="/$(arg namespace)" args="--timeout 30 walk_controller"/>
</launch>
