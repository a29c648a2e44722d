<?xml version="1.0"?>
<!-- The IMU exactly as the course gives it (values in gazebo.yaml: imu). Note: gaussianNoise
     appears twice, as in the course; upstream gazebo_ros_imu reads `rpyOffset` (singular) and
     ignores `rpyOffsets` and `alwaysOn`. -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="gurdy_imu">
    <xacro:property name="imu" value="${gurdy_sim.imu}"/>
    <gazebo>
      <plugin name="${imu.plugin_name}" filename="${imu.filename}">
        <robotNamespace>${imu.robot_namespace}</robotNamespace>
        <topicName>${imu.topic_name}</topicName>
        <serviceName>${imu.service_name}</serviceName>
        <bodyName>${imu.body_name}</bodyName>
        <gaussianNoise>${imu.gaussian_noise}</gaussianNoise>
        <rpyOffsets>${' '.join(map(str, imu.rpy_offsets))}</rpyOffsets>
        <updateRate>${imu.update_rate}</updateRate>
        <alwaysOn>${str(imu.always_on).lower()}</alwaysOn>
        <gaussianNoise>${imu.gaussian_noise}</gaussianNoise>
      </plugin>
    </gazebo>
  </xacro:macro>
</robot>
