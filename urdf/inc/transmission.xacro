<?xml version="1.0"?>
<!-- One ros_control transmission per actuated joint (values in gazebo.yaml: transmission) -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="gurdy_transmission" params="joint">
    <xacro:property name="t" value="${gurdy_sim.transmission}"/>
    <transmission name="tran_${joint}">
      <type>${t.type}</type>
      <joint name="${joint}">
        <hardwareInterface>${t.hardware_interface}</hardwareInterface>
      </joint>
      <actuator name="motor_${joint}">
        <mechanicalReduction>${t.mechanical_reduction}</mechanicalReduction>
      </actuator>
    </transmission>
  </xacro:macro>
</robot>
