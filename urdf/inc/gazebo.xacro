<?xml version="1.0"?>
<!-- Gazebo tags (values in gazebo.yaml): the gazebo_ros_control plugin, and per-link surface
     (kp, kd, mu1, mu2 where contact.<role> gives them) and colour. -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="gurdy_ros_control">
    <xacro:property name="c" value="${gurdy_sim.ros_control}"/>
    <gazebo>
      <plugin name="${c.plugin_name}" filename="${c.filename}">
        <robotNamespace>${gurdy_namespace}</robotNamespace>
      </plugin>
    </gazebo>
  </xacro:macro>

  <xacro:macro name="gurdy_gazebo_link" params="link role">
    <xacro:property name="contact" value="${xacro.dotify(gurdy_sim.contact.get(role, dict()))}"/>
    <gazebo reference="${link}">
      <xacro:if value="${'kp' in contact}"><kp>${contact.kp}</kp></xacro:if>
      <xacro:if value="${'kd' in contact}"><kd>${contact.kd}</kd></xacro:if>
      <xacro:if value="${'mu1' in contact}"><mu1>${contact.mu1}</mu1></xacro:if>
      <xacro:if value="${'mu2' in contact}"><mu2>${contact.mu2}</mu2></xacro:if>
      <material>${gurdy_sim.material[role]}</material>
    </gazebo>
  </xacro:macro>
</robot>
