<?xml version="1.0"?>
<!-- rviz colours (visual.yaml), declared once at robot level and used by name in the visuals -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="gurdy_material" params="role">
    <xacro:property name="m" value="${gurdy_visual.material[role]}"/>
    <material name="${m.name}">
      <color rgba="${' '.join(map(str, m.rgba))}"/>
    </material>
  </xacro:macro>

  <xacro:macro name="gurdy_materials">
    <xacro:gurdy_material role="base_link"/>
    <xacro:gurdy_material role="head_link"/>
    <xacro:gurdy_material role="upperleg"/>
    <xacro:gurdy_material role="lowerleg"/>
    <xacro:gurdy_material role="foot"/>
  </xacro:macro>
</robot>
