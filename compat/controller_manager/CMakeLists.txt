cmake_minimum_required(VERSION 3.0.2)
project(controller_manager)

# Stand-in for ros_control's controller_manager (noetic-devel): its command-line tools; the
# controller managers themselves run inside my_gurdy_description's simulator.
find_package(catkin REQUIRED)
catkin_package()

file(GLOB CONTROLLER_MANAGER_SCRIPTS ${CMAKE_CURRENT_SOURCE_DIR}/scripts/*)
catkin_install_python(PROGRAMS ${CONTROLLER_MANAGER_SCRIPTS}
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
