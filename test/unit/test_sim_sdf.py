"""SDF models and world files: what loads (and simulates as it says), what is refused and how."""
import math
import os

import pytest

from my_gurdy_description.sim import sdf, sdf_world
from my_gurdy_description.sim.sdf import SdfError
from my_gurdy_description.sim.simulation import Simulation
from my_gurdy_description.sim.world import World

from repo_paths import FIXTURES, ROOT

WORLDS = os.path.join(FIXTURES, 'worlds')
COMPAT = os.path.join(ROOT, 'compat', 'gazebo_ros')


def fixture(name):
    with open(os.path.join(WORLDS, name)) as f:
        return f.read()


def model_sdf(link_body, model_extra=''):
    return ('<sdf version="1.6"><model name="m">%s<link name="link">%s</link></model></sdf>'
            % (model_extra, link_body))


BOX = '<collision name="c"><geometry><box><size>0.1 0.1 0.1</size></box></geometry></collision>'


@pytest.fixture
def world():
    w = World()
    yield w
    w.close()


def spawn(world, model):
    return world.spawn(model.name, model.to_urdf(), pose=model.pose, static=model.static)


def test_box_model_to_urdf_keeps_pose_mass_inertia_friction():
    m = sdf.model_from_text(fixture('box.sdf'), name='b', outer=((1.0, 2.0, 0.0),
                                                                 (0.0, 0.0, 0.0, 1.0)))
    assert (m.name, m.static, m.link) == ('b', False, 'link')
    assert m.pose[0] == pytest.approx((1.0, 2.0, 0.05))        # file pose inside the outer one
    assert m.inertial.mass == 1.0 and m.inertial.inertia[0] == pytest.approx(0.001667)
    assert (m.collisions[0].mu, m.collisions[0].mu2) == (0.6, 0.6)
    assert m.visuals[0].rgba == (0.0, 0.0, 1.0, 1.0)           # Gazebo/Blue
    urdf = m.to_urdf()
    assert '<box size="0.1 0.1 0.1"/>' in urdf and '<mu1>0.6</mu1>' in urdf


def test_dynamic_box_falls_and_rests_static_box_stays(world):
    box = sdf.model_from_text(fixture('box.sdf'), name='box', outer=((0.0, 0.0, 0.5),
                                                                      (0.0, 0.0, 0.0, 1.0)))
    wall = sdf.model_from_text(fixture('box.sdf'), name='wall', outer=((1.0, 0.0, 0.5),
                                                                        (0.0, 0.0, 0.0, 1.0)))
    wall.static = True
    b, w = spawn(world, box), spawn(world, wall)
    assert b.total_mass == pytest.approx(1.0)
    Simulation(world).run(1.5)
    assert b.base_pose()[0][2] == pytest.approx(0.05, abs=0.003)   # resting on the ground
    assert w.base_pose()[0] == pytest.approx((1.0, 0.0, 0.55), abs=1e-9)
    assert list(world.models) == ['ground_plane', 'box', 'wall']


def test_friction_decides_whether_a_pushed_box_slides(world):
    """A horizontal push of 0.5 g: mu 0.3 slides, mu 0.8 holds (ODE's min(mu) with the ground)."""
    from my_gurdy_description.gazebo.forces import ForceJobs, WrenchJob
    sim = Simulation(world)
    moved = {}
    for mu in (0.3, 0.8):
        text = fixture('box.sdf').replace('<mu>0.6</mu><mu2>0.6</mu2>',
                                          '<mu>%g</mu><mu2>%g</mu2>' % (mu, mu))
        name = 'box%d' % int(mu * 10)
        m = spawn(world, sdf.model_from_text(text, name=name, outer=((0, 3 * mu, 0),
                                                                     (0, 0, 0, 1))))
        jobs = ForceJobs()
        jobs.add(WrenchJob(m, 'link', (0.5 * 9.8, 0.0, 0.0), (0.0, 0.0, 0.0), 0, -1))
        sim.add_control(m, lambda t, dt, m=m, j=jobs: j.step(m, world.time_ns + 1000000),
                        world.time_step)
        moved[mu] = m
    sim.run(0.5)
    x = {mu: m.base_pose()[0][0] for mu, m in moved.items()}     # spawned at x = 0
    assert x[0.3] > 0.1 and abs(x[0.8]) < 0.002


@pytest.mark.parametrize('text, message', [
    (model_sdf('<collision name="c"><geometry><mesh><uri>a.dae</uri></mesh></geometry>'
               '</collision>'), "collision 'c': <mesh> geometry is not supported"),
    ('<sdf><model name="m"><link name="a"/><link name="b"/></model></sdf>',
     'has 2 links: only single-link models are supported'),
    (model_sdf(BOX, '<plugin name="p" filename="libx.so"/>'), '<plugin> is not supported'),
    (model_sdf(BOX, '<joint name="j" type="fixed"/>'), '<joint> is not supported'),
    (model_sdf(BOX + '<sensor name="s" type="camera"/>'), '<sensor> is not supported'),
    (model_sdf('<inertial><mass>-1</mass></inertial>' + BOX), '<mass> must be > 0'),
    (model_sdf('<inertial><mass>nan</mass></inertial>' + BOX), 'is not 1 finite numbers'),
    (model_sdf('<pose>1 2 3</pose>' + BOX), "<pose>: '1 2 3' is not 6 finite numbers"),
    (model_sdf('<collision name="c"><geometry><plane/></geometry></collision>'),
     'a plane must be the only collision of a static model'),
    (model_sdf('<gravity>false</gravity>' + BOX), '<gravity>false is not supported'),
    (model_sdf(BOX, '<pose relative_to="other">0 0 0 0 0 0</pose>'), 'relative_to'),
    ('<sdf><model name="m"><link name="l">', 'unparsable SDF'),
    ('<robot name="r"/>', 'root element is <robot>, expected <sdf>'),
])
def test_bad_models_are_refused_with_one_line(text, message):
    with pytest.raises(SdfError, match=message) as info:
        sdf.model_from_text(text)
    assert '\n' not in str(info.value)


