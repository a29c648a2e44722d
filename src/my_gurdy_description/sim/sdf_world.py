"""SDF world files (Gazebo's `world_name`), the subset sim/sdf.py reads for models (ROS-free).

`<world>`: `<gravity>`; `<physics>` (max_step_size, real_time_update_rate -> the real-time
factor = rate x step, 0 = as fast as possible; the `<ode>` solver and constraint values, kept as
Gazebo reports them, `iters` used as the solver iterations); `<include>` of model://ground_plane,
model://sun or a model found in GAZEBO_MODEL_PATH / ~/.gazebo/models (`<name>`, `<pose>`,
`<static>` override the model's); `<model>`s; `<light>`s (kept as data). Scene, GUI and other
elements that change nothing simulated are accepted; the rest (actors, world plugins, ...) are
refused with one line (SdfError). `find_world(name)` resolves a world name as gzserver does.
"""
import os
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Tuple

from . import sdf
from .sdf import SdfError, number, numbers, parse_pose, parse_xml

EMPTY_WORLDS = ('', 'empty', 'empty.world', 'worlds/empty.world')
WORLD_IGNORED = {'scene', 'gui', 'audio', 'wind', 'atmosphere', 'spherical_coordinates',
                 'magnetic_field', 'state'}
WORLD_KNOWN = {'gravity', 'physics', 'include', 'model', 'light'}
# Gazebo's ODE defaults (what get_physics_properties reports for the empty world)
ODE_DEFAULTS = {'auto_disable_bodies': False, 'sor_pgs_precon_iters': 0, 'sor_pgs_iters': 50,
                'sor_pgs_w': 1.3, 'sor_pgs_rms_error_tol': 0.0, 'contact_surface_layer': 0.001,
                'contact_max_correcting_vel': 100.0, 'cfm': 0.0, 'erp': 0.2, 'max_contacts': 20}


@dataclass
class Light:
    """A world light as gazebo_msgs' light services see it (no effect on physics)."""
    name: str
    type: str = 'point'
    pose: Tuple = sdf.IDENTITY
    cast_shadows: bool = False
    diffuse: Tuple[float, float, float, float] = (1.0, 1.0, 1.0, 1.0)
    specular: Tuple[float, float, float, float] = (0.1, 0.1, 0.1, 1.0)
    attenuation_constant: float = 1.0
    attenuation_linear: float = 0.0
    attenuation_quadratic: float = 0.0
    attenuation_range: float = 10.0
    direction: Tuple[float, float, float] = (0.0, 0.0, -1.0)


def sun():
    """model://sun: Gazebo's directional sun."""
    return Light('sun', 'directional', ((0.0, 0.0, 10.0), (0.0, 0.0, 0.0, 1.0)), True,
                 (0.8, 0.8, 0.8, 1.0), (0.2, 0.2, 0.2, 1.0), 0.9, 0.01, 0.001, 1000.0,
                 (-0.5, 0.1, -0.9))


@dataclass
class Ground:
    """A ground plane of the world (World.add_ground's arguments)."""
    name: str = 'ground_plane'
    pose: Tuple = sdf.IDENTITY
    normal: Tuple[float, float, float] = (0.0, 0.0, 1.0)
    mu: Optional[float] = 100.0            # model://ground_plane's surface
    mu2: Optional[float] = 50.0


@dataclass
class WorldSpec:
    name: str = 'default'
    gravity: Tuple[float, float, float] = (0.0, 0.0, -9.8)
    time_step: float = 0.001
    real_time_update_rate: float = 1000.0
    physics_type: str = 'ode'
    ode: Dict[str, object] = field(default_factory=lambda: dict(ODE_DEFAULTS))
    grounds: List[Ground] = field(default_factory=list)
    models: List[sdf.SdfModel] = field(default_factory=list)
    lights: List[Light] = field(default_factory=list)
    path: Optional[str] = None

    @property
    def real_time_factor(self):
        return self.real_time_update_rate * self.time_step


def empty_world():
    return WorldSpec(grounds=[Ground()], lights=[sun()])


# ------------------------------------------------------------------------------- resolving
def resource_paths(extra=()):
    paths = [p for p in os.environ.get('GAZEBO_RESOURCE_PATH', '').split(':') if p]
    return paths + list(extra)


