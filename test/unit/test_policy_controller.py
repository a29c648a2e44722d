"""The policy controller (control/policy_controller.py) in the ROS-free harness against the
environment (rl/env.py, randomisation off) with the same policy file and cmd_vel script, on both
models: the same observation and the same action at every policy tick and the same base
trajectory, bit for bit; bad policy files give one-line errors, at load and from gurdy_policy.launch's check
(scripts/policy_file); commands beyond the training ranges are clamped."""
import numpy as np
import pytest

from my_gurdy_description.rl import policy as policy_file
from my_gurdy_description.control.cmd_vel import CLAMPED, OK
from my_gurdy_description.errors import GurdyError
from my_gurdy_description.resources import resource
from my_gurdy_description.rl import replay
from my_gurdy_description.rl.env import GurdyWalkEnv
from my_gurdy_description.rl.policy import LinearPolicy
from my_gurdy_description.sim.harness import Harness

TICKS = 40                     # policy ticks compared (0.8 s at 50 Hz)
SCRIPT = [(0.0, (0.03, 0.0, 0.0)), (0.5, (-0.01, 0.02, 0.0))]


@pytest.fixture(scope='module')
def env():
    e = GurdyWalkEnv('base', randomisation={'enabled': False})
    yield e
    e.close()


@pytest.fixture(scope='module')
def yaw_env():
    e = GurdyWalkEnv('yaw_joints', randomisation={'enabled': False})
    yield e
    e.close()


def save(policy, tmp_path, name='policy.npz'):
    path = str(tmp_path / name)
    policy.save(path)
    return path


def harness_for(env, path):
    """The env's robot at the env's spawn state, the policy controller running `path`."""
    spawn = env.harness.robot
    h = Harness(env.urdf_xml, pose=spawn.spawn_pose, joint_positions=spawn.spawn_joints)
    h.load_params(resource('config', 'gurdy_control.yaml'))
    h.load_params(resource('config', 'control', 'policy_controller.yaml'))
    h.set_params('/gurdy/policy_controller/policy', path)
    return h


def run_both(env, tmp_path, ticks, script):
    """(env's observations, actions, positions, fall states), (the controller's observations,
    actions, positions) and the limited commands, for the clock_gait policy."""
    policy = LinearPolicy.clock_gait(env.io, variant=env.variant, env_config=env.config)
    path = save(policy, tmp_path)
    with harness_for(env, path) as h:
        (c,) = h.start('policy_controller')
        h.reset_simulation()          # time 0 in a fresh world, as the env's reset
        commands = replay.limited_commands(c.limits, script, env.config, ticks)
        e_obs, e_act, e_pos, states = replay.run(env, policy, commands)
        obs, act, pos = [], [], []
        every = env.substeps
        for tick in range(c.settle_ticks + ticks):
            c.set_command(*replay.command_at(script, tick * env.dt))
            h.step(1)
            if tick >= c.settle_ticks:
                obs.append(c.observation)
                act.append(c.action)
            h.step(every - 1)
            if tick >= c.settle_ticks:
                pos.append(h.robot.base_pose()[0])
    return (e_obs, e_act, e_pos, states), (np.array(obs), np.array(act), np.array(pos)), commands


def test_the_controller_acts_as_the_env_bit_for_bit(env, tmp_path):
    (e_obs, e_act, e_pos, states), (obs, act, pos), commands = run_both(env, tmp_path, TICKS, SCRIPT)
    assert set(states) == {'upright'}
    assert np.array_equal(obs, e_obs)
    assert np.array_equal(act, e_act)
    assert np.array_equal(pos, e_pos)
    # the command went through the limits into the observation, and the robot moved
    n = env.io.n
    scaled = np.array([[c / k for c, k in zip(cmd, env.io.command_scale)] for cmd in commands],
                      np.float32)
    assert np.array_equal(e_obs[:, 3 * n + 8:3 * n + 10], scaled[:, :2])
    # wz: the command's less the heading hold's correction, at most gain x limit
    hold = env.io.heading_gain * env.io.heading_limit
    assert np.all(np.abs(e_obs[:, 3 * n + 10] - scaled[:, 2]) <= hold + 1e-6)
    assert commands[-1] != commands[0]
    assert np.abs(e_act).max() > 0.3
    assert 0.002 < np.hypot(*(e_pos[-1] - e_pos[0])[:2]) < 0.1


