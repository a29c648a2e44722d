<?xml version="1.0"?>
<!-- Load Gurdy's controllers (config/gurdy_control.yaml) into a running simulation, as the course's
     gurdy_control.launch: parameters, spawner, robot_state_publisher on /gurdy/joint_states. -->
<launch>
  <arg name="namespace" default="gurdy" doc="robot namespace (the gazebo_ros_control robotNamespace)"/>
  <arg name="control_config" default="$(find my_gurdy_description)/config/gurdy_control.yaml"
       doc="controller configuration (YAML with the namespace as its top-level key)"/>
  <arg name="controllers" default="" doc="controllers to start; empty = every controller in control_config"/>
  <arg name="spawner_timeout" default="30" doc="seconds the spawner waits for the controller manager"/>

  <rosparam file="$(arg control_config)" command="load"/>

  <node name="controller_spawner" pkg="my_gurdy_description" type="spawner" respawn="false"
        output="screen" ns="/$(arg namespace)"
        args="--timeout $(arg spawner_timeout) --config $(arg control_config) $(arg controllers)"/>

  <node name="robot_state_publisher" pkg="robot_state_publisher" type="robot_state_publisher"
        respawn="false" output="screen">
    <remap from="/joint_states" to="/$(arg namespace)/joint_states"/>
  </node>
</launch>
