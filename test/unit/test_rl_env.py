"""GurdyWalk-v0 (rl/env.py) on the real simulator: gymnasium's own checker, the same seed giving
the same trajectory bit for bit (again in the same env, in a fresh one and in AsyncVectorEnv's
worker processes), domain randomisation drawn within its ranges and present in the physics, the
observation/action layout (rl/policy_io.py) and the policy file's round trip (rl/policy.py)."""
import math
import warnings

import gymnasium as gym
import numpy as np
import pybullet as p
import pytest
from gymnasium.utils.env_checker import check_env

import my_gurdy_description.rl  # noqa: F401  (registers GurdyWalk-v0)
from my_gurdy_description import sim_math
from my_gurdy_description.control.bank import J_EFFORT_LIMIT
from my_gurdy_description.errors import GurdyError
from my_gurdy_description.rl import randomise
from my_gurdy_description.rl.env import GurdyWalkEnv
from my_gurdy_description.gait.legs import LegMap
from my_gurdy_description.rl.policy import LinearPolicy
from my_gurdy_description.rl.policy_io import PolicyIO

SHORT = dict(episode_seconds=0.4)


@pytest.fixture(scope='module')
def env():
    e = GurdyWalkEnv(**SHORT)
    yield e
    e.close()


def run(env, seed, steps=12):
    """Observations and rewards of `steps` seeded random actions after reset(seed)."""
    obs, info = env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    out, rewards = [obs], []
    for _ in range(steps):
        obs, reward, terminated, truncated, _ = env.step(
            rng.uniform(-1, 1, env.action_space.shape).astype(np.float32))
        out.append(obs)
        rewards.append(reward)
        if terminated or truncated:
            break
    return np.array(out), np.array(rewards), info


def test_gymnasium_checker_passes():
    made = gym.make('GurdyWalk-v0', render_mode='rgb_array', **SHORT)
    try:
        with warnings.catch_warnings():
            warnings.filterwarnings('ignore', message='.*infinity.*')
            check_env(made.unwrapped)
        made.reset(seed=0)
        picture = made.render()
        assert picture.shape == (240, 320, 3) and picture.dtype == np.uint8
        assert picture.std() > 10          # the robot on the checkered ground, not a blank
    finally:
        made.close()


def test_same_seed_same_trajectory_bit_for_bit(env):
    first = run(env, 7)
    other = run(env, 8)
    again = run(env, 7)
    fresh_env = GurdyWalkEnv(**SHORT)
    try:
        fresh = run(fresh_env, 7)
    finally:
        fresh_env.close()
    for a, b in ((first, again), (first, fresh)):
        assert a[0].tobytes() == b[0].tobytes() and a[1].tobytes() == b[1].tobytes()
        assert a[2]['command'] == b[2]['command'] and a[2]['randomisation'] == b[2]['randomisation']
    assert other[2]['command'] != first[2]['command']
    assert not np.array_equal(first[0][-1], other[0][-1])


def test_randomisation_drawn_in_range_and_applied():
    ranges = {'enabled': True, 'friction': [0.3, 0.4], 'mass': [1.5, 1.6],
              'motor_strength': [0.5, 0.6], 'latency': [0.004, 0.006]}
    e = GurdyWalkEnv(randomisation=ranges, settle_seconds=0.0, **SHORT)
    try:
        robot = e.robot
        seen = []
        for seed in range(6):
            _, info = e.reset(seed=seed)
            draw = info['randomisation']
            assert randomise.ranges_hold(draw, e.config['randomisation'], e.time_step), draw
            assert 4 <= e.latency <= 6
            dyn = {link: p.getDynamicsInfo(robot.body_id, i, physicsClientId=robot.client)
                   for link, i in robot.link_index.items()}
            seen.append((draw, dyn))
            for c in e.controllers:
                assert c.pid.gains.p == pytest.approx(3.0 * draw['motor_strength'], rel=1e-12)
                col = robot.hw.bank_columns.column[c.joint.name]
                assert e.harness.world.bank.J[J_EFFORT_LIMIT, col] == pytest.approx(
                    1.0 * draw['motor_strength'], rel=1e-12)
        (d0, y0), (d1, y1) = seen[0], seen[1]
        for link in robot.link_index:
            # the world is rebuilt at every reset: the ratios of two draws are the factors' ratio
            assert y0[link][1] / y1[link][1] == pytest.approx(d0['friction'] / d1['friction'])
            assert y0[link][0] / y1[link][0] == pytest.approx(d0['mass'][link] / d1['mass'][link])
    finally:
        e.close()
    with pytest.raises(GurdyError, match='randomisation.mass'):
        GurdyWalkEnv(randomisation={'mass': [1.2, 1.1]})


