<?xml version="1.0"?>
<!-- One Gurdy leg, used three times: upperlegM{n} hangs from `parent` at (xyz, rpy), then the
     knee, the lower leg and the foot (placements and limits shared by all legs, joints.yaml).
     With gazebo: the two transmissions and the Gazebo tags of the leg's links. -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="gurdy_leg" params="n xyz rpy gazebo meshes parent:=head_link">
    <xacro:property name="upper" value="upperlegM${n}_link"/>
    <xacro:property name="lower" value="lowerlegM${n}_link"/>
    <xacro:property name="foot" value="footM${n}_link"/>
    <xacro:property name="hip_joint" value="head_upperlegM${n}_joint"/>
    <xacro:property name="knee_joint" value="upperlegM${n}_lowerlegM${n}_joint"/>

    <xacro:gurdy_link name="${upper}" role="upperleg" meshes="${meshes}"/>
    <xacro:gurdy_joint name="${hip_joint}" type="revolute" parent="${parent}" child="${upper}"
                       placement="${xacro.dotify(dict(xyz=xyz, rpy=rpy))}" limit="${gurdy_joints.limits.hip}"/>
    <xacro:gurdy_link name="${lower}" role="lowerleg" meshes="${meshes}"/>
    <xacro:gurdy_joint name="${knee_joint}" type="revolute" parent="${upper}" child="${lower}"
                       placement="${gurdy_joints.knee}" limit="${gurdy_joints.limits.knee}"/>
    <xacro:gurdy_link name="${foot}" role="foot" meshes="${meshes}"/>
    <xacro:gurdy_joint name="lowerlegM${n}_footM${n}_joint" type="fixed" parent="${lower}"
                       child="${foot}" placement="${gurdy_joints.foot}"/>

    <xacro:if value="${gazebo}">
      <xacro:gurdy_transmission joint="${hip_joint}"/>
      <xacro:gurdy_transmission joint="${knee_joint}"/>
      <xacro:gurdy_gazebo_link link="${upper}" role="upperleg"/>
      <xacro:gurdy_gazebo_link link="${lower}" role="lowerleg"/>
      <xacro:gurdy_gazebo_link link="${foot}" role="foot"/>
    </xacro:if>
  </xacro:macro>
</robot>
