# Gurdy masses (kg, the course's values) and inertia scale factors.
# base_link has no mass and no <inertial>: "a non-functional element" (course).
#
# Inertias are computed in the xacro from each link's mass and collision shape (solid cylinder:
# ixx = iyy = m (3 r^2 + l^2) / 12, izz = m r^2 / 2; solid sphere: 2 m r^2 / 5) and then multiplied
# by `inertia_scale`. Following the course solution, the legs use 10x and the feet 5x their true
# inertia: such thin 10 g links have inertias of ~1e-6..1e-8 kg m^2, which make the joints twitch
# and jitter under the position controllers ("way less twitching" with the scaled values).
# The head keeps its true inertia.
mass:
  head_link: 0.01
  upperleg: 0.01
  lowerleg: 0.01
  foot: 0.01
inertia_scale:
  head_link: 1
  upperleg: 10
  lowerleg: 10
  foot: 5
