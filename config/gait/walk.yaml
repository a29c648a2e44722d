# cmd_vel walking: gurdy_walker, gait/walk.py. Lengths in m, angles in deg, times in s.
legs:
  # leg number -> direction (deg, base_link frame) of the hip from the head's centre: the plane
  # the leg swings in (hip pitch + knee, both about the hip's y axis)
  M1: -150.0
  M2: -30.0
  M3: 90.0
upper_joint: 'head_upperlegM{n}_joint'
lower_joint: 'upperlegM{n}_lowerlegM{n}_joint'
kinematics:                   # the leg in its plane (urdf: config/gurdy/geometry.yaml)
  hip_radius: 0.025           # hip distance from the head's axis
  hip_z: -0.008               # hip below base_link
  upper: 0.06                 # upper leg length (hip to knee)
  lower: 0.06                 # lower leg length (knee to foot centre)
gait:
  period: 0.45                # s per cycle: every leg swings once (wave gait)
  swing_share: 0.3            # share of a leg's cycle spent in the air
  order: [M1, M3, M2]         # swing order; leg k starts its swing at k / 3 of the cycle
  stand_radius: 0.085         # foot distance from the head's axis (the course's stand pose)
  stand_height: 0.069         # foot centre below base_link (the course's stand pose)
  lift: 0.03                  # foot lift in swing
  stride: 0.08                # radial stride of a leg pointing along the commanded direction
limits:
  max_speed: 0.05             # m/s (commanded; what is reached: bench/walk.py): commands above are scaled down to this
  max_yaw_rate: 0.5           # rad/s
  timeout: 0.5                # s sim without cmd_vel -> stop (stand)
# The base model turning on the spot (gait/spin.py): the wave gait above with one radial stride
# for every leg, the swing wave running against the turn (foot slip), closed-loop on the odom yaw.
# Measurements behind these values: docs/tuning.md (python3 -m my_gurdy_description.bench.tuning).
base_turn:
  stride: 0.04                # m: turns both ways (0.03 does not turn clockwise)
  period: 0.42                # s: the fastest clockwise turn closed-loop (0.45 is slower)
  ccw_order: [M1, M3, M2]     # the swing order that turns counter-clockwise
  band: 0.05                  # rad: turn while the body lags the commanded heading by more
  max_lead: 0.3               # rad: the commanded heading leads the body by at most this
# The yaw_joints variant (xacro yaw_joints:=true): head_upperlegM{n}_yaw_joint turns each leg's plane
# about the head's Z at the hip, so every foot is placed in 2-D (gait/walk.py YawWalkGait: yaw + hip +
# knee IK). Wave gait: one foot at a time lifts and swings forward along the commanded motion, the
# stance feet move back together (and rotate about the body centre for angular.z): no foot slip.
yaw_joint: 'head_upperlegM{n}_yaw_joint'
yaw_gait:
  period: 0.9                 # s per cycle: long enough all-feet-down time not to tip over
  swing_share: 0.27           # share of a leg's cycle in the air: with the period, no tip-over
  order: [M1, M3, M2]         # swing wave clockwise (the reverse walks no better)
  lift: 0.02                  # m: foot lift in swing
  stand_radius: 0.085         # m: the course's stand radius
  stand_height: 0.09          # m: taller than the base stand, so the feet reach out in 2-D
  shift: 0.02                 # m: body away from the lifted foot (less drags, more tips over)
  turn:                       # turning on the spot: the swing wave runs in the turn's sense
    period: 1.0               # s: turns clockwise as fast as counter-clockwise
    swing_share: 0.3
    ccw_order: [M1, M2, M3]
    shift: 0.0175             # m: the largest shift that never tipped over while turning
  yaw_limit: 0.8              # rad: the yaw joints' URDF limit
  heading_gain: 1.0           # 1/s: PI heading hold, integral gain heading_gain^2 / 4 (critically damped)
  max_heading_rate: 0.5       # rad/s: at most this much yaw rate from the heading loop
  max_speed: 0.065            # m/s commanded at most (stride = speed x stance time)
  course_gain: 0.3            # 1/s: the commanded direction turns by the travelled-direction error
  max_course_correction: 0.6  # rad: at most this much course correction
  course_window: 2.0          # s of odom positions for the travelled direction