def test_the_empty_world_is_ground_plane_and_sun():
    for name in ('worlds/empty.world', 'empty'):
        spec = sdf_world.load_world(name, [COMPAT])
        assert [g.name for g in spec.grounds] == ['ground_plane']
        assert [l.name for l in spec.lights] == ['sun'] and spec.models == []
        assert (spec.time_step, spec.real_time_factor, spec.gravity) == (0.001, 1.0,
                                                                         (0.0, 0.0, -9.8))


def test_a_world_file_gives_physics_ground_models_lights():
    spec = sdf_world.load_world(os.path.join(WORLDS, 'objects.world'))
    assert spec.gravity == (0.0, 0.0, -9.0)
    assert (spec.time_step, spec.real_time_factor) == (0.002, 0.0)
    assert spec.ode['sor_pgs_iters'] == 40 and spec.ode['sor_pgs_w'] == 1.3
    assert [(g.name, g.mu, g.mu2) for g in spec.grounds] == [('ground_plane', 0.8, 0.8)]
    assert [m.name for m in spec.models] == ['wall', 'box', 'cylinder', 'ball']
    assert [m.static for m in spec.models] == [True, False, False, False]
    lamp = spec.lights[0]
    assert (lamp.name, lamp.attenuation_constant, lamp.pose[0]) == ('lamp', 0.5, (0, 0, 3))


def test_world_file_models_simulate_in_the_world():
    spec = sdf_world.load_world(os.path.join(WORLDS, 'objects.world'))
    w = World(time_step=spec.time_step, gravity=spec.gravity, ground=False)
    try:
        for g in spec.grounds:
            w.add_ground(g.name, g.pose, g.normal, g.mu, g.mu2)
        models = {m.name: spawn(w, m) for m in spec.models}
        Simulation(w).run(1.0)
        assert models['ball'].base_pose()[0][2] == pytest.approx(0.05, abs=0.003)
        assert models['box'].base_pose()[0][2] == pytest.approx(0.1, abs=0.003)
        assert models['wall'].base_pose()[0] == pytest.approx((2.0, 0.0, 0.5))
        assert w.params['ground']['mu'] == 0.8
    finally:
        w.close()


def test_include_of_a_model_from_gazebo_model_path(tmp_path, monkeypatch):
    folder = tmp_path / 'crate'
    folder.mkdir()
    (folder / 'model.config').write_text('<model><name>crate</name><sdf version="1.6">'
                                         'crate.sdf</sdf></model>')
    (folder / 'crate.sdf').write_text(fixture('box.sdf'))
    monkeypatch.setenv('GAZEBO_MODEL_PATH', str(tmp_path))
    world = tmp_path / 'w.world'
    world.write_text('<sdf version="1.6"><world name="w"><include><uri>model://crate</uri>'
                     '<name>c1</name><pose>1 0 0.2 0 0 0</pose></include></world></sdf>')
    spec = sdf_world.load_world(str(world))
    assert [m.name for m in spec.models] == ['c1'] and spec.grounds == []
    assert spec.models[0].pose[0] == (1.0, 0.0, 0.2)        # the include's pose replaces the file's


@pytest.mark.parametrize('name, message', [
    ('bad_actor.world', '<actor> is not supported by this simulator'),
    ('bad_unclosed.world', 'unparsable'),
])
def test_bad_worlds_are_refused_with_one_line(name, message):
    with pytest.raises(SdfError, match=message) as info:
        sdf_world.load_world(os.path.join(WORLDS, name))
    assert '\n' not in str(info.value)


def test_a_missing_world_says_where_it_looked(monkeypatch):
    monkeypatch.setenv('GAZEBO_RESOURCE_PATH', '/nowhere')
    with pytest.raises(SdfError, match="world file 'worlds/mud.world' not found .*/nowhere"):
        sdf_world.load_world('worlds/mud.world', [COMPAT])
    with pytest.raises(SdfError, match="model 'model://nope' not found"):
        sdf_world.parse_world('<sdf><world><include><uri>model://nope</uri></include></world>'
                              '</sdf>')


def test_an_inline_ground_without_friction_gets_sdf_defaults():
    spec = sdf_world.parse_world(
        '<sdf><world name="w"><model name="floor"><static>1</static><link name="l">'
        '<collision name="c"><geometry><plane><normal>0 0 1</normal></plane></geometry>'
        '</collision></link></model></world></sdf>')
    assert [(g.name, g.mu, g.mu2) for g in spec.grounds] == [('floor', 1.0, 1.0)]
    assert math.isclose(spec.real_time_factor, 1.0)
