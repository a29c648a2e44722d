cmake_minimum_required(VERSION 3.0.2)
project(gazebo_msgs)

# Stand-in for gazebo_ros_pkgs/gazebo_msgs (noetic-devel): same messages, fields and order.
find_package(catkin REQUIRED COMPONENTS
  message_generation
  geometry_msgs
  sensor_msgs
  std_msgs
  std_srvs
  trajectory_msgs
)

add_message_files(
  DIRECTORY msg
  FILES
  ContactsState.msg
  ContactState.msg
  LinkState.msg
  LinkStates.msg
  ModelState.msg
  ModelStates.msg
  ODEJointProperties.msg
  ODEPhysics.msg
  PerformanceMetrics.msg
  SensorPerformanceMetric.msg
  WorldState.msg
)

add_service_files(
  DIRECTORY srv
  FILES
  ApplyBodyWrench.srv
  ApplyJointEffort.srv
  BodyRequest.srv
  DeleteLight.srv
  DeleteModel.srv
  GetJointProperties.srv
  GetLightProperties.srv
  GetLinkProperties.srv
  GetLinkState.srv
  GetModelProperties.srv
  GetModelState.srv
  GetPhysicsProperties.srv
  GetWorldProperties.srv
  JointRequest.srv
  SetJointProperties.srv
  SetJointTrajectory.srv
  SetLightProperties.srv
  SetLinkProperties.srv
  SetLinkState.srv
  SetModelConfiguration.srv
  SetModelState.srv
  SetPhysicsProperties.srv
  SpawnModel.srv
)

generate_messages(DEPENDENCIES
  geometry_msgs
  sensor_msgs
  std_msgs
  trajectory_msgs
)

catkin_package(CATKIN_DEPENDS
  message_runtime
  geometry_msgs
  sensor_msgs
  std_msgs
  std_srvs
  trajectory_msgs
)
