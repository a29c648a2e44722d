cmake_minimum_required(VERSION 3.10)
project(my_gurdy_description)

find_package(catkin REQUIRED)
catkin_python_setup()
catkin_package()

# Install space: the nodes (lib/my_gurdy_description), the library (setup.py: every subpackage)
# and what the library finds through the package's share directory (rospkg): launch files,
# configuration, the description and its meshes. The msgs/ packages install themselves
# (generate_messages) when they are in the same workspace.
file(GLOB GURDY_SCRIPTS ${CMAKE_CURRENT_SOURCE_DIR}/scripts/*)
catkin_install_python(PROGRAMS ${GURDY_SCRIPTS}
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

foreach(dir config launch models urdf web)
  install(DIRECTORY ${dir} DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
endforeach()

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  file(GLOB GURDY_ROSTESTS ${CMAKE_CURRENT_SOURCE_DIR}/test/ros/*.test)
  foreach(t ${GURDY_ROSTESTS})
    add_rostest(${t})
  endforeach()
endif()