def test_action_zero_is_the_stand_pose_and_names_match(env):
    io = env.io
    assert np.array_equal(io.targets(np.zeros(io.n)), io.stand)
    assert np.all(io.targets(np.full(io.n, 5.0)) <= io.upper)
    assert len(io.observation_names()) == env.observation_space.shape[0] == 3 * io.n + 54
    obs, _ = env.reset(seed=1)
    assert obs[2 * io.n + 2] == pytest.approx(-1.0, abs=1e-3)     # gravity down, standing
    rng = np.random.default_rng(3)
    names = io.observation_names()
    k = names.index('clock/sin')
    for _ in range(20):                # gravity in the IMU frame = R(q)^T (0, 0, -1)
        q = tuple(rng.normal(size=4))
        unit = tuple(np.array(q) / np.linalg.norm(q))
        fresh = PolicyIO(LegMap.from_urdf(env.urdf_xml), env.config)   # heading error 0 at first
        obs = fresh.observation(np.zeros(io.n), np.ones(io.n), q, (1.0, 2.0, 3.0), np.zeros(io.n),
                                0.25, (0.01, -0.02, 0.3))
        gravity = sim_math.rotate(sim_math.quaternion_conjugate(unit), (0.0, 0.0, -1.0))
        assert obs[2 * io.n:2 * io.n + 3] == pytest.approx(gravity, abs=1e-6)
        assert list(obs[2 * io.n + 3:2 * io.n + 6]) == [1.0, 2.0, 3.0]
        scaled = np.array((0.01, -0.02, 0.3)) / io.command_scale
        clock = io.clock(0.25)
        assert obs[k:k + 5] == pytest.approx(clock + tuple(scaled))
        assert obs[k + 5:k + 11] == pytest.approx(np.outer(scaled, clock).ravel())
        assert obs[names.index('bias')] == 1.0
        parts = [max(scaled[0], 0), max(-scaled[0], 0), max(scaled[1], 0), max(-scaled[1], 0),
                 max(scaled[2], 0), max(-scaled[2], 0)]
        j = names.index('command_parts/vx+')
        assert obs[j:j + 6] == pytest.approx(parts)
        assert obs[j + 6:j + 18] == pytest.approx(np.outer(parts, clock).ravel())
        h = names.index('heading_parts/vx+')
        assert not obs[h:h + 18].any()                # no heading error at the first observation
    # a policy file's config from before the observation section: 3n + 11 entries, command as is
    old = PolicyIO(LegMap.from_urdf(env.urdf_xml), {k: v for k, v in env.config.items()
                                                     if k != 'observation'})
    assert old.obs_size == len(old.observation_names()) == 3 * io.n + 11
    obs = old.observation(np.zeros(io.n), np.ones(io.n), (0, 0, 0, 1), (1.0, 2.0, 3.0),
                          np.zeros(io.n), 0.25, (0.01, 0.02, 0.3))
    assert obs[-5:] == pytest.approx(io.clock(0.25) + (0.01, 0.02, 0.3))


def test_policy_file_round_trip(tmp_path, env):
    rng = np.random.default_rng(0)
    io = env.io
    policy = LinearPolicy(rng.normal(size=(io.n, io.obs_size)), rng.normal(size=io.obs_size),
                          rng.uniform(0.1, 2, io.obs_size), 123.0, io.observation_names(),
                          io.joints, variant='base', env_config=env.config,
                          training={'iteration': 3, 'curve': [{'eval_return': 1.5}]})
    path = str(tmp_path / 'walk.npz')
    policy.save(path)
    back = LinearPolicy.load(path)
    for key in ('weights', 'obs_mean', 'obs_std'):
        assert np.array_equal(getattr(back, key), getattr(policy, key))
    assert (back.obs_names, back.action_names, back.env_config, back.training, back.obs_count) == \
        (policy.obs_names, policy.action_names, policy.env_config, policy.training, 123.0)
    obs, _ = env.reset(seed=2)
    assert np.array_equal(back.act(obs), policy.act(obs))
    (tmp_path / 'bad.npz').write_bytes(b'not a policy')
    with pytest.raises(GurdyError, match='cannot read the policy file'):
        LinearPolicy.load(str(tmp_path / 'bad.npz'))


