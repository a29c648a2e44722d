<?xml version="1.0"?>
<!-- Spawn Gurdy with its controllers: (world unless told not to: gazebo_ros's empty_world.launch),
     robot_description from the xacro, FIRST spawn the robot (gazebo_ros spawn_model), THEN load
     the controllers (gurdy_control.launch: controller_manager's spawner). -->
<launch>
  <arg name="start_world" default="true" doc="start the simulation server; false when one already runs (course flow)"/>
  <arg name="paused" default="false" doc="start the world paused (passed to empty_world.launch)"/>
  <arg name="gui" default="false" doc="pybullet GUI window (passed to empty_world.launch)"/>
  <arg name="real_time_factor" default="" doc="0 = as fast as possible; empty = the world file's (1.0) (passed to empty_world.launch)"/>
  <arg name="time_step" default="" doc="physics step in s; empty = the world file's (0.001) (passed to empty_world.launch)"/>
  <arg name="world_name" default="worlds/empty.world" doc="world file (passed to empty_world.launch)"/>
  <arg name="model" default="$(find my_gurdy_description)/urdf/gurdy.urdf.xacro" doc="robot description (.xacro or .urdf)"/>
  <arg name="robot_name" default="gurdy" doc="model name in the simulation"/>
  <arg name="namespace" default="gurdy" doc="robot namespace for controllers and sensors (the xacro model's namespace arg; a URDF file keeps its own plugins' namespaces, as in Gazebo)"/>
  <arg name="x" default="0.0" doc="spawn position x (m)"/>
  <arg name="y" default="0.0" doc="spawn position y (m)"/>
  <arg name="z" default="0.14" doc="spawn height (m): Gurdy drops 4 mm onto its three feet"/>
  <arg name="yaw" default="0.0" doc="spawn heading (rad)"/>
  <arg name="control_config" default="$(find my_gurdy_description)/config/gurdy_control.yaml" doc="controller configuration"/>
  <arg name="meshes" default="true" doc="xacro model: false = the course's basic geometric model (no dae files)"/>
  <arg name="yaw_joints" default="false" doc="variant: a yaw joint per leg (xacro arg and its controllers)"/>
  <arg name="camera_arm" default="false" doc="variant: a pan-tilt camera arm with a camera (xacro arg and its controllers)"/>
  <arg name="prismatic_feet" default="false" doc="variant: prismatic feet (xacro arg and its controllers)"/>
  <arg name="web" default="false" doc="serve the live 3D view of the world in a browser, http://127.0.0.1:8080/ by default (passed to empty_world.launch; needs start_world)"/>
  <arg name="web_port" default="8080" doc="port of the web view, 0 = any free port (passed to empty_world.launch)"/>
  <arg name="world_tf" default="false" doc="publish the world -> base_link transform on /tf from the ground truth (/NAMESPACE/odom), so rviz with fixed frame world shows the robot moving"/>
  <arg name="xacro_args" default="" doc="xacro model: further xacro arguments (name:=value ...), e.g. jump:=true (gurdy_jump.launch)"/>

  <include file="$(find gazebo_ros)/launch/empty_world.launch" if="$(arg start_world)">
    <arg name="paused" value="$(arg paused)"/>
    <arg name="gui" value="$(arg gui)"/>
    <arg name="world_name" value="$(arg world_name)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="time_step" value="$(arg time_step)"/>
    <arg name="web" value="$(arg web)"/>
    <arg name="web_port" value="$(arg web_port)"/>
  </include>

  <include file="$(find my_gurdy_description)/launch/inc/description.launch.xml">
    <arg name="model" value="$(arg model)"/>
    <arg name="meshes" value="$(arg meshes)"/>
    <arg name="yaw_joints" value="$(arg yaw_joints)"/>
    <arg name="camera_arm" value="$(arg camera_arm)"/>
    <arg name="prismatic_feet" value="$(arg prismatic_feet)"/>
    <arg name="namespace" value="$(arg namespace)"/>
    <arg name="xacro_args" value="$(arg xacro_args)"/>
  </include>

  <!-- first: spawn the robot -->
  <node name="spawn_$(arg robot_name)" pkg="gazebo_ros" type="spawn_model" output="screen"
        args="-urdf -param robot_description -model $(arg robot_name) -robot_namespace /$(arg namespace)
              -x $(arg x) -y $(arg y) -z $(arg z) -Y $(arg yaw)"/>

  <!-- the world -> base_link transform from the ground truth (the p3d block's odometry) -->
  <node if="$(arg world_tf)" name="world_tf_publisher" pkg="my_gurdy_description" type="world_tf_publisher"
        ns="$(arg namespace)"/>

  <!-- then: the controllers (the spawner waits for the robot's controller manager) -->
  <include file="$(find my_gurdy_description)/launch/gurdy_control.launch">
    <arg name="namespace" value="$(arg namespace)"/>
    <arg name="control_config" value="$(arg control_config)"/>
    <arg name="yaw_joints" value="$(arg yaw_joints)"/>
    <arg name="camera_arm" value="$(arg camera_arm)"/>
    <arg name="prismatic_feet" value="$(arg prismatic_feet)"/>
  </include>
</launch>
