# Gurdy visuals: meshes (authored in the link frame, so they overlay the collision shapes with an
# identity visual origin) and rviz colours (rgba). The feet and base_link always show their shapes.
mesh_dir: package://my_gurdy_description/models/gurdy/meshes
mesh:
  head_link: gurdy_head_v2.dae
  upperleg: gurdy_higherleg_v2.dae
  lowerleg: gurdy_lowerleg_v2.dae
material:
  base_link: {name: gurdy_black, rgba: [0.1, 0.1, 0.1, 1.0]}
  head_link: {name: gurdy_orange, rgba: [1.0, 0.55, 0.1, 1.0]}
  upperleg: {name: gurdy_grey, rgba: [0.6, 0.6, 0.65, 1.0]}
  lowerleg: {name: gurdy_dark_grey, rgba: [0.35, 0.35, 0.4, 1.0]}
  foot: {name: gurdy_red, rgba: [0.85, 0.1, 0.1, 1.0]}
  # variants, declared only when their xacro arg is true (the foot rod is foot-coloured)
  yaw_link: {name: gurdy_yaw_orange, rgba: [0.9, 0.45, 0.05, 1.0]}
  camera_arm: {name: gurdy_camera_grey, rgba: [0.75, 0.75, 0.8, 1.0]}
  camera: {name: gurdy_camera_black, rgba: [0.05, 0.05, 0.05, 1.0]}
