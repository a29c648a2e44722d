cmake_minimum_required(VERSION 3.0.2)
project(gazebo_ros)

# Stand-in for gazebo_ros (noetic-devel): launch files, worlds and the gzserver / spawn_model
# command lines; the code is my_gurdy_description's simulator.
find_package(catkin REQUIRED)
catkin_package()

file(GLOB GAZEBO_ROS_SCRIPTS ${CMAKE_CURRENT_SOURCE_DIR}/scripts/*)
catkin_install_python(PROGRAMS ${GAZEBO_ROS_SCRIPTS}
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
foreach(dir launch worlds)
  install(DIRECTORY ${dir} DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
endforeach()
