cmake_minimum_required(VERSION 3.0.2)
project(gurdy_msgs)

# The simulation's own services (not in any upstream package): stepping the paused world.
find_package(catkin REQUIRED COMPONENTS message_generation)

add_service_files(
  DIRECTORY srv
  FILES
  StepPhysics.srv
)

generate_messages()

catkin_package(CATKIN_DEPENDS message_runtime)
