"""Recording a run of Gurdy (joint readings, base poses, commands, moves) and what is made from it:
numbers (stats), pictures (an animated GIF replayed headless in pybullet, a still) and a plot.

ROS-free apart from ros_recorder, which fills a Recording from the live topics and services.
"""
