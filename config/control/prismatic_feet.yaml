# Controllers of the prismatic_feet variant (urdf/gurdy.urdf.xacro prismatic_feet:=true), loaded on
# top of config/gurdy_control.yaml (same namespace key: roslaunch and `rosparam load` merge them).
# Prismatic joints: the command is a force in N, the gains are N/m, N/(m s). Each foot carries about
# a third of Gurdy's weight (~0.35 N), so the course's p 3.0 lets the legs collapse by 7 mm.
# Step responses in the pybullet stand-in (1 kHz), all three feet together while standing:
#   p 100, d 1:   sags 2.3 mm, 0 -> +0.015 m never within 2 mm
#   p 300, d 3:   sags 0.8 mm, +0.015 within 2 mm after 0.15 s
#   p 1000, d 5:  sags 0.2 mm, +0.015 within 2 mm after 0.10 s, -0.015 after 0.05 s   <- chosen
# (about critically damped for the foot alone: 2 sqrt(p m) = 6 with m 0.01 kg). The effort limit
# (5 N, joints.yaml) saturates the command beyond 5 mm of error. Standing on straight legs, a single
# foot moved by 1 cm tips Gurdy over (its feet stand only ~3 cm from the centre); crouched (after
# the course's init) one foot goes to +-0.02 m in 0.15 s with the robot still upright.
gurdy:
  lowerlegM1_footM1_joint_position_controller:
    type: effort_controllers/JointPositionController
    joint: lowerlegM1_footM1_joint
    pid: {p: 1000.0, i: 0.0, d: 5.0}
  lowerlegM2_footM2_joint_position_controller:
    type: effort_controllers/JointPositionController
    joint: lowerlegM2_footM2_joint
    pid: {p: 1000.0, i: 0.0, d: 5.0}
  lowerlegM3_footM3_joint_position_controller:
    type: effort_controllers/JointPositionController
    joint: lowerlegM3_footM3_joint
    pid: {p: 1000.0, i: 0.0, d: 5.0}
