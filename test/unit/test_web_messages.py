"""What the web view streams and accepts (messages.py): visual URDFs, states, events, controls."""
import json
import math
import os

import pytest

from my_gurdy_description.sim.urdf_loader import prepare_for_pybullet
from my_gurdy_description.web import messages
from my_gurdy_description.web.site import Site

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))
URDF = os.path.join(ROOT, 'urdf', 'gurdy.urdf')


def site():
    return Site(os.path.join(ROOT, 'web'), os.path.join(ROOT, 'web', 'dist'),
                os.path.join(ROOT, 'models'))


def test_visual_urdf_of_gurdy_as_the_simulator_holds_it():
    with open(URDF) as f:
        parsed = prepare_for_pybullet(f.read(), model_name='gurdy')     # meshes resolved to paths
    text, hidden = messages.visual_urdf(parsed.xml, site().mesh_url)
    assert hidden == []
    meshes = [line for line in text.splitlines() if '<mesh' in line]
    assert len(meshes) == 7     # head + 3 upper + 3 lower legs
    assert all('filename="/models/gurdy/meshes/gurdy_' in m for m in meshes)
    for tag in ('<collision', '<inertial', '<gazebo', '<transmission'):
        assert tag not in text
    assert text.count('<joint ') == len(parsed.joints) + text.count('type="fixed"')
    assert all(site().resolve(m.split('filename="')[1].split('"')[0]) for m in meshes)


def test_visual_urdf_drops_meshes_it_does_not_serve():
    xml = ('<robot name="r"><link name="a"><visual><geometry><mesh filename="/opt/x/secret.dae"/>'
           '</geometry></visual><visual><geometry><box size="1 1 1"/></geometry></visual>'
           '<collision><geometry><box size="1 1 1"/></geometry></collision></link></robot>')
    text, hidden = messages.visual_urdf(xml, site().mesh_url)
    assert hidden == ['/opt/x/secret.dae']
    assert 'secret' not in text and '<box size="1 1 1"' in text and '<collision' not in text


def test_state_message_encoding():
    state = messages.model_state((1.0, 2.0, 0.1234567891), (0, 0, 0, 1), [0.5, float('nan')])
    assert state == [1.0, 2.0, 0.123457, 0.0, 0.0, 0.0, 1.0, 0.5, None]
    msg = messages.state_message(3, 1.0015, 1700000000.1234567, True, [state])
    assert msg == {'v': 3, 't': 1.0015, 'w': 1700000000.123457, 'paused': True, 'm': [state]}
    event = messages.sse_event('state', msg)
    head, data, end = event.split(b'\n', 2)
    assert head == b'event: state' and end == b'\n'
    assert json.loads(data[len(b'data: '):]) == msg
    assert b' ' not in data[len(b'data: '):]       # compact


def test_infinite_values_never_reach_the_page():
    state = messages.model_state((math.inf, 0, 0), (0, 0, 0, 1), [-math.inf])
    assert state[0] is None and state[-1] is None
    with pytest.raises(ValueError):
        messages.sse_event('state', {'x': float('nan')})


def test_scene_message():
    msg = messages.scene_message(2, [{'name': 'gurdy'}], step_available=False)
    assert msg == {'version': 2, 'step': False, 'models': [{'name': 'gurdy'}]}


@pytest.mark.parametrize('body,expected', [
    (b'{"action": "play"}', ('play', 0)),
    (b'{"action": "pause", "steps": 7}', ('pause', 0)),
    (b'{"action": "reset"}', ('reset', 0)),
    (b'{"action": "step"}', ('step', 1)),
    (b'{"action": "step", "steps": 1000}', ('step', 1000)),
])
def test_controls(body, expected):
    assert tuple(messages.parse_control(body)) == expected


@pytest.mark.parametrize('body,why', [
    (b'', 'not JSON'), (b'\xff', 'not JSON'), (b'[1]', 'JSON object'), (b'"play"', 'JSON object'),
    (b'{}', 'action must be one of play, pause, reset, step'),
    (b'{"action": "delete_model"}', 'action must be'),
    (b'{"action": "step", "steps": 0}', 'steps must be a whole number from 1 to 100000'),
    (b'{"action": "step", "steps": -5}', 'steps must be'),
    (b'{"action": "step", "steps": 1.5}', 'steps must be'),
    (b'{"action": "step", "steps": true}', 'steps must be'),
    (b'{"action": "step", "steps": "10"}', 'steps must be'),
    (b'{"action": "step", "steps": 100001}', 'steps must be'),
])
def test_bad_controls_say_why_in_one_line(body, why):
    with pytest.raises(ValueError) as e:
        messages.parse_control(body)
    assert why in str(e.value) and '\n' not in str(e.value)


def test_visual_urdf_sends_only_what_the_page_draws_and_is_bounded():
    xml = ('<robot name="r" secret="s"><notes>%s</notes><link name="a" x="1"><visual>'
           '<geometry><box size="1 1 1"/></geometry><blob>%s</blob></visual></link>'
           '<joint name="j" type="revolute"><parent link="a"/><child link="b"/><dynamics '
           'damping="1"/><limit lower="-1" upper="1" effort="5"/></joint><link name="b"/></robot>'
           % ('n' * 100000, 'b' * 100000))
    text, hidden = messages.visual_urdf(xml, site().mesh_url)
    assert hidden == [] and len(text) < 1000
    for gone in ('notes', 'blob', 'secret', 'x="1"', 'dynamics', 'effort'):
        assert gone not in text
    assert '<box size="1 1 1"' in text and '<limit lower="-1" upper="1"' in text
    many = '<robot name="m"><link name="a">%s</link></robot>' % (
        '<visual><geometry><box size="1 1 1"/></geometry></visual>' * 30000)
    text, hidden = messages.visual_urdf(many, site().mesh_url)
    assert len(text) <= messages.MAX_URDF and '<visual' not in text and '<link name="a"' in text
    assert len(hidden) == 1 and hidden[0].startswith('(visuals: ')
