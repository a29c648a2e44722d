# Jumping (gait/jump.py): the jump controller of launch/gurdy_jump.launch. Joint targets in rad,
# times in sim s. Needs the jump actuator (xacro jump:=true: config/gurdy/joints.yaml jump_limits)
# and the jump gains (config/control/jump.yaml); with the course's limits it cannot leave the ground.
# One jump = these phases in order, each held for its duration (every leg the same targets:
# upper = the hip, lower = the knee, of the legs the robot's URDF has).
phases:
  - name: crouch              # the course's stand (end of its init): body low, knees up and out
    duration: 1.0
    upper: -1.55
    lower: -1.55
  - name: extend              # legs straight down as fast as the servos go: the push-off
    duration: 0.08
    upper: 0.0
    lower: 0.0
  - name: tuck                # in the air: legs half folded, the same on both joints (a tuck of
    duration: 0.35            # -1.0 / -2.0 spins the body: 1-5 of 6 jumps land on the side)
    upper: -1.2
    lower: -1.2
  - name: land                # back to the crouch before touchdown: the knees absorb the landing
    duration: 1.0
    upper: -1.55
    lower: -1.55
rest: 0.5                     # s standing (crouch targets) between two jumps
