<?xml version="1.0"?>
<!-- Gurdy walking on /gurdy/cmd_vel with a learned policy: spawn_gurdy.launch (args passed
     through), then the policy controller (config/control/policy_controller.yaml:
     my_gurdy_description/PolicyController, running the policy file in the control loop with
     the environment's observation and action code, and the fall routine of fall_config),
     started by the behaviour spawner, which stops the position controllers on the leg joints in
     the same switch. The policy file is checked as the launch is read (`rosrun
     my_gurdy_description policy_file`, a command param, as in a devel or an install space):
     missing, bad or trained for the other model, the launch stops with one error line. -->
<launch>
  <arg name="paused" default="false" doc="start the world paused"/>
  <arg name="gui" default="false" doc="pybullet GUI window (needs a display)"/>
  <arg name="web" default="false" doc="the live 3D view in a browser, http://127.0.0.1:8080/ (passed to spawn_gurdy.launch)"/>
  <arg name="world_tf" default="false" doc="world -> base_link on /tf from the ground truth, for rviz (passed to spawn_gurdy.launch)"/>
  <arg name="real_time_factor" default="1.0" doc="0 = as fast as possible"/>
  <arg name="namespace" default="gurdy" doc="robot namespace"/>
  <arg name="x" default="0.0" doc="spawn position x (m)"/>
  <arg name="y" default="0.0" doc="spawn position y (m)"/>
  <arg name="z" default="0.14" doc="spawn height (m)"/>
  <arg name="yaw" default="0.0" doc="spawn heading (rad)"/>
  <arg name="yaw_joints" default="false" doc="variant: a yaw joint per leg (false = the course's base model); the policy must be trained for it"/>
  <arg name="camera_arm" default="false" doc="variant: pan-tilt camera arm"/>
  <arg name="prismatic_feet" default="false" doc="variant: prismatic feet"/>
  <arg name="_model" value="$(eval 'yaw_joints' if yaw_joints else 'base')" doc="internal: the model's name in config/policy/"/>
  <arg name="policy" default="$(find my_gurdy_description)/config/policy/$(arg _model).npz" doc="the policy file (rl/policy.py's format, e.g. from make train); default the committed policy of the model: config/policy/base.npz, or yaw_joints.npz with yaw_joints:=true"/>
  <arg name="controller_config" default="$(find my_gurdy_description)/config/control/policy_controller.yaml" doc="the policy controller: gains, cmd_vel timeout, velocity and acceleration limits"/>
  <arg name="fall_config" default="$(find my_gurdy_description)/config/gait/fall.yaml" doc="fall classifier and recovery routine"/>
  <arg name="fall_recovery" default="true" doc="detect falls on the IMU and get back on the feet (pre-empting the policy)"/>

  <!-- first of all: the policy file, checked (its absolute path becomes the controller's param) -->
  <param name="$(arg namespace)/policy_controller/policy"
         command="rosrun my_gurdy_description policy_file '$(arg policy)' $(arg yaw_joints)"/>

  <include file="$(find my_gurdy_description)/launch/spawn_gurdy.launch">
    <arg name="web" value="$(arg web)"/>
    <arg name="world_tf" value="$(arg world_tf)"/>
    <arg name="paused" value="$(arg paused)"/>
    <arg name="gui" value="$(arg gui)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="namespace" value="$(arg namespace)"/>
    <arg name="x" value="$(arg x)"/>
    <arg name="y" value="$(arg y)"/>
    <arg name="z" value="$(arg z)"/>
    <arg name="yaw" value="$(arg yaw)"/>
    <arg name="yaw_joints" value="$(arg yaw_joints)"/>
    <arg name="camera_arm" value="$(arg camera_arm)"/>
    <arg name="prismatic_feet" value="$(arg prismatic_feet)"/>
  </include>

  <rosparam file="$(arg controller_config)" command="load"/>
  <group ns="$(arg namespace)/policy_controller">
    <rosparam file="$(arg fall_config)" command="load" ns="fall"/>
    <param name="fall_recovery" value="$(arg fall_recovery)"/>
  </group>
  <node name="policy_controller_spawner" pkg="my_gurdy_description" type="behaviour_spawner"
        output="screen" ns="/$(arg namespace)" args="--timeout 30 policy_controller"/>
</launch>
