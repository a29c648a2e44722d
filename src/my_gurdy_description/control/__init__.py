"""ros_control's pieces, ROS-free cores first: PID, joint controllers, controller manager."""
