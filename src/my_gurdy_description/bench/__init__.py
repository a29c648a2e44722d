"""The developers' part of the package, beside what users run: the benchmarks (`make bench`,
`make soak`, `make tuning`: speed of the simulator and of the behaviours, measured on the code
users run and printed as ratios or figures from one run), the measuring rig (rig.py) and the ROS
stepping driver (ros_bench.SimDriver) that the tests use too. Nothing outside bench/ imports it,
and it needs nothing a user's install lacks (no git, no checkout)."""
