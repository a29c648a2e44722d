# Gurdy masses (kg, the course's values) and inertia scale factors.
# base_link has no mass and no <inertial>: "a non-functional element" (course).
#
# Inertias are computed in the xacro from each link's mass and collision shape (solid cylinder:
# ixx = iyy = m (3 r^2 + l^2) / 12, izz = m r^2 / 2; solid sphere: 2 m r^2 / 5) and then multiplied
# by `inertia_scale`. Following the course solution, the legs use 10x and the feet 5x their true
# inertia: such thin 10 g links have inertias of ~1e-6..1e-8 kg m^2, which make the joints twitch
# and jitter under the position controllers ("way less twitching" with the scaled values).
# The head keeps its true inertia.
#
# Variants (used only when their xacro arg is true): light parts of a few grams, so the
# legs' servos (effort 1.0) and gains keep working: the three yaw hubs add 0.006 kg, the camera arm
# 0.008 kg (8 % of the base robot's 0.10 kg; sitting on top of the head it raises the standing
# centre of mass by ~1 cm), the prismatic feet add nothing (same foot links). Their inertias are
# scaled 10x as the legs', for the same reason: the camera's true tilt inertia (6.7e-8 kg m^2) would
# need gains 10x smaller still (see config/control/camera_arm.yaml).
mass:
  head_link: 0.01
  upperleg: 0.01
  lowerleg: 0.01
  foot: 0.01
  yaw_link: 0.002
  camera_arm: 0.004
  camera: 0.004
inertia_scale:
  head_link: 1
  upperleg: 10
  lowerleg: 10
  foot: 5
  yaw_link: 10
  camera_arm: 10
  camera: 10
