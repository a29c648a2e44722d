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
