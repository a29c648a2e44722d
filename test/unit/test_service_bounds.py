"""Every service value that can break the physics is refused with one line naming the field and
its bound, the world unchanged: joint properties, gravity, time step, wrenches, efforts, PID
gains at load, model names, world-file model names (real pybullet world, no roscore)."""
import math
import re
import types

import pytest
from gazebo_msgs import srv as gsrv

from my_gurdy_description.control.pid import gains_from_params
from my_gurdy_description.errors import GurdyError
from my_gurdy_description.gazebo import bounds, worlds
from my_gurdy_description.gazebo.links import LinkServices
from my_gurdy_description.gazebo.physics import PhysicsServices
from my_gurdy_description.gazebo.properties import PropertyServices
from my_gurdy_description.ros_util import check_model_name
from my_gurdy_description.sim.simulation import Simulation
from my_gurdy_description.sim.world import World

from repo_paths import COURSE_FIXTURE

with open(COURSE_FIXTURE) as f:
    GURDY = f.read()
HIP = 'head_upperlegM1_joint'


@pytest.fixture(scope='module')
def server():
    world = World()
    world.spawn('gurdy', GURDY, pose=((0.0, 0.0, 0.14), (0.0, 0.0, 0.0)))
    yield types.SimpleNamespace(world=world, sim=Simulation(world))
    world.close()


def snapshot(world):
    robot = world.models['gurdy']
    return world.gravity, world.time_step, robot.base_pose(), dict(robot.joint_positions())


@pytest.mark.parametrize('field, value, text', [
    ('damping', 1e300, 'ode_joint_config.damping must be in [0, 100], got 1e+300'),
    ('damping', 200.0, 'ode_joint_config.damping must be in [0, 100], got 200.0'),
    ('fmax', 1e300, 'ode_joint_config.fmax must be in [0, 1e+06], got 1e+300'),
    ('vel', -1e300, 'ode_joint_config.vel must be in [-100, 100], got -1e+300'),
    ('hiStop', 1e300, 'ode_joint_config.hiStop must be in [-1e+06, 1e+06], got 1e+300'),
])
def test_joint_properties_beyond_their_bounds(server, field, value, text):
    req = gsrv.SetJointPropertiesRequest(joint_name=HIP)
    setattr(req.ode_joint_config, field, [value])
    before = snapshot(server.world)
    resp = PropertyServices(server).set_joint_properties(req)
    assert (resp.success, resp.status_message) == (
        False, 'SetJointProperties: %s (nothing set)' % text)
    assert snapshot(server.world) == before


def physics_request(**change):
    req = gsrv.SetPhysicsPropertiesRequest(time_step=0.001, max_update_rate=1000.0)
    req.gravity.z = -9.8
    req.ode_config.sor_pgs_iters = 50
    for name, value in change.items():
        if name.startswith('gravity_'):
            setattr(req.gravity, name[-1], value)
        else:
            setattr(req, name, value)
    return req


@pytest.mark.parametrize('change, text', [
    ({'gravity_z': -1e300}, 'gravity.z must be in [-1000, 1000], got -1e+300'),
    ({'gravity_x': 2000.0}, 'gravity.x must be in [-1000, 1000], got 2000.0'),
    ({'time_step': 1e-9}, 'time_step must be in [0.0002, 0.1], got 1e-09'),
    ({'time_step': 0.5}, 'time_step must be in [0.0002, 0.1], got 0.5'),
])
def test_physics_properties_beyond_their_bounds(server, change, text):
    before = snapshot(server.world)
    resp = PhysicsServices(server, worlds.sdf_world.empty_world().ode, []).set_physics_properties(
        physics_request(**change))
    assert (resp.success, resp.status_message) == (
        False, 'SetPhysicsProperties: %s (nothing set)' % text)
    assert snapshot(server.world) == before


def wrench_request(force=(0, 0, 0), torque=(0, 0, 0), point=(0, 0, 0)):
    req = gsrv.ApplyBodyWrenchRequest(body_name='gurdy::base_link')
    for vec, values in ((req.wrench.force, force), (req.wrench.torque, torque),
                        (req.reference_point, point)):
        vec.x, vec.y, vec.z = values
    req.duration.secs = 1
    return req


@pytest.mark.parametrize('kw, text', [
    ({'force': (0, 0, 1e300)}, '|wrench.force| must be <= 1e+06, got 0 0 1e+300'),
    ({'torque': (1e7, 0, 0)}, '|wrench.torque| must be <= 1e+06, got 1e+07 0 0'),
    # point x force would overflow to inf (and NaN the model): 1e200 m x 1e200 N
    ({'force': (1e5, 0, 0), 'point': (0, 1e200, 0)},
     '|reference_point| must be <= 1000, got 0 1e+200 0'),
])
def test_wrenches_beyond_their_bounds(server, kw, text):
    links = LinkServices(server)
    resp = links.apply_body_wrench(wrench_request(**kw))
    assert (resp.success, resp.status_message) == (
        False, 'ApplyBodyWrench: %s (nothing applied)' % text)
    assert links.jobs.wrenches == []


def test_joint_effort_beyond_its_bound(server):
    links = LinkServices(server)
    req = gsrv.ApplyJointEffortRequest(joint_name=HIP, effort=1e300)
    req.duration.secs = 1
    resp = links.apply_joint_effort(req)
    assert (resp.success, resp.status_message) == (
        False, 'ApplyJointEffort: effort must be in [-1e+06, 1e+06], got 1e+300 (nothing applied)')
    assert links.jobs.efforts == []


def test_values_at_their_bounds_are_taken(server):
    links = LinkServices(server)
    assert links.apply_body_wrench(wrench_request(force=(0, 0, bounds.FORCE_MAX),
                                                  point=(0, 0, bounds.POINT_MAX))).success
    links.jobs.clear_body('gurdy::base_link')
    req = gsrv.SetJointPropertiesRequest(joint_name=HIP)
    req.ode_joint_config.damping = [bounds.JOINT_DAMPING_MAX]
    assert PropertyServices(server).set_joint_properties(req).success


@pytest.mark.parametrize('key, value', [('p', math.nan), ('d', math.inf), ('p', 1e300),
                                        ('i', -1e4), ('i_clamp', 1e300)])
def test_pid_gains_beyond_their_bounds_are_refused_at_load(key, value):
    params = {'p': 3.0, key: value}
    text = r"pid parameter '%s' must be finite and within \[-\d+, \d+\], got %s \(namespace: /c/pid\)"
    with pytest.raises(GurdyError, match=text % (key, re.escape(repr(value)))):
        gains_from_params(params, '/c/pid')
    assert gains_from_params({'p': 100000.0, 'd': -1000.0}, '/c/pid').p == 100000.0


def test_model_names_are_bounded():
    check_model_name('m' * 255)
    with pytest.raises(GurdyError, match='model name is 10000 characters long: at most 255'):
        check_model_name('m' * 10000)


def test_a_world_files_model_name_with_a_space_refuses_the_world(tmp_path):
    path = tmp_path / 'spaced.world'
    path.write_text('<sdf version="1.6"><world name="w"><model name="a b"><static>true</static>'
                    '<link name="l"/></model></world></sdf>')
    with pytest.raises(GurdyError, match=r"cannot load world '.*spaced.world': model name "
                       r"'a b': no whitespace"):
        worlds.load_spec(str(path))
