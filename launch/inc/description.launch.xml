<?xml version="1.0"?>
<!-- Loads the robot description parameter from a model file: a *.xacro file runs through xacro
     (with the variant args below, each passed only when set), anything else (a plain URDF) is read
     as it is. -->
<launch>
  <arg name="model" doc="path of the robot model: a URDF file, or a xacro file (ends in .xacro)"/>
  <arg name="param" default="robot_description" doc="name of the parameter the description is loaded into"/>
  <arg name="meshes" default="" doc="xacro only: false = the course's basic geometric model (no dae files); empty = the xacro's default"/>
  <arg name="gazebo" default="" doc="xacro only: false = drop transmissions and gazebo tags; empty = the xacro's default"/>
  <arg name="yaw_joints" default="" doc="xacro only: true = variant with a yaw joint per leg; empty = the xacro's default"/>
  <arg name="camera_arm" default="" doc="xacro only: true = variant with a pan-tilt camera arm; empty = the xacro's default"/>
  <arg name="prismatic_feet" default="" doc="xacro only: true = variant with prismatic feet; empty = the xacro's default"/>
  <arg name="namespace" default="" doc="xacro only: the ROS namespace of the robot's plugins (controllers, sensors); empty = the xacro's default"/>
  <arg name="xacro_args" default="" doc="xacro only: further xacro arguments (name:=value ...), for use from other launch files"/>

  <arg name="_is_xacro" value="$(eval model.endswith('.xacro'))" doc="internal: true when model is a xacro file"/>
  <arg name="_variant" doc="internal: the variant args that are set, as xacro arguments"
       value="$(eval ' '.join('%s:=%s' % (k, str(v).lower()) for k, v in zip(
              ('meshes', 'gazebo', 'yaw_joints', 'camera_arm', 'prismatic_feet', 'namespace'),
              (meshes, gazebo, yaw_joints, camera_arm, prismatic_feet, namespace)) if v != ''))"/>
  <param if="$(arg _is_xacro)" name="$(arg param)"
         command="xacro '$(arg model)' $(arg _variant) $(arg xacro_args)"/>
  <param unless="$(arg _is_xacro)" name="$(arg param)" textfile="$(arg model)"/>
</launch>
