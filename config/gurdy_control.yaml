# Controllers of Gurdy, as the course's gurdy_control.yaml: loaded under the robot's namespace.
gurdy:
  # Publish all joint states -----------------------------------
  joint_state_controller:
    type: joint_state_controller/JointStateController
    publish_rate: 50

  # Position controllers (effort interface) ---------------------
  head_upperlegM1_joint_position_controller:
    type: effort_controllers/JointPositionController
    joint: head_upperlegM1_joint
    pid: {p: 3.0, i: 1.0, d: 0.0}
  head_upperlegM2_joint_position_controller:
    type: effort_controllers/JointPositionController
    joint: head_upperlegM2_joint
    pid: {p: 3.0, i: 1.0, d: 0.0}
  head_upperlegM3_joint_position_controller:
    type: effort_controllers/JointPositionController
    joint: head_upperlegM3_joint
    pid: {p: 3.0, i: 1.0, d: 0.0}
  upperlegM1_lowerlegM1_joint_position_controller:
    type: effort_controllers/JointPositionController
    joint: upperlegM1_lowerlegM1_joint
    pid: {p: 3.0, i: 1.0, d: 0.0}
  upperlegM2_lowerlegM2_joint_position_controller:
    type: effort_controllers/JointPositionController
    joint: upperlegM2_lowerlegM2_joint
    pid: {p: 3.0, i: 1.0, d: 0.0}
  upperlegM3_lowerlegM3_joint_position_controller:
    type: effort_controllers/JointPositionController
    joint: upperlegM3_lowerlegM3_joint
    pid: {p: 3.0, i: 1.0, d: 0.0}
