# Controllers of the yaw_joints variant (urdf/gurdy.urdf.xacro yaw_joints:=true), loaded on top of
# config/gurdy_control.yaml (same namespace key: roslaunch and `rosparam load` merge the two).
# The yaw joints are driven like the hips they carry: the course's gains {p: 3.0, i: 1.0, d: 0.0}
# (i does nothing while i_clamp is 0, as upstream). Measured in the pybullet stand-in (1 kHz):
# standing, one yaw joint 0 -> +-0.5 rad is within 0.1 rad after 0.05 s and holds at 0.0005 rad;
# crouched (after the course's init), all three 0 -> 0.4 rad in 0.05 s, holding within 0.01 rad.
gurdy:
  head_upperlegM1_yaw_joint_position_controller:
    type: effort_controllers/JointPositionController
    joint: head_upperlegM1_yaw_joint
    pid: {p: 3.0, i: 1.0, d: 0.0}
  head_upperlegM2_yaw_joint_position_controller:
    type: effort_controllers/JointPositionController
    joint: head_upperlegM2_yaw_joint
    pid: {p: 3.0, i: 1.0, d: 0.0}
  head_upperlegM3_yaw_joint_position_controller:
    type: effort_controllers/JointPositionController
    joint: head_upperlegM3_yaw_joint
    pid: {p: 3.0, i: 1.0, d: 0.0}
