<?xml version="1.0"?>
<!-- yaw_joints variant: per leg a hub link upperlegM{n}_yaw_link at the hip position `xyz`
     of `parent`, turned by the hip's `yaw`, on the revolute head_upperlegM{n}_yaw_joint about the
     head's Z (joints.yaml: yaw_axis, variant_limits.yaw). The leg's hip joint then hangs from the hub.
     With gazebo: its transmission and the hub's Gazebo tags. -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="gurdy_yaw_hub" params="n parent xyz yaw gazebo meshes">
    <xacro:property name="hub" value="upperlegM${n}_yaw_link"/>
    <xacro:property name="joint" value="head_upperlegM${n}_yaw_joint"/>
    <xacro:gurdy_link name="${hub}" role="yaw_link" meshes="${meshes}"/>
    <xacro:gurdy_joint name="${joint}" type="revolute" parent="${parent}" child="${hub}"
                       placement="${xacro.dotify(dict(xyz=xyz, rpy=[0, 0, yaw]))}"
                       axis="${gurdy_joints.yaw_axis}" limit="${gurdy_joints.variant_limits.yaw}"/>
    <xacro:if value="${gazebo}">
      <xacro:gurdy_transmission joint="${joint}"/>
      <xacro:gurdy_gazebo_link link="${hub}" role="yaw_link"/>
    </xacro:if>
  </xacro:macro>
</robot>
