"""The user's commands: `make demo` (demo), `make screenshot` (urdf_visualize, screenshot), `make
meshes` (meshes), `make graph` (graph), the gait figure (gait_figure), the slider GUI wrapper
(jsp_gui), and the helpers they share (launching, ros_master, figures, image_check)."""