def test_async_vector_env_matches_single_envs(env):
    vec = gym.vector.AsyncVectorEnv([lambda: gym.make('GurdyWalk-v0', **SHORT)] * 2)
    try:
        obs, _ = vec.reset(seed=[11, 12])
        actions = np.zeros((2,) + env.action_space.shape, np.float32)
        seq = [obs]
        for _ in range(5):
            obs, *_ = vec.step(actions)
            seq.append(obs)
    finally:
        vec.close()
    for i, seed in enumerate((11, 12)):
        single = [env.reset(seed=seed)[0]] + [env.step(actions[i])[0] for _ in range(5)]
        assert np.array(single).tobytes() == np.array([s[i] for s in seq]).tobytes()


def test_make_vec_steps_as_single_envs_through_resets_and_errors(env):
    """gymnasium.make_vec gives rl/vector.py's GurdyVectorEnv (an AsyncVectorEnv with a lighter
    step): the same observations, rewards, flags and infos as the envs stepped alone, across the
    automatic reset after truncation (next-step mode with env 0 in this process, make_vec's
    default; same-step mode with a worker per env), and the envs' errors raised here."""
    from gymnasium.vector import AutoresetMode
    from my_gurdy_description.rl.vector import GurdyVectorEnv, make_vec
    steps = env.max_steps + 2                     # truncated at max_steps, reset on the next
    rng = np.random.default_rng(5)
    actions = rng.uniform(-1, 1, (steps, 2) + env.action_space.shape).astype(np.float32)
    vec = gym.make_vec('GurdyWalk-v0', num_envs=2, **SHORT)
    try:
        assert isinstance(vec, GurdyVectorEnv) and isinstance(vec, gym.vector.AsyncVectorEnv)
        assert len(vec.processes) == 1           # env 0 steps here, env 1 in a worker
        obs, _ = vec.reset(seed=[21, 22])
        got = [(obs.copy(), None, None, None)]
        for a in actions:
            obs, reward, terminated, truncated, info = vec.step(a)
            got.append((obs, reward, terminated | truncated, info['time']))
            assert info['_time'].all() and info['command'].dtype == object
        with pytest.raises(GurdyError, match='actions must have shape'):
            vec.step(actions[0, :1])
        vec.set_attr('latency', None)             # every env.step fails: raised here
        with warnings.catch_warnings(), pytest.raises(TypeError):
            warnings.simplefilter('ignore')       # gymnasium logs the workers' tracebacks
            vec.step(actions[0])
    finally:
        vec.close()
    for i, seed in enumerate((21, 22)):
        first, _ = env.reset(seed=seed)
        alone, done = [(first, None, None, None)], False
        for a in actions[:, i]:
            if done:
                o, info = env.reset()
                r, done = 0.0, False
            else:
                o, r, term, trunc, info = env.step(a)
                done = term or trunc
            alone.append((o, r, done, info['time']))
        assert np.array([g[0][i] for g in got]).tobytes() == np.array([a[0] for a in alone]).tobytes()
        assert [(g[1][i], g[2][i], g[3][i]) for g in got[1:]] == [a[1:] for a in alone[1:]]
    assert any(a[2] for a in alone)
    same = make_vec(1, autoreset_mode=AutoresetMode.SAME_STEP, in_process=False, **SHORT)
    try:
        assert len(same.processes) == 1          # env 0 in a worker
        same.reset(seed=23)
        for a in actions[:env.max_steps, :1]:
            obs, _, _, truncated, info = same.step(a)
        obs, truncated, info = obs.copy(), truncated.copy(), dict(info)
        same.set_attr('latency', None)            # the worker's env.step fails: raised here
        with warnings.catch_warnings(), pytest.raises(TypeError):
            warnings.simplefilter('ignore')
            same.step(actions[0, :1])
    finally:
        same.close()
    env.reset(seed=23)
    for a in actions[:env.max_steps, 0]:
        last = env.step(a)[0]
    assert truncated[0] and np.array_equal(info['final_obs'][0], last)
    assert np.array_equal(obs[0], env.reset()[0])


