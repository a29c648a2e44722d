cmake_minimum_required(VERSION 3.0.2)
project(control_toolbox)

# Only control_toolbox's dynamic_reconfigure config (cfg/Parameters.cfg, as upstream noetic-devel):
# gives the Python module control_toolbox.cfg.ParametersConfig and the C++ header
# control_toolbox/ParametersConfig.h. No libraries.
find_package(catkin REQUIRED COMPONENTS dynamic_reconfigure)

generate_dynamic_reconfigure_options(cfg/Parameters.cfg)

catkin_package(CATKIN_DEPENDS dynamic_reconfigure)
