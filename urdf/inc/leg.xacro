<?xml version="1.0"?>
<!-- One Gurdy leg, used three times: upperlegM{n} hangs from `parent` at (xyz, rpy), then the
     knee, the lower leg and the foot (placements and limits shared by all legs, joints.yaml).
     With gazebo: the transmissions and the Gazebo tags of the leg's links.
     Variants: `yaw` puts a yaw hub (yaw_joint.xacro) between `parent` and the hip joint;
     `prismatic` makes the foot joint a prismatic joint along the lower leg, with a piston rod. -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="gurdy_leg"
               params="n xyz rpy gazebo meshes parent:=head_link yaw:=${False} prismatic:=${False} jump:=${False}">
    <xacro:property name="upper" value="upperlegM${n}_link"/>
    <xacro:property name="lower" value="lowerlegM${n}_link"/>
    <xacro:property name="foot" value="footM${n}_link"/>
    <xacro:property name="hip_joint" value="head_upperlegM${n}_joint"/>
    <xacro:property name="knee_joint" value="upperlegM${n}_lowerlegM${n}_joint"/>
    <xacro:property name="foot_joint" value="lowerlegM${n}_footM${n}_joint"/>
    <!-- `jump`: hip and knee limits from jump_limits (gurdy_jump.launch) -->
    <xacro:property name="limits" value="${gurdy_joints.jump_limits if jump else gurdy_joints.limits}"/>

    <xacro:if value="${yaw}">
      <xacro:gurdy_yaw_hub n="${n}" parent="${parent}" xyz="${xyz}" yaw="${rpy[2]}"
                           gazebo="${gazebo}" meshes="${meshes}"/>
    </xacro:if>
    <!-- with the hub, the hip joint keeps only the roll and pitch of its rotation (the hub has the yaw) -->
    <xacro:property name="hip_parent" value="${'upperlegM%s_yaw_link' % n if yaw else parent}"/>
    <xacro:property name="hip_placement"
                    value="${dict(xyz=[0, 0, 0], rpy=[rpy[0], rpy[1], 0]) if yaw else dict(xyz=xyz, rpy=rpy)}"/>

    <xacro:gurdy_link name="${upper}" role="upperleg" meshes="${meshes}"/>
    <xacro:gurdy_joint name="${hip_joint}" type="revolute" parent="${hip_parent}" child="${upper}"
                       placement="${xacro.dotify(hip_placement)}" limit="${limits.hip}"/>
    <xacro:gurdy_link name="${lower}" role="lowerleg" meshes="${meshes}"/>
    <xacro:gurdy_joint name="${knee_joint}" type="revolute" parent="${upper}" child="${lower}"
                       placement="${gurdy_joints.knee}" limit="${limits.knee}"/>
    <xacro:if value="${prismatic}">
      <xacro:gurdy_link name="${foot}" role="foot" meshes="${meshes}" extra_visual="foot_rod"/>
      <xacro:gurdy_joint name="${foot_joint}" type="prismatic" parent="${lower}" child="${foot}"
                         placement="${gurdy_joints.foot}" axis="${gurdy_joints.foot_axis}"
                         limit="${gurdy_joints.variant_limits.foot}"/>
    </xacro:if>
    <xacro:unless value="${prismatic}">
      <xacro:gurdy_link name="${foot}" role="foot" meshes="${meshes}"/>
      <xacro:gurdy_joint name="${foot_joint}" type="fixed" parent="${lower}" child="${foot}"
                         placement="${gurdy_joints.foot}"/>
    </xacro:unless>

    <xacro:if value="${gazebo}">
      <xacro:gurdy_transmission joint="${hip_joint}"/>
      <xacro:gurdy_transmission joint="${knee_joint}"/>
      <xacro:if value="${prismatic}">
        <xacro:gurdy_transmission joint="${foot_joint}"/>
      </xacro:if>
      <xacro:gurdy_gazebo_link link="${upper}" role="upperleg"/>
      <xacro:gurdy_gazebo_link link="${lower}" role="lowerleg"/>
      <xacro:gurdy_gazebo_link link="${foot}" role="foot"/>
    </xacro:if>
  </xacro:macro>
</robot>
