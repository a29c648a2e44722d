<?xml version="1.0"?>
<!-- The simulation server (pybullet stand-in for gazebo_ros's empty_world.launch): /gazebo services,
     /clock, lockstep physics. Headless by default. -->
<launch>
  <arg name="paused" default="false" doc="start with physics paused (unpause with /gazebo/unpause_physics)"/>
  <arg name="use_sim_time" default="true" doc="set /use_sim_time so nodes follow /clock"/>
  <arg name="gui" default="false" doc="open pybullet's GUI window (needs a display); headless when false"/>
  <arg name="headless" default="true" doc="accepted for gazebo_ros compatibility (does nothing, as upstream)"/>
  <arg name="debug" default="false" doc="accepted for gazebo_ros compatibility (does nothing here)"/>
  <arg name="world_name" default="empty" doc="only the empty world (ground plane) is available"/>
  <arg name="time_step" default="0.001" doc="physics step in seconds (Gazebo's default 1 ms)"/>
  <arg name="real_time_factor" default="1.0" doc="sim seconds per wall second; 0 runs as fast as possible"/>
  <arg name="pub_clock_frequency" default="0" doc="/clock rate in sim Hz; 0 publishes every step, as Gazebo"/>
  <arg name="verbose" default="false" doc="log every service call"/>
  <arg name="output" default="screen" doc="where the server's output goes (screen or log)"/>
  <arg name="server_required" default="false" doc="end the launch when the server dies"/>
  <arg name="web" default="false" doc="serve the live 3D view of the world in a browser (the page's address is logged and put in /gazebo/web_url)"/>
  <arg name="web_host" default="127.0.0.1" doc="address the web view listens on (loopback only unless changed)"/>
  <arg name="web_port" default="8080" doc="port of the web view (0 = any free port)"/>
  <arg name="web_rate" default="60" doc="states per wall second sent to the page"/>

  <param name="/use_sim_time" value="$(arg use_sim_time)"/>

  <node name="gazebo" pkg="my_gurdy_description" type="gazebo_server" output="$(arg output)"
        required="$(arg server_required)">
    <param name="paused" value="$(arg paused)"/>
    <param name="gui" value="$(arg gui)"/>
    <param name="time_step" value="$(arg time_step)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="pub_clock_frequency" value="$(arg pub_clock_frequency)"/>
    <param name="world_name" value="$(arg world_name)"/>
    <param name="verbose" value="$(arg verbose)"/>
    <param name="web" value="$(arg web)"/>
    <param name="web_host" value="$(arg web_host)"/>
    <param name="web_port" value="$(arg web_port)"/>
    <param name="web_rate" value="$(arg web_rate)"/>
  </node>
</launch>
