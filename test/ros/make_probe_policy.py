#!/usr/bin/env python3
"""Write the probe policy of policy_sim.test (rl/policy.py's LinearPolicy.clock_gait for the
course's base model, the package's env config) to the path given, and print it (the value of a launch file's param)."""
import os
import sys

from my_gurdy_description.description.generate import run_xacro
from my_gurdy_description.gait.legs import LegMap
from my_gurdy_description.resources import resource
from my_gurdy_description.rl.config import load_env_config
from my_gurdy_description.rl.policy import LinearPolicy
from my_gurdy_description.rl.policy_io import PolicyIO

if __name__ == '__main__':
    config = load_env_config()
    io = PolicyIO(LegMap.from_urdf(run_xacro(resource('urdf', 'gurdy.urdf.xacro'), {})), config)
    os.makedirs(os.path.dirname(os.path.abspath(sys.argv[1])), exist_ok=True)
    LinearPolicy.clock_gait(io, variant='base', env_config=config).save(sys.argv[1])
    sys.stdout.write(sys.argv[1])
