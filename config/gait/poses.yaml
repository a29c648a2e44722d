# Named poses for `gurdy_joint_mover --mode pose --pose NAME`. Values in rad, per role (roles as
# in hop.yaml) and/or per joint (a joint name wins over its role); a pose may leave joints out.
# Every value is checked against the URDF limits when the mover starts: out of limits = error.
poses:
  zero:                       # every joint at its URDF zero
    upper: 0.0
    lower: 0.0
  init:                       # the first move of the init sequence
    upper: -1.55
    lower: 0.0
  stand:                      # the end of the init sequence, where hopping starts
    upper: -1.55
    lower: -1.55
  crouch:                     # the hop's low phase with c = 0.45
    upper: -1.55
    lower: -2.45
  lift_m1:                    # standing, leg M1 lifted
    upper: -1.55
    lower: -1.55
    head_upperlegM1_joint: -0.6
    upperlegM1_lowerlegM1_joint: -0.3
