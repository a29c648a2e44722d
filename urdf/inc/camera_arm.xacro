<?xml version="1.0"?>
<!-- camera_arm variant: a pan-tilt arm on the centre of the head's top. head_link ->
     head_camera_arm_joint (revolute, pan about Z) -> camera_arm_link (post) -> camera_arm_tilt_joint
     (revolute, tilt about Y, + looks down) -> camera_link (the camera box; the Gazebo camera looks
     along its +X) -> camera_optical_joint (fixed) -> camera_link_optical (ROS optical frame, the
     image's frame_id). Placements and limits in joints.yaml; with gazebo: the two transmissions,
     the Gazebo tags and the camera sensor (sensors.xacro, values in gazebo.yaml: camera). -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="gurdy_camera_arm" params="gazebo meshes parent:=head_link">
    <xacro:property name="j" value="${gurdy_joints}"/>
    <xacro:gurdy_link name="camera_arm_link" role="camera_arm" meshes="${meshes}"/>
    <xacro:gurdy_joint name="head_camera_arm_joint" type="revolute" parent="${parent}"
                       child="camera_arm_link" placement="${j.camera_pan}" axis="${j.pan_axis}"
                       limit="${j.variant_limits.camera_pan}"/>
    <xacro:gurdy_link name="camera_link" role="camera" meshes="${meshes}"/>
    <xacro:gurdy_joint name="camera_arm_tilt_joint" type="revolute" parent="camera_arm_link"
                       child="camera_link" placement="${j.camera_tilt}" axis="${j.tilt_axis}"
                       limit="${j.variant_limits.camera_tilt}"/>
    <link name="camera_link_optical"/>
    <xacro:gurdy_joint name="camera_optical_joint" type="fixed" parent="camera_link"
                       child="camera_link_optical" placement="${j.camera_optical}"/>
    <xacro:if value="${gazebo}">
      <xacro:gurdy_transmission joint="head_camera_arm_joint"/>
      <xacro:gurdy_transmission joint="camera_arm_tilt_joint"/>
      <xacro:gurdy_gazebo_link link="camera_arm_link" role="camera_arm"/>
      <xacro:gurdy_gazebo_link link="camera_link" role="camera"/>
      <xacro:gurdy_camera/>
    </xacro:if>
  </xacro:macro>
</robot>
