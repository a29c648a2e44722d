# Gurdy joint placement (the course blueprint, converted to metres) and limits.
# Leg Mn hangs from head_link at hip[Mn]; every leg then uses the same knee and foot offsets.
base_head:          # fixed, base_link -> head_link
  xyz: [0, 0, 0]
  rpy: [0, 0, 0]
hip:                # head_upperlegM{n}_joint (revolute), legs 120 deg apart under the head
  M1:
    xyz: [-0.02165, -0.0125, -0.008]
    rpy: [!radians pi, 0, !radians pi/6]
  M2:
    xyz: [0.02165, -0.0125, -0.008]
    rpy: [!radians pi, 0, !radians 5*pi/6]
  M3:
    xyz: [0, 0.025, -0.008]
    rpy: [!radians pi, 0, !radians -pi/2]
knee:               # upperlegM{n}_lowerlegM{n}_joint (revolute)
  xyz: [0, 0.0095, 0.06]
  rpy: [0, 0, !radians pi]
foot:               # lowerlegM{n}_footM{n}_joint (fixed)
  xyz: [0, 0, 0.06]
  rpy: [0, 0, 0]
axis: [0, 1, 0]     # both revolute joints of every leg

# Limits (rad, N m, rad/s), as the course's joint mover states them.
limits:
  hip:
    lower: -1.55
    upper: 0.0
    effort: 1.0
    velocity: 0.005
  knee:
    lower: -2.9
    upper: 1.5708
    effort: 1.0
    velocity: 0.005

# Jump actuator (urdf/gurdy.urdf.xacro jump:=true, used by launch/gurdy_jump.launch only): the same
# ranges, a stronger and above all faster servo. With the course's velocity 0.005 rad/s the
# effort gate (effort zeroed while a joint moves faster than its limit) caps any push-off: the
# course's stand -> straight legs lifts the base by only 0.049 m and the feet never leave the
# ground (bench/jump.py --limits course). Measured figures: bench/jump.py.
jump_limits:
  hip:
    lower: -1.55
    upper: 0.0
    effort: 3.0
    velocity: 30.0
  knee:
    lower: -2.9
    upper: 1.5708
    effort: 3.0
    velocity: 30.0

# --- Variants, used only when their xacro arg is true ---------------------------------------------
# yaw_joints: head_upperlegM{n}_yaw_joint (revolute) sits at the hip position hip[Mn].xyz, turned by
# the hip's yaw only (rpy 0 0 yaw), and turns about its Z, which is the head's Z there; the hip joint
# then follows with the rest of the hip rotation (rpy roll pitch 0, xyz 0), so all joints at 0 give
# exactly the base model's pose (URDF rpy = Rz(yaw) Ry(pitch) Rx(roll)).
yaw_axis: [0, 0, 1]
# prismatic_feet: lowerlegM{n}_footM{n}_joint keeps the foot placement above and slides along +Z of
# the lower leg (away from the knee: + makes the leg longer).
foot_axis: [0, 0, 1]
# camera_arm: head_camera_arm_joint (pan, about the head's Z) on the centre of the head's top face
# (the head spans z 0..0.04), camera_arm_tilt_joint (tilt, about Y: + looks down) at the top of the
# 0.04 post plus half the camera box's height, and the fixed optical frame (ROS optical convention:
# z forward, x right, y down; the Gazebo camera looks along +X of camera_link).
camera_pan:
  xyz: [0, 0, 0.04]
  rpy: [0, 0, 0]
camera_tilt:
  xyz: [0, 0, 0.045]
  rpy: [0, 0, 0]
camera_optical:
  xyz: [0, 0, 0]
  rpy: [!radians -pi/2, 0, !radians -pi/2]
pan_axis: [0, 0, 1]
tilt_axis: [0, 1, 0]

# Variant limits (rad or m, N m or N, rad/s or m/s). Remember that for effort joints the velocity
# limit does not clamp speed: gazebo_ros_control zeroes the effort that pushes a joint faster than it.
variant_limits:
  # Same actuator as the hips (the course's effort 1.0, velocity 0.005), so the yaw joints behave like
  # head_upperlegM{n}_joint. +-0.8 rad (46 deg) keeps neighbouring legs, 120 deg apart, >= 28 deg apart.
  yaw:
    lower: -0.8
    upper: 0.8
    effort: 1.0
    velocity: 0.005
  # +-0.02 m about the base length: 0 is the base model (it stands as the base does), -0.02 shortens
  # the leg by a sixth, +0.02 lengthens it while the rod still overlaps the lower leg. 5 N is about
  # 5x Gurdy's whole weight; effort is gated above 0.1 m/s (a whole 0.04 m stroke in 0.4 s).
  foot:
    lower: -0.02
    upper: 0.02
    effort: 5.0
    velocity: 0.1
  # A micro pan-tilt servo: 0.1 N m (the camera box is centred on the tilt axis, so gravity needs
  # ~0), 1 rad/s; pan almost all round (+-172 deg), tilt 29 deg up to 74 deg down (+ is down).
  camera_pan:
    lower: -3.0
    upper: 3.0
    effort: 0.1
    velocity: 1.0
  camera_tilt:
    lower: -0.5
    upper: 1.3
    effort: 0.1
    velocity: 1.0
