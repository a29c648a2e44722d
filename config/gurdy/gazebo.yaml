# Gurdy simulation values: gazebo_ros_control plugin, contact surfaces, IMU (all as the course gives them).
ros_control:
  plugin_name: gazebo_ros_control
  filename: libgazebo_ros_control.so
  robot_namespace: /gurdy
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
# The course's IMU block on base_link (gaussianNoise appears twice in the course, kept so).
imu:
  plugin_name: gazebo_ros_imu_controller
  filename: libgazebo_ros_imu.so
  robot_namespace: /gurdy
  topic_name: imu/data
  service_name: imu/service
  body_name: base_link
  gaussian_noise: 0
  rpy_offsets: [0, 0, 0]
  update_rate: 10.0
  always_on: true