def find_world(name, extra_paths=()):
    """Path of world `name`: as given (absolute or relative to the working directory), else
    under GAZEBO_RESOURCE_PATH and extra_paths. SdfError naming where it looked."""
    if os.path.isfile(name):
        return os.path.abspath(name)
    searched = resource_paths(extra_paths)
    for base in searched:
        path = os.path.join(base, name)
        if os.path.isfile(path):
            return path
    raise SdfError("world file '%s' not found (looked in the working directory%s)"
                   % (name, ''.join(', ' + p for p in searched)))


def model_paths():
    paths = [p for p in os.environ.get('GAZEBO_MODEL_PATH', '').split(':') if p]
    return paths + [os.path.join(os.path.expanduser('~'), '.gazebo', 'models')]


def find_model_sdf(uri):
    """The model.sdf file of model://NAME in GAZEBO_MODEL_PATH (model.config's <sdf> entry)."""
    name = uri[len('model://'):].strip('/')
    for base in model_paths():
        folder = os.path.join(base, name)
        config = os.path.join(folder, 'model.config')
        if not os.path.isfile(config):
            continue
        with open(config, encoding='utf-8') as f:
            root = parse_xml(f.read(), 'model.config of %s' % uri)
        entries = [e.text.strip() for e in root.findall('sdf') if e.text and e.text.strip()]
        path = os.path.join(folder, entries[-1] if entries else 'model.sdf')
        if os.path.isfile(path):
            return path
    raise SdfError("model '%s' not found in GAZEBO_MODEL_PATH (%s)"
                   % (uri, ':'.join(model_paths())))


# --------------------------------------------------------------------------------- parsing
def parse_light(element, name=None):
    name = name or element.get('name')
    if not name:
        raise SdfError('<light> has no name')
    what = "light '%s'" % name
    light = Light(name, element.get('type', 'point'), parse_pose(element, what))
    light.cast_shadows = sdf.boolean(element, 'cast_shadows', False, what)
    for tag in ('diffuse', 'specular'):
        text = element.findtext(tag)
        if text is not None:
            setattr(light, tag, numbers(text, 4, '%s <%s>' % (what, tag)))
    att = element.find('attenuation')
    if att is not None:
        light.attenuation_range = number(att, 'range', light.attenuation_range, what)
        light.attenuation_constant = number(att, 'constant', light.attenuation_constant, what)
        light.attenuation_linear = number(att, 'linear', light.attenuation_linear, what)
        light.attenuation_quadratic = number(att, 'quadratic', light.attenuation_quadratic, what)
    text = element.findtext('direction')
    if text is not None:
        light.direction = numbers(text, 3, what + ' <direction>')
    return light


def _physics(element, spec):
    spec.physics_type = element.get('type', 'ode')
    what = '<physics>'
    spec.time_step = number(element, 'max_step_size', spec.time_step, what, positive=True)
    spec.real_time_update_rate = number(element, 'real_time_update_rate',
                                        spec.real_time_update_rate, what)
    if spec.real_time_update_rate < 0:
        raise SdfError('<physics> <real_time_update_rate> must be >= 0')
    ode = element.find('ode')
    if ode is None:
        return
    o = spec.ode
    solver, constraints = ode.find('solver'), ode.find('constraints')
    if solver is not None:
        o['sor_pgs_iters'] = int(number(solver, 'iters', o['sor_pgs_iters'], what, True))
        o['sor_pgs_precon_iters'] = int(number(solver, 'precon_iters',
                                               o['sor_pgs_precon_iters'], what))
        o['sor_pgs_w'] = number(solver, 'sor', o['sor_pgs_w'], what)
    if constraints is not None:
        for key, tag in (('cfm', 'cfm'), ('erp', 'erp'),
                         ('contact_max_correcting_vel', 'contact_max_correcting_vel'),
                         ('contact_surface_layer', 'contact_surface_layer')):
            o[key] = number(constraints, tag, o[key], what)


