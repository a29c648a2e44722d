cmake_minimum_required(VERSION 3.0.2)
project(control_msgs)

# Stand-in for ros-controls/control_msgs 1.5 (kinetic-devel, released into noetic):
# same messages, services and actions, fields and order.
find_package(catkin REQUIRED COMPONENTS
  message_generation
  actionlib_msgs
  geometry_msgs
  std_msgs
  trajectory_msgs
)

add_message_files(
  DIRECTORY msg
  FILES
  GripperCommand.msg
  JointControllerState.msg
  JointJog.msg
  JointTolerance.msg
  JointTrajectoryControllerState.msg
  PidState.msg
)

add_service_files(
  DIRECTORY srv
  FILES
  QueryCalibrationState.srv
  QueryTrajectoryState.srv
)

add_action_files(
  DIRECTORY action
  FILES
  FollowJointTrajectory.action
  GripperCommand.action
  JointTrajectory.action
  PointHead.action
  SingleJointPosition.action
)

generate_messages(DEPENDENCIES
  actionlib_msgs
  geometry_msgs
  std_msgs
  trajectory_msgs
)

catkin_package(CATKIN_DEPENDS
  message_runtime
  actionlib_msgs
  geometry_msgs
  std_msgs
  trajectory_msgs
)
