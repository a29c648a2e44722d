<?xml version="1.0"?>
<!-- The one place numbers come from: the robot's YAML files (the package's are
     config/gurdy/*.yaml), loaded once by gurdy_config into global properties that every
     macro reads (gurdy_geometry, gurdy_joints, gurdy_inertial, gurdy_sim, gurdy_visual). -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="gurdy_config" params="geometry_params joints_params inertial_params
                                           gazebo_params visual_params">
    <xacro:property name="gurdy_geometry" lazy_eval="false" scope="global"
                    value="${xacro.load_yaml(geometry_params)}"/>
    <xacro:property name="gurdy_joints" lazy_eval="false" scope="global"
                    value="${xacro.load_yaml(joints_params)}"/>
    <xacro:property name="gurdy_inertial" lazy_eval="false" scope="global"
                    value="${xacro.load_yaml(inertial_params)}"/>
    <xacro:property name="gurdy_sim" lazy_eval="false" scope="global"
                    value="${xacro.load_yaml(gazebo_params)}"/>
    <xacro:property name="gurdy_visual" lazy_eval="false" scope="global"
                    value="${xacro.load_yaml(visual_params)}"/>
  </xacro:macro>
</robot>
