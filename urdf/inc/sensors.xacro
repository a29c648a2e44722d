<?xml version="1.0"?>
<!-- The IMU exactly as the course gives it (values in gazebo.yaml: imu). Note: gaussianNoise
     appears twice, as in the course; upstream gazebo_ros_imu reads `rpyOffset` (singular) and
     ignores `rpyOffsets` and `alwaysOn`.
     The camera_arm variant's camera (gazebo.yaml: camera): a Gazebo <sensor type="camera"> with the
     libgazebo_ros_camera.so plugin, as the gazebo_ros tutorials write it.
     Ground truth (gazebo.yaml: p3d): libgazebo_ros_p3d.so, base_link's world pose on /gurdy/odom. -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="gurdy_imu">
    <xacro:property name="imu" value="${gurdy_sim.imu}"/>
    <gazebo>
      <plugin name="${imu.plugin_name}" filename="${imu.filename}">
        <robotNamespace>${gurdy_namespace}</robotNamespace>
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

  <xacro:macro name="gurdy_p3d">
    <xacro:property name="p3d" value="${gurdy_sim.p3d}"/>
    <gazebo>
      <plugin name="${p3d.plugin_name}" filename="${p3d.filename}">
        <updateRate>${p3d.update_rate}</updateRate>
        <robotNamespace>${gurdy_namespace}</robotNamespace>
        <bodyName>${p3d.body_name}</bodyName>
        <topicName>${p3d.topic_name}</topicName>
        <frameName>${p3d.frame_name}</frameName>
      </plugin>
    </gazebo>
  </xacro:macro>

  <xacro:macro name="gurdy_camera">
    <xacro:property name="cam" value="${gurdy_sim.camera}"/>
    <gazebo reference="${cam.link}">
      <sensor type="camera" name="${cam.sensor_name}">
        <update_rate>${cam.update_rate}</update_rate>
        <camera name="${cam.name}">
          <horizontal_fov>${cam.horizontal_fov}</horizontal_fov>
          <image>
            <width>${cam.width}</width>
            <height>${cam.height}</height>
            <format>${cam.format}</format>
          </image>
          <clip>
            <near>${cam.near}</near>
            <far>${cam.far}</far>
          </clip>
        </camera>
        <plugin name="${cam.plugin_name}" filename="${cam.filename}">
          <robotNamespace>${gurdy_namespace}</robotNamespace>
          <alwaysOn>${str(cam.always_on).lower()}</alwaysOn>
          <updateRate>${cam.plugin_update_rate}</updateRate>
          <cameraName>${cam.camera_name}</cameraName>
          <imageTopicName>${cam.image_topic_name}</imageTopicName>
          <cameraInfoTopicName>${cam.camera_info_topic_name}</cameraInfoTopicName>
          <frameName>${cam.frame_name}</frameName>
          <hackBaseline>${cam.hack_baseline}</hackBaseline>
          <distortionK1>${cam.distortion.k1}</distortionK1>
          <distortionK2>${cam.distortion.k2}</distortionK2>
          <distortionK3>${cam.distortion.k3}</distortionK3>
          <distortionT1>${cam.distortion.t1}</distortionT1>
          <distortionT2>${cam.distortion.t2}</distortionT2>
        </plugin>
      </sensor>
    </gazebo>
  </xacro:macro>
</robot>
