"""Property services of gazebo_ros over the World: get_model_properties, get_joint_properties,
get_link_properties, set_link_properties, set_joint_properties (upstream's texts).

What the physics uses is reported: every link of the URDF (Gazebo merges links joined by fixed
joints into their parent; pybullet keeps them), the non-fixed joints, the inertial each link was
loaded with (a link without <inertial> has the tiny mass of config/sim.yaml). Collision names
are the URDF's, else `<link>_collision` (then `_1`, `_2` ...), as Gazebo names them.
get_joint_properties reports the joint's real type (upstream always says REVOLUTE).
Settings made here are kept over reset_simulation (which rebuilds the pybullet world).
"""
import math

import pybullet as p
from gazebo_msgs import srv as gsrv

from ..sim import ground
from ..sim.ground import GroundPlane
from ..sim.params import sim_params
from ..errors import GurdyError
from . import bounds
from . import conversions as conv
from . import entities

JOINT_TYPES = {'revolute': gsrv.GetJointPropertiesResponse.REVOLUTE,
               'continuous': gsrv.GetJointPropertiesResponse.CONTINUOUS,
               'prismatic': gsrv.GetJointPropertiesResponse.PRISMATIC}
INERTIA = ('ixx', 'ixy', 'ixz', 'iyy', 'iyz', 'izz')


def _zero_inertial():
    return dict(mass=0.0, xyz=(0.0, 0.0, 0.0), **{k: 0.0 for k in INERTIA})


def link_table(model):
    """{link: (collision names, inertial dict)} of a model as it was loaded: the URDF's records
    (description/urdf_model.py), a link the loader gave the tiny mass with that mass."""
    if isinstance(model, GroundPlane):
        return {ground.LINK: ([ground.COLLISION], _zero_inertial())}
    tiny = sim_params()['massless_link']
    out = {}
    for link in model.parsed.model.links.values():
        name = link.name
        collisions = [c.name or ('%s_collision' % name + ('_%d' % k if k else ''))
                      for k, c in enumerate(link.collisions)]
        inertial = _zero_inertial()
        if name in model.parsed.massless_links:      # sim/urdf_loader.py's tiny inertial
            inertial['mass'] = float(tiny['mass'])
            inertial.update(ixx=float(tiny['inertia']), iyy=float(tiny['inertia']),
                            izz=float(tiny['inertia']))
        elif link.inertial is not None:
            inertial['mass'] = link.inertial.mass
            inertial['xyz'] = tuple(link.inertial.origin.xyz)
            inertial.update(zip(INERTIA, link.inertial.inertia))
        out[name] = (collisions, inertial)
    return out


JOINT_BOUNDS = {'damping': (bounds.JOINT_DAMPING_MAX, 0.0), 'fmax': (bounds.JOINT_FMAX_MAX, 0.0),
                'vel': (bounds.JOINT_VEL_MAX, None), 'hiStop': (bounds.JOINT_STOP_MAX, None),
                'loStop': (bounds.JOINT_STOP_MAX, None)}


def _check_joint_fields(fields):
    """GurdyError for the first axis-0 value of set_joint_properties outside its bound."""
    for name, items in fields.items():
        if items:
            bounds.check('ode_joint_config.%s' % name, items[0], *JOINT_BOUNDS[name])


