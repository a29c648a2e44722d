# Controllers of the camera_arm variant (urdf/gurdy.urdf.xacro camera_arm:=true), loaded on top of
# config/gurdy_control.yaml (same namespace key: roslaunch and `rosparam load` merge the two).
# The pan-tilt joints move only the camera (tilt inertia 6.7e-7 kg m^2, pan 1.9e-6), so the legs'
# p 3.0 is far too stiff: at 1 kHz, p 3.0 leaves the tilt oscillating by +-0.07 rad, and a d above
# ~0.0013 (d dt / I > 2) is unstable. The simulator's joint friction (5 % of the 0.1 N m effort
# limit, config/sim.yaml) leaves a dead band of friction / p: p 0.1 stopped 0.05 rad short, so
# p 0.5 N m/rad (dead band 0.01 rad) with d 0.0005 N m s/rad (damping ratio ~0.4 tilt, ~0.26 pan;
# w dt < 1, inside the stable range).
gurdy:
  head_camera_arm_joint_position_controller:
    type: effort_controllers/JointPositionController
    joint: head_camera_arm_joint
    pid: {p: 0.5, i: 0.0, d: 0.0005}
  camera_arm_tilt_joint_position_controller:
    type: effort_controllers/JointPositionController
    joint: camera_arm_tilt_joint
    pid: {p: 0.5, i: 0.0, d: 0.0005}
