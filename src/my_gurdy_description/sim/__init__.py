"""The pybullet stand-in for Gazebo: world, robots loaded from URDF, gazebo tags, stepping."""
