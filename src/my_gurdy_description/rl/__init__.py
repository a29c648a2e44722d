"""Reinforcement learning on the in-loop simulator: the gymnasium environment GurdyWalk-v0
(rl/env.py), the observation and action code it shares with controllers (rl/policy_io.py), the
policy file (rl/policy.py) and the Ray trainer (rl/train.py). Importing this package registers
the environment ids with gymnasium:

    import gymnasium, my_gurdy_description.rl
    env = gymnasium.make('GurdyWalk-v0', variant='yaw_joints')
    vec = gymnasium.make_vec('GurdyWalk-v0', num_envs=2)      # rl/vector.py: env 0 here, 1 worker
"""
ENV_ID = 'GurdyWalk-v0'
ENTRY_POINT = 'my_gurdy_description.rl.env:GurdyWalkEnv'
VECTOR_ENTRY_POINT = 'my_gurdy_description.rl.vector:make_vec'


def register():
    """Register GurdyWalk-v0 with gymnasium (once)."""
    import gymnasium
    if ENV_ID not in gymnasium.registry:
        gymnasium.register(id=ENV_ID, entry_point=ENTRY_POINT, vector_entry_point=VECTOR_ENTRY_POINT,
                           disable_env_checker=False)


register()
