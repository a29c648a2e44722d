# Gurdy simulation values: gazebo_ros_control plugin, contact surfaces, IMU (all as the course gives them).
ros_control:
  plugin_name: gazebo_ros_control
  filename: libgazebo_ros_control.so
transmission:
  type: transmission_interface/SimpleTransmission
  hardware_interface: hardware_interface/EffortJointInterface
  mechanical_reduction: 1
# ODE surface of the feet ("friction is vital in the foot links") and of the head.
contact:
  foot:
    kp: 1000.0
    kd: 1000.0
    mu1: 10.0
    mu2: 10.0
  head_link:
    mu1: 10.0
    mu2: 10.0
# Gazebo colours (rviz colours are in visual.yaml).
material:
  base_link: Gazebo/Black
  head_link: Gazebo/Orange
  upperleg: Gazebo/Grey
  lowerleg: Gazebo/DarkGrey
  foot: Gazebo/Red
  yaw_link: Gazebo/Orange         # variants, used only when their xacro arg is true
  camera_arm: Gazebo/Grey
  camera: Gazebo/Black
# The course's IMU block on base_link (gaussianNoise appears twice in the course, kept so).
imu:
  plugin_name: gazebo_ros_imu_controller
  filename: libgazebo_ros_imu.so
  topic_name: imu/data
  service_name: imu/service
  body_name: base_link
  gaussian_noise: 0
  rpy_offsets: [0, 0, 0]
  update_rate: 10.0
  always_on: true

# Ground truth: libgazebo_ros_p3d.so on base_link -> nav_msgs/Odometry on /gurdy/odom at
# 50 Hz, pose and twist in the world frame (what the walking benchmark measures with).
p3d:
  plugin_name: gazebo_ros_p3d
  filename: libgazebo_ros_p3d.so
  body_name: base_link
  topic_name: odom
  frame_name: world
  update_rate: 50.0

# camera_arm variant: the Gazebo camera sensor on camera_link with the libgazebo_ros_camera.so
# plugin. Topics: <robotNamespace>/<cameraName>/<imageTopicName> = /gurdy/camera/image_raw and
# /gurdy/camera/camera_info. A small image at 10 Hz, for CPU rendering (pybullet's TinyRenderer).
# horizontal_fov 80 deg (the Gazebo tutorial's 1.3962634); clip near 0.01 m is more than the camera
# box's half depth (0.005), so the camera does not see its own box, far 100 m.
# frame_id: upstream resolves frameName against the tf prefix (= robotNamespace when no tf_prefix
# parameter): `camera_link_optical` would be published as gurdy/camera_link_optical, which no TF
# publisher knows; a leading slash keeps it as is. The optical frame is the right frame_id for
# image consumers (rviz Camera, image_geometry): z forward, x right, y down.
camera:
  link: camera_link
  sensor_name: camera1
  update_rate: 10.0
  name: head
  horizontal_fov: 1.3962634
  width: 160
  height: 120
  format: R8G8B8
  near: 0.01
  far: 100.0
  plugin_name: camera_controller
  filename: libgazebo_ros_camera.so
  always_on: true
  plugin_update_rate: 0.0     # 0: publish at every sensor update (update_rate)
  camera_name: camera
  image_topic_name: image_raw
  camera_info_topic_name: camera_info
  frame_name: /camera_link_optical
  hack_baseline: 0.0
  distortion: {k1: 0.0, k2: 0.0, k3: 0.0, t1: 0.0, t2: 0.0}
