# Controllers for jumping (launch/gurdy_jump.launch): config/gurdy_control.yaml's six position
# controllers with stiffer gains, for the jump actuator of urdf/gurdy.urdf.xacro jump:=true
# (config/gurdy/joints.yaml jump_limits: effort 3 N m, velocity 30 rad/s, against the course's
# 1 N m and 0.005 rad/s). Course gains {p: 3.0, i: 1.0, d: 0.0}: p 3 saturates the 3 N m only for
# errors above 1 rad, so the push-off is slower and the crouch softer. Figures:
# python3 -m my_gurdy_description.bench.jump
gurdy:
  joint_state_controller:
    type: joint_state_controller/JointStateController
    publish_rate: 50
  # One group controller for the six leg joints (upstream's JointGroupPositionController): the
  # jumper's targets change in the same control step for every joint. Six separate command topics
  # arrive a few ms apart, and that asymmetry tips the jump over (bench.jump --jitter 0.002:
  # 2/10 upright, against 10/10 together).
  legs_controller:
    type: effort_controllers/JointGroupPositionController
    joints: [head_upperlegM1_joint, head_upperlegM2_joint, head_upperlegM3_joint, upperlegM1_lowerlegM1_joint, upperlegM2_lowerlegM2_joint, upperlegM3_lowerlegM3_joint]
    head_upperlegM1_joint:
      pid: {p: 10.0, i: 0.0, d: 0.0}
    head_upperlegM2_joint:
      pid: {p: 10.0, i: 0.0, d: 0.0}
    head_upperlegM3_joint:
      pid: {p: 10.0, i: 0.0, d: 0.0}
    upperlegM1_lowerlegM1_joint:
      pid: {p: 10.0, i: 0.0, d: 0.0}
    upperlegM2_lowerlegM2_joint:
      pid: {p: 10.0, i: 0.0, d: 0.0}
    upperlegM3_lowerlegM3_joint:
      pid: {p: 10.0, i: 0.0, d: 0.0}