def test_the_yaw_variant_acts_as_the_env_bit_for_bit(yaw_env, tmp_path):
    script = [(0.0, (0.0, 0.04, 0.2))]
    (e_obs, e_act, e_pos, states), (obs, act, pos), commands = run_both(yaw_env, tmp_path, 15, script)
    assert set(states) == {'upright'} and obs.shape == (15, yaw_env.io.obs_size)
    assert np.array_equal(obs, e_obs) and np.array_equal(act, e_act)
    assert np.array_equal(pos, e_pos)
    assert commands[-1][1] > 0


def test_commands_beyond_the_training_ranges_are_clamped(env, tmp_path):
    path = save(LinearPolicy.zeros(env.io, variant='base', env_config=env.config), tmp_path)
    with harness_for(env, path) as h:
        (c,) = h.load('policy_controller')
        assert c.set_command(0.02, -0.01, 0.0) == OK
        assert c.set_command(0.05, 0.0, 0.2) == CLAMPED      # base: trained for 0.03, no turning
        assert c.command_received == (0.03, 0.0, 0.0)


@pytest.mark.parametrize('model', ['base', 'yaw_joints'])
def test_the_shipped_limits_take_every_training_command(env, yaw_env, model):
    """The committed policy under config/control/policy_controller.yaml: every command the env
    trains it on (each direction at the top speed) reaches the policy as sent."""
    e = env if model == 'base' else yaw_env
    path = str(resource('config', 'policy', model + '.npz'))
    spec = LinearPolicy.load(path).env_config['command'][model]
    top = max(spec['speed'])
    with harness_for(e, path) as h:
        (c,) = h.load('policy_controller')
        for direction in spec['directions']:
            command = tuple(top * k for k in direction)
            assert c.set_command(*command) == OK, command
            assert c.command_received == pytest.approx(command), command
        assert c.set_command(1.5 * top, 0.0, 0.0) == CLAMPED
        assert c.command_received == pytest.approx((top, 0.0, 0.0))


def bad_files(env, tmp_path):
    yaw = LinearPolicy.zeros(env.io, variant='yaw_joints', env_config=env.config)
    renamed = LinearPolicy.zeros(env.io, variant='base', env_config=env.config)
    renamed.action_names = renamed.action_names[::-1]
    slow = LinearPolicy.zeros(env.io, variant='base', env_config=dict(env.config, settle_seconds=0.31))
    text = tmp_path / 'text.npz'
    text.write_text('not a policy')
    return {'no such policy file': str(tmp_path / 'missing.npz'),
            'cannot read the policy file': str(text),
            'a policy for the yaw_joints model, this robot is the base model': save(yaw, tmp_path, 'y.npz'),
            "the policy's actions are not this robot's": save(renamed, tmp_path, 'r.npz'),
            'not a whole number of policy periods': save(slow, tmp_path, 's.npz')}


def test_bad_policy_files_give_one_line_errors(env, tmp_path):
    for why, path in bad_files(env, tmp_path).items():
        with harness_for(env, path) as h:
            with pytest.raises(GurdyError) as err:
                h.load('policy_controller')
        text = str(err.value)
        assert why in text and path in text and '\n' not in text, text


def test_the_launch_check(env, tmp_path, capsys):
    good = save(LinearPolicy.zeros(env.io, variant='base', env_config=env.config), tmp_path)
    assert policy_file.main([good, 'false']) == 0
    assert capsys.readouterr().out.strip() == good
    assert policy_file.main([good, 'true']) == 1
    err = capsys.readouterr().err
    assert err.count('\n') == 1 and 'yaw_joints:=false runs it' in err, err
    assert policy_file.main([str(tmp_path / 'none.npz'), 'false']) == 1
    assert 'no such policy file' in capsys.readouterr().err


def test_the_launch_file_stops_at_a_policy_for_the_other_model(env, tmp_path):
    """The check is the launch file's first param: nothing else is read (the policy_sim rostest
    runs a good one)."""
    import roslaunch.config
    import roslaunch.core
    launch = resource('launch', 'gurdy_policy.launch')
    good = save(LinearPolicy.zeros(env.io, variant='base', env_config=env.config), tmp_path)
    with pytest.raises(roslaunch.core.RLException, match='policy_file'):
        roslaunch.config.load_config_default(
            [(launch, ['policy:=' + good, 'yaw_joints:=true'])], None, verbose=False)
