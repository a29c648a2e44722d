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
  max_speed: 0.05             # m/s (commanded; what is reached: bench/walk.py): commands above are scaled down to this
  max_yaw_rate: 0.5           # rad/s
  timeout: 0.5                # s sim without cmd_vel -> stop (stand)
# The base model turning on the spot (gait/spin.py): the wave gait above with the same radial
# stride for every leg; the swing wave running clockwise round the body (M1 at -150 deg, then M3
# at +90, then M2 at -30) turns it counter-clockwise, the reverse order clockwise (foot slip; the
# rate depends on stride and period, not monotonically: bench/walk.py). The rate is
# closed-loop on the odom yaw: turn while the body lags the commanded heading by > band, stand
# while it is ahead; the commanded heading leads by at most max_lead.
base_turn:
  stride: 0.04                # m; open loop at period 0.45, 0.038..0.045 turn +0.67..+1.04 and
                              # -0.49..-0.73 rad/s; 0.03, or period 0.5, does not turn clockwise
  period: 0.42                # s; closed loop at +-0.3 rad/s for 6 s from 4 start phases, the
                              # slowest turn clockwise: 1.57 rad (0.45: 1.16), counter-clockwise 1.73
  ccw_order: [M1, M3, M2]
  band: 0.05                  # rad
  max_lead: 0.3               # rad
# The yaw_joints variant (xacro yaw_joints:=true): head_upperlegM{n}_yaw_joint turns each leg's plane
# about the head's Z at the hip, so every foot is placed in 2-D (gait/walk.py YawWalkGait: yaw + hip +
# knee IK). Wave gait: one foot at a time lifts and swings forward along the commanded motion, the
# stance feet move back together (and rotate about the body centre for angular.z): no foot slip.
yaw_joint: 'head_upperlegM{n}_yaw_joint'
yaw_gait:
  # Walking. All feet are down for (1/3 - swing_share) of the period between two swings, while
  # the body shifts from one lifted leg to the next (`shift` below): at 1.0 / 0.3 that is 0.033 s,
  # the body is still moving towards the two stance feet at ~0.4 m/s when the next foot lifts and
  # now and then tips over them (2 of 48 30-s walks: 16 directions x 3 gait phases); 0.9 / 0.27
  # (0.057 s) tipped none. Slower stepping walks slower (1.0 / 0.25: 0.028 m/s at worst), a
  # shorter swing with faster stepping (0.85 / 0.25) walked +x 15-20 deg to the left in its first
  # 6 s (rostest walk_sim)
  period: 0.9                 # s per cycle: every leg swings once
  swing_share: 0.27           # share of a leg's cycle in the air
  # the swing wave runs clockwise round the body. It yaws the body clockwise a little (the
  # heading loop's integral takes that out); the reverse order walks no better in any of the 8
  # directions (bench/walk.py, within the spread over gait phases)
  order: [M1, M3, M2]
  lift: 0.02                  # foot lift in swing
  # taller than the base stand: the hips stop at the horizontal (-1.55), so with the course's
  # stand (0.085, 0.069) a foot cannot reach further out; at 0.09 below base_link a foot reaches
  # 0.02..0.11 m from the head's axis, 0.07 below (lifted) up to 0.125 m
  stand_radius: 0.085
  stand_height: 0.09
  # m: every foot moved towards the leg in the air (the body away from it, over the other two
  # feet) so the lifted foot carries less and drags less. Less walks slower, more tips over
  # (0.0225: 1 of 48 walks)
  shift: 0.02
  # Turning on the spot (no linear velocity): the swing wave runs round the body in the turn's
  # sense (clockwise: ccw_order reversed after its first leg, M1, M3, M2); against it the turn
  # is slow (+0.2 rad/s at +0.5 commanded). The walking period / swing share turn clockwise at
  # only 0.14..0.22 rad/s. With the wave in the turn's sense the two stance feet are 0.0035 m
  # nearer the body centre than walking on average, so the walking shift tips Gurdy over them
  # (0.02: 7 of 24 turns from different gait phases fell, 0.0185: 4, 0.0175: none)
  turn:
    period: 1.0
    swing_share: 0.3
    ccw_order: [M1, M2, M3]
    shift: 0.0175
  yaw_limit: 0.8              # rad, the yaw joints' URDF limit
  # 1/s: closed-loop heading (odom/IMU yaw) -> extra yaw rate command, PI: the integral gain is
  # heading_gain^2 / 4 (critically damped; gait/walk.py HeadingHold)
  heading_gain: 1.0
  max_heading_rate: 0.5       # rad/s: at most this much yaw rate from the heading loop
  max_speed: 0.065            # m/s commanded at most (stride = speed x stance time)
  # closed-loop course on the odom position: the commanded direction turns by the integral of the
  # travelled-vs-commanded direction error (the gait's sideways bias)
  course_gain: 0.3            # 1/s
  max_course_correction: 0.6  # rad
  course_window: 2.0          # s of odom positions for the travelled direction
