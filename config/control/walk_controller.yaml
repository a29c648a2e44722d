# The walking controller (control/walk_controller.py), loaded on top of config/gurdy_control.yaml
# by launch/gurdy_walk.launch; while it runs it owns the leg joints (the position controllers on
# them are stopped). The gait's numbers are config/gait/walk.yaml (loaded as walk_controller/gait),
# the fall routine's config/gait/fall.yaml (walk_controller/fall).
gurdy:
  walk_controller:
    type: my_gurdy_description/WalkController
    pid: {p: 3.0, i: 1.0, d: 0.0}       # every leg joint: the course's position controller gains
    rate: 50                            # Hz sim: gait targets, loops and fall checks
    cmd_vel_timeout: 0.5                # s sim without cmd_vel -> stand
    linear:
      x: {has_velocity_limits: true, max_velocity: 0.04, has_acceleration_limits: true, max_acceleration: 0.1}
      y: {has_velocity_limits: true, max_velocity: 0.04, has_acceleration_limits: true, max_acceleration: 0.1}
    angular:
      z: {has_velocity_limits: true, max_velocity: 0.5, has_acceleration_limits: true, max_acceleration: 1.0}
    fall_recovery: true                 # fall detection on the IMU; recovery pre-empts walking
