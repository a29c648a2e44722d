<?xml version="1.0"?>
<!-- Load Gurdy's controllers into a running simulation, as the course's gurdy_control.launch:
     parameters from config/gurdy_control.yaml (+ one file per variant), controller_manager's
     spawner starting every controller those files define (its config option, this workspace's
     addition), robot_state_publisher on /gurdy/joint_states. -->
<launch>
  <arg name="namespace" default="gurdy" doc="robot namespace (the gazebo_ros_control robotNamespace)"/>
  <arg name="control_config" default="$(find my_gurdy_description)/config/gurdy_control.yaml"
       doc="controller configuration (YAML with the namespace as its top-level key)"/>
  <arg name="yaw_joints" default="false" doc="also load the yaw_joints variant's controllers (config/control/yaw_joints.yaml)"/>
  <arg name="camera_arm" default="false" doc="also load the camera_arm variant's controllers (config/control/camera_arm.yaml)"/>
  <arg name="prismatic_feet" default="false" doc="also load the prismatic_feet variant's controllers (config/control/prismatic_feet.yaml)"/>
  <arg name="controllers" default="" doc="controllers to start; empty = every controller in the loaded YAML files"/>
  <arg name="spawner_timeout" default="30" doc="seconds the spawner waits for the controller manager"/>

  <arg name="_cfg" value="$(find my_gurdy_description)/config/control" doc="internal: variant controller files"/>

  <rosparam file="$(arg control_config)" command="load"/>
  <rosparam file="$(arg _cfg)/yaw_joints.yaml" command="load" if="$(arg yaw_joints)"/>
  <rosparam file="$(arg _cfg)/camera_arm.yaml" command="load" if="$(arg camera_arm)"/>
  <rosparam file="$(arg _cfg)/prismatic_feet.yaml" command="load" if="$(arg prismatic_feet)"/>

  <node name="controller_spawner" pkg="controller_manager" type="spawner" respawn="false"
        output="screen" ns="/$(arg namespace)"
        args="--timeout $(arg spawner_timeout) --config $(arg control_config) $(arg controllers)"/>
  <!-- one more spawner per variant: every controller its file defines -->
  <node if="$(arg yaw_joints)" name="yaw_joints_spawner" pkg="controller_manager" type="spawner"
        output="screen" ns="/$(arg namespace)"
        args="--timeout $(arg spawner_timeout) --config $(arg _cfg)/yaw_joints.yaml"/>
  <node if="$(arg camera_arm)" name="camera_arm_spawner" pkg="controller_manager" type="spawner"
        output="screen" ns="/$(arg namespace)"
        args="--timeout $(arg spawner_timeout) --config $(arg _cfg)/camera_arm.yaml"/>
  <node if="$(arg prismatic_feet)" name="prismatic_feet_spawner" pkg="controller_manager" type="spawner"
        output="screen" ns="/$(arg namespace)"
        args="--timeout $(arg spawner_timeout) --config $(arg _cfg)/prismatic_feet.yaml"/>

  <node name="robot_state_publisher" pkg="robot_state_publisher" type="robot_state_publisher"
        respawn="false" output="screen">
    <remap from="/joint_states" to="/$(arg namespace)/joint_states"/>
  </node>
</launch>
