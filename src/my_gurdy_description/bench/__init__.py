"""The developers' benchmark harness (`make bench`): speed of the simulator (speed, stepping) and
of the behaviours (fall, jump, walk, walk_ros, locomotion), measured on the code users run and
printed as ratios or figures from one run."""
