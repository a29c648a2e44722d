# GurdyWalk-v0 (my_gurdy_description.rl): the gymnasium environment over the simulator's own loop
# (World + hardware interface + the course's position controllers at 1 kHz). Times in s of sim,
# angles in rad, speeds in m/s and rad/s. A policy file keeps the copy of this it was trained with.
policy_rate: 50               # Hz: one env step = 1000 / 50 = 20 physics steps of 1 ms
episode_seconds: 6.0          # then the episode is truncated (300 steps at 50 Hz)
settle_seconds: 0.3           # after a reset, standing (no action) before the first observation
action_scale: 0.5             # rad: action +-1 puts a joint's target this far from the stand pose
gait_clock_hz: 2.0            # the gait clock in the observation: sin and cos of 2 pi f t
imu_noise_seed: 0             # the IMU's noise stream (the URDF's gaussianNoise, 0 for Gurdy)
# The commanded velocity (base_link frame: forward, left, counter-clockwise) drawn at each reset,
# per variant: either {directions: [[vx, vy, wz], ...], speed: [low, high]} (one direction drawn,
# times a speed drawn uniformly) or {vx: [low, high], vy: ..., wz: ...} (each axis drawn uniformly).
# The walking goals are forward, backward and sideways; training on them alone learns them sooner.
# With directions, every command_seconds (0: never) the command moves on to the next direction (in
# the list's order, from the one drawn at reset) at a newly drawn speed: one episode asks for every
# direction, so every rollout of the training scores the policy on all of them.
command_seconds: 1.5           # s: 3 gait cycles a direction, all four in a 6-s episode
command:
  base:       {directions: [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0]], speed: [0.02, 0.03]}
  yaw_joints: {directions: [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0]], speed: [0.065, 0.075]}
# What a policy sees besides the robot's own state (rl/policy_io.py): the command divided by
# command_scale (so it is of order 1, as the other entries are), and with clock_command the command
# times the gait clock, which lets a linear policy reverse its gait with the command. bias: a
# constant 1. command_parts: each command entry's positive and negative part, and those times the
# clock, so each direction has a gait of its own. heading_parts: each part times the heading error
# over heading_limit, alone and times the clock: each direction's own heading correction.
# heading_gain: the policy's wz command less this times the heading error (a policy that has
# learnt to turn for wz then holds its heading with those turns; 0: off). The heading error is the
# IMU's heading less a reference that turns with the commanded wz, at most heading_limit rad.
observation:
  command_scale: [0.03, 0.03, 0.3]
  clock_command: true
  bias: true
  command_parts: true
  heading_parts: true
  heading_gain: 0.0
  heading_limit: 0.3
# Reward per env step, v the base's planar velocity over the last velocity_window s in its own frame
# (a gait's speed varies within a cycle), cmd the command, drift the heading gained against wz t:
#   tracking * (1 - min(3, |v - cmd| / max(|cmd|, velocity_scale)))     (0 standing, 1 on command)
#   + yaw_tracking * exp(-((wz - cmd_wz) / yaw_rate_scale)^2) - heading * |drift rad|
#   - action_rate * mean((a - a_prev)^2) - tilt * tilt_rad^2, and - fall once when it falls
reward:
  tracking: 1.0
  velocity_scale: 0.01        # m/s
  velocity_window: 0.5        # s: one cycle of the gait clock
  yaw_tracking: 0.0
  yaw_rate_scale: 0.2         # rad/s
  heading: 1.0                # per rad of heading drift
  action_rate: 0.1
  tilt: 1.0
  fall: 10.0
# Domain randomisation: drawn at every reset from the reset's seed, uniform in [low, high].
# Off (enabled: false) the world is exactly the simulator users run through ROS.
randomisation:
  enabled: true
  friction: [0.6, 1.2]        # times every link's contact friction
  mass: [0.85, 1.15]          # times each link's mass and inertia (each link its own factor)
  motor_strength: [0.85, 1.15]  # times the position controllers' gains and the joints' effort limit
  latency: [0.0, 0.01]        # s (whole physics steps): an action reaches the controllers this late
