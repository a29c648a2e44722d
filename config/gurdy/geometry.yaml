# Gurdy link geometry: the course's collision shapes, in metres.
# `origin` is the shape's centre in its link frame (the course solution's placement: the head sits
# on base_link and the legs hang along +Z of their own frames). The meshes are authored in the link
# frame, so with meshes:=true the visual origin is identity; with meshes:=false the visual is this
# shape at this origin.
base_link:
  shape: box
  size: [0.01, 0.01, 0.01]
  origin: [0, 0, 0]
head_link:
  shape: cylinder
  radius: 0.05
  length: 0.04
  origin: [0, 0, 0.02]
upperleg:
  shape: cylinder
  radius: 0.0025
  length: 0.06
  origin: [0, 0, 0.03]
lowerleg:
  shape: cylinder
  radius: 0.0015
  length: 0.06
  origin: [0, 0, 0.03]
foot:
  shape: sphere
  radius: 0.008
  origin: [0, 0, 0]

# --- Variants, used only when their xacro arg is true ---------------------------------------------
# yaw_joints: the hub between the head's underside and the upper leg. Its frame is at the hip with
# the head's orientation turned to the leg (Z up), so the hub reaches up to the head (z 0..0.008).
yaw_link:
  shape: cylinder
  radius: 0.004
  length: 0.008
  origin: [0, 0, 0.004]
# prismatic_feet: the piston rod above each foot (a second visual of the foot link, no collision).
# It runs up the lower leg (-Z of the foot frame) and is thinner than the lower leg (r 0.0015), so it
# hides inside it at 0 and still overlaps it by 0.01 at the joint's +0.02 upper limit.
foot_rod:
  shape: cylinder
  radius: 0.001
  length: 0.03
  origin: [0, 0, -0.015]
# camera_arm: a post standing on the centre of the head's top, and the camera box at its tip
# (centred on the tilt axis; the image looks along +X).
camera_arm:
  shape: cylinder
  radius: 0.003
  length: 0.04
  origin: [0, 0, 0.02]
camera:
  shape: box
  size: [0.01, 0.02, 0.01]
  origin: [0, 0, 0]
