# The policy controller (control/policy_controller.py), loaded on top of config/gurdy_control.yaml
# by launch/gurdy_policy.launch (which sets policy_controller/policy, the policy file, and loads
# config/gait/fall.yaml as policy_controller/fall); while it runs it owns the leg joints (the
# position controllers on them are stopped). Its rate is the policy's (the policy file's
# policy_rate); cmd_vel is taken as by the walking controller (config/control/walk_controller.yaml),
# the velocity bounds narrowed to the command ranges the policy was trained on (the committed
# policies: 0.03 m/s for the base model, 0.075 m/s for the yaw variant, no turning), so the bounds
# here are only the outer ones.
gurdy:
  policy_controller:
    type: my_gurdy_description/PolicyController
    pid: {p: 3.0, i: 1.0, d: 0.0}       # every leg joint: the gains the policy was trained with
    cmd_vel_timeout: 0.5                # s sim without cmd_vel -> command zero
    linear:
      x: {has_velocity_limits: true, max_velocity: 0.1, has_acceleration_limits: true, max_acceleration: 0.1}
      y: {has_velocity_limits: true, max_velocity: 0.1, has_acceleration_limits: true, max_acceleration: 0.1}
    angular:
      z: {has_velocity_limits: true, max_velocity: 0.3, has_acceleration_limits: true, max_acceleration: 1.0}
    fall_recovery: true                 # fall detection on the IMU; recovery pre-empts the policy
