<?xml version="1.0"?>
<!-- Gurdy hops (the course's Exercise U3-1): spawn_gurdy.launch (world, Gurdy, controllers), then
     gurdy_joint_mover runs the init sequence and the hop. The mover waits for the robot itself. -->
<launch>
  <arg name="real_time_factor" default="1.0" doc="0 = as fast as possible (passed to spawn_gurdy.launch)"/>
  <arg name="paused" default="false" doc="start the world paused; the mover waits until it runs (passed to spawn_gurdy.launch)"/>
  <arg name="gui" default="false" doc="pybullet GUI window, needs a display (passed to spawn_gurdy.launch)"/>
  <arg name="web" default="false" doc="the live 3D view in a browser, http://127.0.0.1:8080/ (passed to spawn_gurdy.launch)"/>
  <arg name="world_tf" default="false" doc="world -> base_link on /tf from the ground truth, for rviz (passed to spawn_gurdy.launch)"/>
  <arg name="x" default="0.0" doc="spawn position x in m (passed to spawn_gurdy.launch)"/>
  <arg name="y" default="0.0" doc="spawn position y in m (passed to spawn_gurdy.launch)"/>
  <arg name="z" default="0.14" doc="spawn height in m (passed to spawn_gurdy.launch)"/>
  <arg name="mode" default="hop" doc="mover mode: init, hop (init then hops), random or pose"/>
  <arg name="hops" default="15" doc="number of hop moves (the course's num_hops)"/>
  <arg name="angle_change" default="" doc="hop angle change c in rad (0.2..0.7); empty = drawn with the seed"/>
  <arg name="seed" default="" doc="random seed for c and random targets; empty = drawn and logged"/>
  <arg name="loop" default="false" doc="repeat init + hops until shut down, as the course's script"/>
  <arg name="wait_timeout" default="60" doc="wall s the mover waits for the robot, /clock and joint_states"/>

  <include file="$(find my_gurdy_description)/launch/spawn_gurdy.launch">
    <arg name="web" value="$(arg web)"/>
    <arg name="world_tf" value="$(arg world_tf)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="paused" value="$(arg paused)"/>
    <arg name="gui" value="$(arg gui)"/>
    <arg name="x" value="$(arg x)"/>
    <arg name="y" value="$(arg y)"/>
    <arg name="z" value="$(arg z)"/>
  </include>

  <node name="gurdy_joint_mover" pkg="my_gurdy_description" type="gurdy_joint_mover" output="screen"
        args="$(eval '--mode %s --hops %s --wait-timeout %s' % (arg('mode'), arg('hops'), arg('wait_timeout'))
              + ('' if str(arg('angle_change')) == '' else ' --angle-change %s' % arg('angle_change'))
              + ('' if str(arg('seed')) == '' else ' --seed %s' % arg('seed'))
              + (' --loop' if arg('loop') else ''))"/>
</launch>
