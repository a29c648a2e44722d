<?xml version="1.0"?>
<!-- The one place numbers come from: config/gurdy/*.yaml, loaded once (lazy_eval off, so the
     relative paths resolve against this file). -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="gurdy_geometry" lazy_eval="false"
                  value="${xacro.load_yaml('../../config/gurdy/geometry.yaml')}"/>
  <xacro:property name="gurdy_joints" lazy_eval="false"
                  value="${xacro.load_yaml('../../config/gurdy/joints.yaml')}"/>
  <xacro:property name="gurdy_inertial" lazy_eval="false"
                  value="${xacro.load_yaml('../../config/gurdy/inertial.yaml')}"/>
  <xacro:property name="gurdy_sim" lazy_eval="false"
                  value="${xacro.load_yaml('../../config/gurdy/gazebo.yaml')}"/>
  <xacro:property name="gurdy_visual" lazy_eval="false"
                  value="${xacro.load_yaml('../../config/gurdy/visual.yaml')}"/>
</robot>
