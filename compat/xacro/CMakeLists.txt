cmake_minimum_required(VERSION 3.0.2)
project(xacro)

# Stand-in for ROS 1's xacro (noetic-devel): the `xacro` command line; the code is
# my_gurdy_description's description/xacro_cli.py. `$(find xacro)/xacro` resolves to the
# installed script (roslaunch looks in the package's libexec folder, lib/xacro/).
find_package(catkin REQUIRED)
catkin_package()

catkin_install_python(PROGRAMS scripts/xacro DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