def resolve_include(element, outer=None):
    """('ground', Ground), ('light', Light) or ('model', SdfModel) for an <include>: its <uri>
    (model://ground_plane, model://sun, or a model in GAZEBO_MODEL_PATH), with its <name>,
    <pose> and <static> replacing the model's, composed inside `outer`."""
    uri = (element.findtext('uri') or '').strip()
    name = (element.findtext('name') or '').strip() or None
    pose = parse_pose(element, "<include> of '%s'" % uri) \
        if element.find('pose') is not None else None
    static = None if element.find('static') is None \
        else sdf.boolean(element, 'static', False, '<include>')
    if uri == 'model://ground_plane':
        return 'ground', Ground(name or 'ground_plane', _outer(outer, pose or sdf.IDENTITY))
    if uri == 'model://sun':
        light = sun()
        light.name = name or light.name
        light.pose = _outer(outer, pose or light.pose)
        return 'light', light
    if uri.startswith('model://'):
        path = find_model_sdf(uri)
        with open(path, encoding='utf-8') as f:
            return model_or_ground(_model_element(f.read(), path), name, pose, static, outer)
    raise SdfError("<include> '%s': only model:// URIs are supported" % uri)


def _outer(outer, pose):
    return pose if outer is None else sdf.compose(outer, pose)


def _model_element(text, where):
    root = parse_xml(text, where)
    models = root.findall('model') if root.tag in ('sdf', 'gazebo') else []
    if len(models) != 1:
        raise SdfError('%s: expected one <model> in <sdf>' % where)
    return models[0]


def model_or_ground(element, name=None, pose=None, static=None, outer=None):
    """('ground', Ground) for a static plane model, else ('model', SdfModel)."""
    model = sdf.parse_model(element, name, pose, static, outer)
    plane = model.plane
    if plane is None:
        return 'model', model
    return 'ground', Ground(model.name, sdf.compose(model.pose, plane.pose),
                            plane.geometry.normal, _or(plane.mu, 1.0), _or(plane.mu2, 1.0))


def _or(value, default):
    """SDF's surface defaults (friction mu = mu2 = 1) where the file gives none."""
    return default if value is None else value


def _add(spec, kind, item):
    {'ground': spec.grounds, 'light': spec.lights, 'model': spec.models}[kind].append(item)


def parse_world(text, where='world') -> WorldSpec:
    root = parse_xml(text, where)
    if root.tag not in ('sdf', 'gazebo'):
        raise SdfError('%s: root element is <%s>, expected <sdf>' % (where, root.tag))
    worlds = root.findall('world')
    if len(worlds) != 1:
        raise SdfError('%s: expected one <world> in <sdf>, found %d' % (where, len(worlds)))
    world = worlds[0]
    spec = WorldSpec(name=world.get('name', 'default'))
    for child in world:
        if not isinstance(child.tag, str) or child.tag in WORLD_IGNORED:
            continue
        if child.tag not in WORLD_KNOWN:
            raise SdfError('%s: <%s> is not supported by this simulator' % (where, child.tag))
    gravity = world.findtext('gravity') or world.findtext('physics/gravity')
    if gravity is not None:
        spec.gravity = numbers(gravity, 3, '%s <gravity>' % where)
    physics = world.findall('physics')
    if physics:
        _physics(physics[0], spec)
    for child in world:
        if child.tag == 'include':
            _add(spec, *resolve_include(child))
        elif child.tag == 'model':
            _add(spec, *model_or_ground(child))
        elif child.tag == 'light':
            spec.lights.append(parse_light(child))
    names = [g.name for g in spec.grounds] + [m.name for m in spec.models]
    duplicates = sorted({n for n in names if names.count(n) > 1})
    if duplicates:
        raise SdfError('%s: model name %s used twice' % (where, duplicates[0]))
    return spec


def load_world(name, extra_paths=()) -> WorldSpec:
    """The WorldSpec of world `name` (the empty world for '', 'empty', worlds/empty.world when
    no such file is found)."""
    try:
        path = find_world(name, extra_paths)
    except SdfError:
        if name in EMPTY_WORLDS:
            return empty_world()
        raise
    try:
        with open(path, encoding='utf-8') as f:
            text = f.read()
    except OSError as exc:
        raise SdfError('cannot read world file %s: %s' % (path, exc.strerror)) from None
    spec = parse_world(text, path)
    spec.path = path
    return spec