def test_commands_go_through_the_directions_and_the_reward_follows_them():
    e = GurdyWalkEnv(episode_seconds=0.4, command_seconds=0.1, randomisation={'enabled': False})
    try:
        _, info = e.reset(seed=4)
        directions = e.config['command']['base']['directions']
        seen = [info['command']]
        for _ in range(e.max_steps):
            _, reward, _, truncated, info = e.step(np.zeros(e.io.n, np.float32))
            seen.append(info['command'])
            # standing: (1 - |0 - cmd| / |cmd|) = 0, no heading drift, less the level stand's tilt
            assert abs(reward) < 0.02
        changes = [i for i in range(1, len(seen)) if seen[i] != seen[i - 1]]
        assert changes == [5, 10, 15, 20][:len(changes)] and len(changes) >= 3
        k = directions.index([np.sign(v) for v in seen[0]])
        for j, i in enumerate([0] + changes):
            speed = np.hypot(*seen[i][:2])
            assert 0.02 <= speed <= 0.03
            assert list(np.array(seen[i]) / speed) == directions[(k + j) % len(directions)]
        held, _ = e.reset(seed=4, options={'command': (0.0, 0.02, 0.0)})
        for _ in range(e.max_steps):
            *_, info = e.step(np.zeros(e.io.n, np.float32))
            assert info['command'] == [0.0, 0.02, 0.0]
    finally:
        e.close()


def test_the_heading_hold_turns_the_policys_wz_command(env):
    """observation.heading_gain: the wz entry is the scaled wz less gain x (heading - reference),
    the reference the first observation's heading turned on with the commanded wz, the error
    clipped to heading_limit; an observation at time 0 starts the reference again."""
    config = dict(env.config, observation=dict(env.config['observation'], heading_gain=5.0))
    io = PolicyIO(LegMap.from_urdf(env.urdf_xml), config)
    gain, limit, scale = io.heading_gain, io.heading_limit, io.command_scale[2]
    assert gain > 0 and limit > 0
    k = io.observation_names().index('command/wz')

    def wz_entry(yaw, time, wz):
        q = (0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2))
        return float(io.observation(np.zeros(io.n), np.zeros(io.n), q, (0, 0, 0), np.zeros(io.n),
                                    time, (0.0, 0.0, wz))[k])
    assert wz_entry(1.0, 0.0, 0.0) == 0.0                          # the reference: 1.0 rad
    assert wz_entry(1.1, 0.5, 0.0) == pytest.approx(-gain * 0.1, abs=1e-6)
    assert wz_entry(1.0 - 5 * limit, 1.0, 0.0) == pytest.approx(gain * limit, abs=1e-6)
    # commanded 0.2 rad/s for 1 s: a robot that turned 0.2 rad is on course
    assert wz_entry(1.2, 2.0, 0.2) == pytest.approx(0.2 / scale, abs=1e-6)
    assert wz_entry(3.0, 0.0, 0.0) == 0.0                          # time 0: a new reference
    assert wz_entry(3.0 - 2 * math.pi + 0.05, 0.2, 0.0) == pytest.approx(-gain * 0.05, abs=1e-5)


class _BoxEnv(gym.Env):
    """The smallest env with Box spaces (no simulation)."""
    observation_space = gym.spaces.Box(-1.0, 1.0, (2,), np.float32)
    action_space = gym.spaces.Box(-1.0, 1.0, (1,), np.float32)

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        return np.zeros(2, np.float32), {}

    def step(self, action):
        return np.zeros(2, np.float32), 0.0, False, False, {}


def _broken_env():
    raise ValueError('this env cannot be built')


def test_a_worker_whose_env_cannot_be_built_reports_why():
    from my_gurdy_description.rl.vector import GurdyVectorEnv
    with warnings.catch_warnings(), pytest.raises(ValueError, match='cannot be built'):
        warnings.simplefilter('ignore')            # gymnasium logs the worker's traceback
        GurdyVectorEnv([_BoxEnv, _broken_env])


def test_heading_parts_are_each_command_part_times_the_heading_error(env):
    io = env.io
    assert io.heading_parts and not io.heading_gain
    names = io.observation_names()
    h = names.index('heading_parts/vx+')

    def entries(yaw, time, command):
        q = (0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2))
        return io.observation(np.zeros(io.n), np.zeros(io.n), q, (0, 0, 0), np.zeros(io.n), time,
                              command)
    entries(0.5, 0.0, (0.03, 0.0, 0.0))                              # the reference: 0.5 rad
    obs = entries(0.6, 0.25, (-0.015, 0.0, 0.0))
    e = 0.1 / io.heading_limit
    clock = io.clock(0.25)
    assert obs[h:h + 6] == pytest.approx([0, 0, 0, 0.5 * e, 0.5 * e * clock[0],
                                          0.5 * e * clock[1]], abs=1e-6)    # vx-: 0.5
    assert not obs[h + 6:h + 18].any()
    assert names.index('command/wz') < h and obs[names.index('command/wz')] == 0.0
