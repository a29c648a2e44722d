"""Recording a run of Gurdy (joint readings, base poses, commands, moves) and what is made from it:
numbers (stats), pictures (an animated GIF replayed headless in pybullet, a still) and a plot.

Runs are rosbags: ros_recorder runs `rosbag record`, bag reads a bag into a Recording; the rest
is ROS-free.
"""
