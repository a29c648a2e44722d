<?xml version="1.0"?>
<!-- The simulation server, headless by default: gazebo_ros's empty_world.launch (this workspace's
     stand-in, pybullet) with this package's defaults. Same as
     roslaunch gazebo_ros empty_world.launch gui:=false -->
<launch>
  <arg name="paused" default="false" doc="start with physics paused (unpause with /gazebo/unpause_physics)"/>
  <arg name="use_sim_time" default="true" doc="set /use_sim_time so nodes follow /clock"/>
  <arg name="gui" default="false" doc="open pybullet's GUI window (needs a display); headless when false"/>
  <arg name="headless" default="true" doc="accepted for gazebo_ros compatibility (does nothing, as upstream)"/>
  <arg name="debug" default="false" doc="the server with debug-level logging and tracebacks on crashes"/>
  <arg name="world_name" default="worlds/empty.world" doc="world file (SDF): ground plane, models, physics (see the README)"/>
  <arg name="time_step" default="" doc="physics step in seconds; empty = the world file's (Gazebo's 0.001)"/>
  <arg name="real_time_factor" default="" doc="sim seconds per wall second, 0 = as fast as possible; empty = the world file's (1.0)"/>
  <arg name="pub_clock_frequency" default="0" doc="/clock rate in sim Hz; 0 publishes every step, as Gazebo"/>
  <arg name="verbose" default="false" doc="log every service call"/>
  <arg name="output" default="screen" doc="where the server's output goes (screen or log)"/>
  <arg name="server_required" default="false" doc="end the launch when the server dies"/>
  <arg name="web" default="false" doc="serve the live 3D view of the world in a browser (the page's address is logged and put in /gazebo/web_url)"/>
  <arg name="web_host" default="127.0.0.1" doc="address the web view listens on (loopback only unless changed)"/>
  <arg name="web_port" default="8080" doc="port of the web view (0 = any free port)"/>
  <arg name="web_rate" default="60" doc="states per wall second sent to the page"/>

  <include file="$(find gazebo_ros)/launch/empty_world.launch">
    <arg name="paused" value="$(arg paused)"/>
    <arg name="use_sim_time" value="$(arg use_sim_time)"/>
    <arg name="gui" value="$(arg gui)"/>
    <arg name="headless" value="$(arg headless)"/>
    <arg name="debug" value="$(arg debug)"/>
    <arg name="world_name" value="$(arg world_name)"/>
    <arg name="time_step" value="$(arg time_step)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="use_clock_frequency" value="$(eval float(pub_clock_frequency) > 0)"/>
    <arg name="pub_clock_frequency" value="$(arg pub_clock_frequency)"/>
    <arg name="verbose" value="$(arg verbose)"/>
    <arg name="output" value="$(arg output)"/>
    <arg name="server_required" value="$(arg server_required)"/>
    <arg name="web" value="$(arg web)"/>
    <arg name="web_host" value="$(arg web_host)"/>
    <arg name="web_port" value="$(arg web_port)"/>
    <arg name="web_rate" value="$(arg web_rate)"/>
  </include>
</launch>
