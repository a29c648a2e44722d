# cmd_vel walking (issue 6): gurdy_walker, gait/walk.py. Lengths in m, angles in deg, times in s.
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
  max_speed: 0.05             # m/s (commanded; what is reached: tools/bench_walk.py): commands above are scaled down to this
  max_yaw_rate: 0.5           # rad/s
  timeout: 0.5                # s sim without cmd_vel -> stop (stand)
