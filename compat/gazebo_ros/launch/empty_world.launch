<?xml version="1.0"?>
<!-- gazebo_ros's empty_world.launch, served by my_gurdy_description's pybullet simulator.
     Same arguments and defaults as upstream (noetic); what each does here is in its doc.
     The world file decides the physics (step, real-time factor, gravity) and the models, as in
     Gazebo; time_step and real_time_factor (this simulator's additions) override it when set; the
     web args (also this simulator's) serve the browser view. -->
<launch>
  <arg name="paused" default="false" doc="start with physics paused (gzserver -u)"/>
  <arg name="use_sim_time" default="true" doc="set /use_sim_time so nodes follow /clock"/>
  <arg name="extra_gazebo_args" default="" doc="more gzserver options, before the world (see gzserver --help)"/>
  <arg name="gui" default="true" doc="open a view of the world: pybullet's window in the server (needs a display; headless without one)"/>
  <arg name="recording" default="false" doc="Gazebo state logging (-r): not available here, warned and ignored"/>
  <arg name="headless" default="false" doc="does nothing, as upstream (kept for compatibility)"/>
  <arg name="debug" default="false" doc="run the server through the debug script (debug-level log, tracebacks on crashes)"/>
  <arg name="physics" default="ode" doc="physics engine name (-e); the engine is always pybullet, answering as ODE"/>
  <arg name="verbose" default="false" doc="--verbose: log every service call"/>
  <arg name="output" default="screen" doc="output of the server node (screen or log)"/>
  <arg name="world_name" default="worlds/empty.world" doc="world file (SDF): a path, or relative to GAZEBO_RESOURCE_PATH and this package; refused with one line when it cannot be loaded"/>
  <arg name="respawn_gazebo" default="false" doc="respawn the server when it dies"/>
  <arg name="use_clock_frequency" default="false" doc="true: publish /clock at pub_clock_frequency instead of every step"/>
  <arg name="pub_clock_frequency" default="100" doc="/clock rate (sim Hz) when use_clock_frequency is true"/>
  <arg name="enable_ros_network" default="true" doc="upstream: false hides the /gazebo services; here they are always offered (warned)"/>
  <arg name="server_required" default="false" doc="end the launch when the server dies"/>
  <arg name="gui_required" default="false" doc="accepted (there is no separate client node)"/>
  <arg name="time_step" default="" doc="physics step in s; empty = the world file's (Gazebo's 0.001)"/>
  <arg name="real_time_factor" default="" doc="sim s per wall s, 0 = as fast as possible; empty = the world file's"/>
  <arg name="web" default="false" doc="serve the live 3D view of the world in a browser (this simulator's gzweb; the address is logged and put in /gazebo/web_url)"/>
  <arg name="web_host" default="127.0.0.1" doc="address the web view listens on (loopback only unless changed)"/>
  <arg name="web_port" default="8080" doc="port of the web view (0 = any free port)"/>
  <arg name="web_rate" default="60" doc="states per wall second sent to the page"/>

  <param name="/use_sim_time" value="$(arg use_sim_time)"/>
  <param if="$(arg use_clock_frequency)" name="gazebo/pub_clock_frequency" value="$(arg pub_clock_frequency)"/>
  <param name="gazebo/enable_ros_network" value="$(arg enable_ros_network)"/>

  <arg name="_server_args" doc="internal: gzserver's command line"
       value="$(eval ' '.join(a for a in (('-u' if paused else ''), ('-r' if recording else ''),
              ('--verbose' if verbose else ''), '-e ' + physics, extra_gazebo_args, world_name) if a))"/>
  <node name="gazebo" pkg="gazebo_ros" type="$(eval 'debug' if debug else 'gzserver')"
        respawn="$(arg respawn_gazebo)" output="$(arg output)" required="$(arg server_required)"
        args="$(arg _server_args)">
    <param name="gui" value="$(arg gui)"/>
    <!-- always set ('' = the world file's), so that a value left on the parameter server by an
         earlier run on the same master does not stay in force -->
    <param name="time_step" type="str" value="$(arg time_step)"/>
    <param name="real_time_factor" type="str" value="$(arg real_time_factor)"/>
    <param name="web" value="$(arg web)"/>
    <param name="web_host" value="$(arg web_host)"/>
    <param name="web_port" value="$(arg web_port)"/>
    <param name="web_rate" value="$(arg web_rate)"/>
  </node>
</launch>
