"""The jump sequence core (gait/jump.py, config/gait/jump.yaml) and the jump model's limits."""
import pytest

from my_gurdy_description.errors import GurdyError
from my_gurdy_description.gait.jump import (REST, JumpSequence, load_jump_config,
                                            parse_jump_config)
from my_gurdy_description.gait.config import read_yaml
from my_gurdy_description.gait.jump import JUMP_YAML
from my_gurdy_description.gait.legs import model_legs

LEGS = model_legs(jump=True)


def _data(**changes):
    data = read_yaml(JUMP_YAML)
    data.update(changes)
    return data


def test_shipped_config_phases_in_order():
    c = load_jump_config()
    assert [p.name for p in c.phases] == ['crouch', 'extend', 'tuck', 'land']
    assert len(JumpSequence(c, LEGS).joints()) == 6
    assert c.cycle() == pytest.approx(sum(p.duration for p in c.phases) + c.rest)


def test_phase_at_times_and_repeat():
    c = load_jump_config()
    seq = JumpSequence(c, LEGS)
    assert seq.at(0.0)[:2] == (0, 'crouch')
    push = seq.phase_start('extend')
    assert push == pytest.approx(c.phases[0].duration)
    idx, name, targets = seq.at(push + 1e-6)
    assert (idx, name) == (0, 'extend')
    assert set(targets.values()) == {0.0}            # legs straight: the push-off
    assert seq.at(c.jump_duration() + c.rest / 2)[1] == REST
    assert seq.at(c.jump_duration() + c.rest / 2)[2] == seq.pose(c.phases[-1].upper,
                                                                 c.phases[-1].lower)
    assert seq.at(c.cycle() + push + 1e-6)[:2] == (1, 'extend')
    assert seq.at(3 * c.cycle() + 1e-6)[0] == 3


def test_pose_names_every_hip_and_knee():
    seq = JumpSequence(load_jump_config(), LEGS)
    pose = seq.pose(-1.0, -2.0)
    assert pose['head_upperlegM2_joint'] == -1.0
    assert pose['upperlegM3_lowerlegM3_joint'] == -2.0


@pytest.mark.parametrize('changes, words', [
    (dict(phases=[{'name': 'crouch', 'duration': 1.0, 'upper': 0, 'lower': 0}]), 'two phases'),
    (dict(phases=[{'name': 'rest', 'duration': 1.0, 'upper': 0, 'lower': 0}] * 2), 'reserved'),
    (dict(rest=-1.0), 'rest'),
    (dict(phases=[]), 'phases'),
])
def test_bad_configs(changes, words):
    with pytest.raises(GurdyError, match=words):
        parse_jump_config(_data(**changes), 'jump.yaml')


def test_negative_time_rejected():
    with pytest.raises(GurdyError):
        JumpSequence(load_jump_config(), LEGS).at(-0.1)


def test_jump_model_limits_only_with_the_arg():
    from my_gurdy_description.description.generate import run_xacro
    from my_gurdy_description.description.urdf_model import parse_urdf
    from my_gurdy_description.bench.jump import XACRO
    base, jump = (parse_urdf(run_xacro(XACRO, m)) for m in ({}, {'jump': 'true'}))
    for name in ('head_upperlegM1_joint', 'upperlegM3_lowerlegM3_joint'):
        b, j = base.joints[name].limit, jump.joints[name].limit
        assert (b.effort, b.velocity) == (1.0, 0.005)
        assert (j.effort, j.velocity) == (3.0, 30.0)
        assert (j.lower, j.upper) == (b.lower, b.upper)
