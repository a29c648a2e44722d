"""Gurdy's gaits: joint tables, move sequences (init, hop, random, poses) and the move runner.

ROS-free cores with time injected (angles, joints, mover, runner, config); the rospy node is ros_mover.
"""
