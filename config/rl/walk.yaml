# GurdyWalk-v0 (my_gurdy_description.rl): the gymnasium environment over the simulator's own loop
# (World + hardware interface + the course's position controllers at 1 kHz). Times in s of sim,
# angles in rad, speeds in m/s and rad/s. A policy file keeps the copy of this it was trained with.
policy_rate: 50               # Hz: one env step = 1000 / 50 = 20 physics steps of 1 ms
episode_seconds: 10.0         # then the episode is truncated (500 steps at 50 Hz)
settle_seconds: 0.3           # after a reset, standing (no action) before the first observation
action_scale: 0.5             # rad: action +-1 puts a joint's target this far from the stand pose
gait_clock_hz: 1.0            # the gait clock in the observation: sin and cos of 2 pi f t
imu_noise_seed: 0             # the IMU's noise stream (the URDF's gaussianNoise, 0 for Gurdy)
# The commanded planar velocity (base_link frame: forward, left, counter-clockwise), one value per
# axis drawn uniformly at each reset; each variant has its own ranges.
command:
  base:       {vx: [-0.03, 0.03], vy: [-0.03, 0.03], wz: [0.0, 0.0]}
  yaw_joints: {vx: [-0.06, 0.06], vy: [-0.06, 0.06], wz: [-0.3, 0.3]}
# Reward per env step (see the README's section for learners):
#   tracking * exp(-(|v_xy - cmd_xy| / velocity_scale)^2) + yaw_tracking * exp(-((wz - cmd_wz) / yaw_rate_scale)^2)
#   - action_rate * mean((a - a_prev)^2) - tilt * tilt_rad^2, and - fall once when it falls
reward:
  tracking: 1.0
  velocity_scale: 0.02
  yaw_tracking: 0.5
  yaw_rate_scale: 0.2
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
