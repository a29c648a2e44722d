"""World files and SDF models in the server: the world named by `~world_name` (gzserver's last
argument) and /gazebo/spawn_sdf_model (gazebo_msgs/SpawnModel), upstream's texts.

spawn_sdf_model takes `<sdf><model>` (sim/sdf.py's subset), `<sdf><world><include>` of a
model:// URI (what `spawn_model -database NAME` sends), `<sdf><light>` (a light named
model_name), or a URDF `<robot>` (handed to spawn_urdf_model, as upstream accepts both).
"""
import rospy
from gazebo_msgs import srv as gsrv

from .. import sim_math
from ..errors import GurdyError
from ..ros_util import check_model_name
from ..sim import sdf, sdf_world
from ..sim.sdf import SdfError
from . import conversions as conv
from . import entities

NOT_SDF = ('GazeboRosApiPlugin SpawnModel Failure: input model_xml not SDF or URDF, or cannot '
           'be converted to Gazebo compatible format.')
EXISTS = 'SpawnModel: Failure - entity already exists.'
NO_FRAME = 'SpawnModel: reference reference_frame not found' + entities.NOT_SCOPED
SPAWNED = 'SpawnModel: Successfully spawned entity'


def world_search_paths():
    """Where relative world names are looked up after GAZEBO_RESOURCE_PATH: the gazebo_ros
    package rospack finds (its worlds/: this workspace's stand-in, or a real gazebo_ros)."""
    import rospkg
    try:
        return [rospkg.RosPack().get_path('gazebo_ros')]
    except rospkg.ResourceNotFound:
        return []


def load_spec(world_name):
    """The WorldSpec of `world_name` (SdfError with one line when it cannot be loaded)."""
    try:
        spec = sdf_world.load_world(str(world_name), world_search_paths())
        for item in spec.grounds + spec.models:   # each becomes a model with a ROS interface
            check_model_name(item.name)
    except (SdfError, GurdyError) as exc:
        raise SdfError('cannot load world %r: %s' % (world_name, exc)) from None
    return spec


def populate(server, spec, lights):
    """Add the world file's ground planes and models (lights go to `lights.add_light`)."""
    world = server.world
    for ground in spec.grounds:
        world.add_ground(ground.name, ground.pose, ground.normal, ground.mu, ground.mu2)
    for model in spec.models:
        spawn_model(server, model)
    for light in spec.lights:
        lights.add_light(light)
    rospy.loginfo('world %s: %d model(s), %d light(s), step %g s, real time factor %g%s',
                  spec.path or 'empty', len(world.models), len(spec.lights), spec.time_step,
                  spec.real_time_factor, '' if spec.physics_type == 'ode' else
                  ' (physics %s requested: pybullet answers as ODE)' % spec.physics_type)


def spawn_model(server, model):
    """Spawn an SdfModel (a URDF made from it) into the world; GurdyError on failure."""
    return server.world.spawn(model.name, model.to_urdf(), pose=model.pose, static=model.static)


class SdfSpawner:
    """/gazebo/spawn_sdf_model."""

    def __init__(self, server, lights):
        self.server, self.lights = server, lights

    def spawn_sdf_model(self, req):
        fail = gsrv.SpawnModelResponse
        server, name = self.server, req.model_name
        outer = conv.pose_from_msg(req.initial_pose)
        if not conv.is_finite(*outer[0], *outer[1]):
            return fail(False, 'SpawnModel: Failure - initial_pose must be finite')
        if req.reference_frame not in entities.WORLD_FRAMES:
            frame = entities.find_frame(server.world, req.reference_frame)
            if frame is None:
                return fail(False, NO_FRAME)
            fpos, fq = frame.state()[:2]
            outer = sim_math.compose_pose(fpos, fq, *outer)
        try:
            root = sdf.parse_xml(req.model_xml)
        except SdfError:
            return fail(False, NOT_SDF)
        if root.tag == 'robot':
            return server.spawn_urdf_model(req)
        if root.tag not in ('sdf', 'gazebo'):
            return fail(False, NOT_SDF)
        children = [c for c in root if isinstance(c.tag, str)]
        if children and children[0].tag == 'light':
            return self._light(children[0], name, outer)
        try:
            check_model_name(name)
        except GurdyError as exc:
            return fail(False, 'SpawnModel: Failure - %s.' % exc)
        if name in server.world.models:
            rospy.logerr('SpawnModel: Failure - model name %s already exist.', name)
            return fail(False, EXISTS)
        try:
            kind, item = self._parse(root, name, outer)
            if kind == 'ground':
                server.world.add_ground(item.name, item.pose, item.normal, item.mu, item.mu2)
            elif kind == 'light':
                self.lights.add_light(item)
            else:
                spawn_model(server, item)
        except GurdyError as exc:
            rospy.logerr('SpawnModel: Failure - %s', exc)
            return fail(False, 'SpawnModel: Failure - %s' % exc)
        rospy.loginfo('Spawned model [%s]', name)
        return fail(True, SPAWNED)

    @staticmethod
    def _parse(root, name, outer):
        models = root.findall('model')
        if len(models) == 1:
            return sdf_world.model_or_ground(models[0], name=name, outer=outer)
        includes = root.findall('world/include')
        if not models and len(includes) == 1:
            include = includes[0]
            kind, item = sdf_world.resolve_include(include, outer)
            item.name = name
            return kind, item
        raise SdfError('expected one <model> (or <world><include>) in <sdf>')

    def _light(self, element, name, outer):
        if name in self.lights.lights:
            return gsrv.SpawnModelResponse(False, EXISTS)
        try:
            light = sdf_world.parse_light(element, name)
        except SdfError as exc:
            return gsrv.SpawnModelResponse(False, 'SpawnModel: Failure - %s' % exc)
        light.pose = sdf.compose(outer, light.pose)
        self.lights.add_light(light)
        return gsrv.SpawnModelResponse(True, SPAWNED)
