<?xml version="1.0"?>
<!-- The whole Gurdy: base_link -> head_link (fixed), three legs under the head, and with
     gazebo the ros_control plugin, the head/base Gazebo tags and the IMU.
     Variants: params defaulting to false, each adding only its own xacro:if blocks, so
     the base output stays the same: yaw_joints (a yaw hub per leg, yaw_joint.xacro),
     prismatic_feet (prismatic foot joints, leg.xacro), camera_arm (camera_arm.xacro). -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:include filename="common.xacro"/>
  <xacro:include filename="materials.xacro"/>
  <xacro:include filename="leg.xacro"/>
  <xacro:include filename="transmission.xacro"/>
  <xacro:include filename="gazebo.xacro"/>
  <xacro:include filename="sensors.xacro"/>
  <xacro:include filename="yaw_joint.xacro"/>
  <xacro:include filename="camera_arm.xacro"/>

  <!-- The robot's numbers come from five YAML files, the package's by default; a user's own
       copies (the same keys) change the robot without editing the package. -->
  <xacro:property name="gurdy_config_dir" value="$(find my_gurdy_description)/config/gurdy"/>
  <xacro:macro name="gurdy"
               params="gazebo:=true meshes:=true yaw_joints:=false camera_arm:=false prismatic_feet:=false jump:=false
                       namespace:=gurdy
                       geometry_params:=${gurdy_config_dir}/geometry.yaml
                       joints_params:=${gurdy_config_dir}/joints.yaml
                       inertial_params:=${gurdy_config_dir}/inertial.yaml
                       gazebo_params:=${gurdy_config_dir}/gazebo.yaml
                       visual_params:=${gurdy_config_dir}/visual.yaml">
    <!-- the ROS namespace of every plugin (controllers, IMU, odometry, camera) -->
    <xacro:property name="gurdy_namespace" value="/${namespace}" scope="global"/>
    <xacro:gurdy_config geometry_params="${geometry_params}" joints_params="${joints_params}"
                        inertial_params="${inertial_params}" gazebo_params="${gazebo_params}"
                        visual_params="${visual_params}"/>
    <xacro:gurdy_bool name="sim" arg="gazebo" value="${gazebo}"/>
    <xacro:gurdy_bool name="mesh" arg="meshes" value="${meshes}"/>
    <xacro:gurdy_bool name="yaw" arg="yaw_joints" value="${yaw_joints}"/>
    <xacro:gurdy_bool name="arm" arg="camera_arm" value="${camera_arm}"/>
    <xacro:gurdy_bool name="slide" arg="prismatic_feet" value="${prismatic_feet}"/>
    <xacro:gurdy_bool name="strong" arg="jump" value="${jump}"/>
    <xacro:property name="hip" value="${gurdy_joints.hip}"/>

    <xacro:gurdy_materials/>
    <xacro:if value="${yaw}">
      <xacro:gurdy_material role="yaw_link"/>
    </xacro:if>
    <xacro:if value="${arm}">
      <xacro:gurdy_material role="camera_arm"/>
      <xacro:gurdy_material role="camera"/>
    </xacro:if>

    <xacro:gurdy_link name="base_link" role="base_link" meshes="${mesh}"/>
    <xacro:gurdy_link name="head_link" role="head_link" meshes="${mesh}"/>
    <xacro:gurdy_joint name="base_head_joint" type="fixed" parent="base_link" child="head_link"
                       placement="${gurdy_joints.base_head}"/>

    <xacro:gurdy_leg n="1" xyz="${hip.M1.xyz}" rpy="${hip.M1.rpy}" gazebo="${sim}" meshes="${mesh}"
                    yaw="${yaw}" prismatic="${slide}" jump="${strong}"/>
    <xacro:gurdy_leg n="2" xyz="${hip.M2.xyz}" rpy="${hip.M2.rpy}" gazebo="${sim}" meshes="${mesh}"
                    yaw="${yaw}" prismatic="${slide}" jump="${strong}"/>
    <xacro:gurdy_leg n="3" xyz="${hip.M3.xyz}" rpy="${hip.M3.rpy}" gazebo="${sim}" meshes="${mesh}"
                    yaw="${yaw}" prismatic="${slide}" jump="${strong}"/>
    <xacro:if value="${arm}">
      <xacro:gurdy_camera_arm gazebo="${sim}" meshes="${mesh}"/>
    </xacro:if>

    <xacro:if value="${sim}">
      <xacro:gurdy_ros_control/>
      <xacro:gurdy_gazebo_link link="base_link" role="base_link"/>
      <xacro:gurdy_gazebo_link link="head_link" role="head_link"/>
      <xacro:gurdy_imu/>
      <xacro:gurdy_p3d/>
    </xacro:if>
  </xacro:macro>
</robot>
