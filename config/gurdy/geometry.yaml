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
