# The walking gaits' numbers (gait/walk_config.py), read by the walking controller
# (config/control/walk_controller.yaml). Lengths in m, angles in rad, times in s. The legs
# themselves (names, directions, link lengths, joint limits) come from the robot's URDF
# (gait/legs.py). Measurements behind these values:
# docs/tuning.md (python3 -m my_gurdy_description.bench.tuning).
gait:                         # the base model's wave gait
  period: 0.45                # s per cycle: every leg swings once (wave gait)
  swing_share: 0.3            # share of a leg's cycle spent in the air
  order: [M1, M3, M2]         # swing order; leg k starts its swing at k / 3 of the cycle
  stand_radius: 0.085         # foot distance from the head's axis (the course's stand pose)
  stand_height: 0.069         # foot centre below base_link (the course's stand pose)
  lift: 0.03                  # foot lift in swing
  stride: 0.08                # radial stride of a leg pointing along the commanded direction
  max_speed: 0.05             # m/s: the stride is stride x speed / max_speed (faster commands are cut)
# The base model turning on the spot (gait/spin.py): the wave gait above with one radial stride
# for every leg, the swing wave running against the turn (foot slip), closed-loop on the yaw.
base_turn:
  stride: 0.04                # m: turns both ways (0.03 does not turn clockwise)
  period: 0.42                # s: the fastest clockwise turn closed-loop (0.45 is slower)
  ccw_order: [M1, M3, M2]     # the swing order that turns counter-clockwise
  band: 0.05                  # rad: turn while the body lags the commanded heading by more
  max_lead: 0.3               # rad: the commanded heading leads the body by at most this
# The yaw_joints variant (xacro yaw_joints:=true): each leg's yaw joint turns its plane about the
# head's Z at the hip, so every foot is placed in 2-D (gait/walk.py YawWalkGait: yaw + hip + knee
# IK). Wave gait: one foot at a time lifts and swings forward along the commanded motion, the
# stance feet move back together (and rotate about the body centre for angular.z): no foot slip.
yaw_gait:
  period: 0.9                 # s per cycle: long enough all-feet-down time not to tip over
  swing_share: 0.27           # share of a leg's cycle in the air: with the period, no tip-over
  order: [M1, M3, M2]         # swing wave clockwise (the reverse walks no better)
  lift: 0.02                  # m: foot lift in swing
  stand_radius: 0.085         # m: the course's stand radius
  stand_height: 0.09          # m: taller than the base stand, so the feet reach out in 2-D
  shift: 0.02                 # m: body away from the lifted foot (less drags, more tips over)
  slow_shift: 0.015           # m: the shift standing still: the full one tips a slow walk over
  shift_speed: 0.05           # m/s: the shift grows from slow_shift to shift up to this speed
  turn:                       # turning on the spot: the swing wave runs in the turn's sense
    period: 1.0               # s: turns clockwise as fast as counter-clockwise
    swing_share: 0.3
    ccw_order: [M1, M2, M3]
    shift: 0.0175             # m: the largest shift that never tipped over while turning
  heading_gain: 1.0           # 1/s: PI heading hold, integral gain heading_gain^2 / 4 (critically damped)
  max_heading_rate: 0.5       # rad/s: at most this much yaw rate from the heading loop
  max_speed: 0.065            # m/s sent to the gait at most (stride = speed x stance time)
  velocity_gain: 0.5          # 1/s: the command sent is scaled and turned by the integral of the velocity error
  velocity_window: 1.8        # s of base positions for the velocity achieved (two walking periods)