class PropertyServices:
    def __init__(self, server):
        self.world = server.world
        self.link_settings = {}       # (model, link) -> (mass, ixx, iyy, izz)
        self.joint_settings = {}      # (model, joint) -> {field: value of axis 0}
        self._tables = {}             # model name -> link_table(model)
        self.world.subscribe(self._on_world_event)

    def _links(self, model):
        if model.name not in self._tables:
            self._tables[model.name] = link_table(model)
        return self._tables[model.name]

    def _on_world_event(self, event, model):
        if event == 'reset_simulation':
            for (name, link), values in self.link_settings.items():
                if name in self.world.models:
                    self._apply_link(self.world.models[name], link, values)
            for (name, joint), values in self.joint_settings.items():
                if name in self.world.models:
                    self._apply_joint(self.world.models[name], joint, values)
        elif event == 'delete':
            self._tables.pop(model.name, None)
            for table in (self.link_settings, self.joint_settings):
                for key in [k for k in table if k[0] == model.name]:
                    del table[key]

    # ------------------------------------------------------------------------------ model
    def get_model_properties(self, req):
        resp = gsrv.GetModelPropertiesResponse()
        model = entities.find_model(self.world, req.model_name)
        if model is None:
            resp.status_message = 'GetModelProperties: model does not exist'
            return resp
        links = self._links(model)
        resp.body_names = list(model.link_index)
        resp.geom_names = [g for link in model.link_index for g in links.get(link, ([], {}))[0]]
        resp.joint_names = list(model.joint_index)
        resp.is_static = model.static
        resp.success, resp.status_message = True, 'GetModelProperties: got properties'
        return resp

    # ------------------------------------------------------------------------------ joint
    def get_joint_properties(self, req):
        resp = gsrv.GetJointPropertiesResponse()
        joint = entities.find_joint(self.world, req.joint_name)
        if joint is None:
            resp.status_message = 'GetJointProperties: joint not found'
            return resp
        model = joint.model
        data = model.joints.get(joint.name)
        resp.type = JOINT_TYPES.get(data.type if data else 'revolute', resp.REVOLUTE)
        position, velocity = p.getJointState(model.body_id, model.joint_index[joint.name],
                                             physicsClientId=model.client)[:2]
        resp.position, resp.rate = [position], [velocity]
        resp.success, resp.status_message = True, 'GetJointProperties: got properties'
        return resp

    def set_joint_properties(self, req):
        fail = gsrv.SetJointPropertiesResponse
        joint = entities.find_joint(self.world, req.joint_name)
        if joint is None:
            return fail(False, 'SetJointProperties: joint not found')
        c = req.ode_joint_config
        fields = {'damping': c.damping, 'hiStop': c.hiStop, 'loStop': c.loStop, 'fmax': c.fmax,
                  'vel': c.vel}
        for name, values in list(fields.items()) + [('erp', c.erp), ('cfm', c.cfm)]:
            if not conv.is_finite(*values):
                return fail(False, 'SetJointProperties: %s must be finite' % name)
        try:
            _check_joint_fields(fields)
        except GurdyError as e:
            return fail(False, 'SetJointProperties: %s (nothing set)' % e)
        key = (joint.model.name, joint.name)
        values = dict(self.joint_settings.get(key, {}))
        for name, items in fields.items():
            if items:                     # element 0 = axis 0; other axes have no joint here
                values[name] = float(items[0])
        lo, hi = values.get('loStop'), values.get('hiStop')
        if lo is not None and hi is not None and lo > hi:
            return fail(False, 'SetJointProperties: loStop %g is above hiStop %g' % (lo, hi))
        self.joint_settings[key] = values
        self._apply_joint(joint.model, joint.name, values)
        return fail(True, 'SetJointProperties: properties set')

    @staticmethod
    def _apply_joint(model, joint, values):
        index, cid = model.joint_index[joint], model.client
        kwargs = {}
        if 'damping' in values:     # implicit or explicit, as the joint has it (joint_dynamics)
            model.set_joint_damping(joint, values['damping'])
        if 'loStop' in values or 'hiStop' in values:
            data = model.joints.get(joint)
            kwargs['jointLowerLimit'] = values.get('loStop', data.lower if data else -math.inf)
            kwargs['jointUpperLimit'] = values.get('hiStop', data.upper if data else math.inf)
        if kwargs:
            p.changeDynamics(model.body_id, index, physicsClientId=cid, **kwargs)
        if 'fmax' in values or 'vel' in values:       # ODE's joint motor: target vel, force fmax
            p.setJointMotorControl2(model.body_id, index, p.VELOCITY_CONTROL,
                                    targetVelocity=values.get('vel', 0.0),
                                    force=values.get('fmax', 0.0), physicsClientId=cid)

    # ------------------------------------------------------------------------------- link
    def get_link_properties(self, req):
        resp = gsrv.GetLinkPropertiesResponse()
        link = entities.find_link(self.world, req.link_name)
        if link is None:
            resp.status_message = 'GetLinkProperties: link not found' + entities.NOT_SCOPED
            return resp
        inertial = self._links(link.model).get(link.name, ([], {}))[1]
        override = self.link_settings.get((link.model.name, link.name))
        resp.gravity_mode = True
        resp.mass = inertial.get('mass', 0.0)
        for k in INERTIA:
            setattr(resp, k, inertial.get(k, 0.0))
        if override is not None:
            resp.mass, resp.ixx, resp.iyy, resp.izz = override
        conv.pose_to_msg(inertial.get('xyz', (0.0, 0.0, 0.0)), (0.0, 0.0, 0.0, 1.0), resp.com)
        resp.success, resp.status_message = True, 'GetLinkProperties: got properties'
        return resp

    def set_link_properties(self, req):
        fail = gsrv.SetLinkPropertiesResponse
        link = entities.find_link(self.world, req.link_name)
        if link is None:
            return fail(False, 'SetLinkProperties: link not found' + entities.NOT_SCOPED)
        values = [req.mass] + [getattr(req, k) for k in INERTIA]
        com = req.com.position
        if not conv.is_finite(*values, com.x, com.y, com.z):
            return fail(False, 'SetLinkProperties: mass, inertia and com must be finite')
        if link.model.static:
            return fail(False, 'SetLinkProperties: link %s is static' % link.scoped)
        if req.mass <= 0 or min(req.ixx, req.iyy, req.izz) <= 0:
            return fail(False, 'SetLinkProperties: mass and ixx, iyy, izz must be > 0')
        if any(abs(getattr(req, k)) > 1e-12 for k in ('ixy', 'ixz', 'iyz')):
            return fail(False, 'SetLinkProperties: products of inertia (ixy, ixz, iyz) are not '
                        'supported: pybullet keeps principal moments')
        inertial = self._links(link.model).get(link.name, ([], {}))[1]
        if max(abs(a - b) for a, b in zip((com.x, com.y, com.z), inertial['xyz'])) > 1e-9:
            return fail(False, 'SetLinkProperties: moving the centre of mass is not supported '
                        '(com.position must stay %r)' % (inertial['xyz'],))
        if not req.gravity_mode:
            return fail(False, 'SetLinkProperties: gravity_mode false is not supported')
        settings = (req.mass, req.ixx, req.iyy, req.izz)
        self.link_settings[(link.model.name, link.name)] = settings
        self._apply_link(link.model, link.name, settings)
        return fail(True, 'SetLinkProperties: properties set')

    @staticmethod
    def _apply_link(model, link, settings):
        mass, ixx, iyy, izz = settings
        p.changeDynamics(model.body_id, model.link_index[link], mass=mass,
                         localInertiaDiagonal=[ixx, iyy, izz], physicsClientId=model.client)
