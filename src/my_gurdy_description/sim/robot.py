"""One model in the pybullet world: its joints (a RobotHW for the controllers), its ground-truth
base state (as gazebo_msgs ModelState) and its `<gazebo reference>` surfaces.

Frames: every pose and twist here is the *link frame* of the URDF (base_link for the model), in
the world frame, as Gazebo reports it. pybullet's base frame is the root link's inertial frame;
`Robot` converts (and for a root link whose inertial origin is the identity, as the massless
base_link gets from the loader, the two coincide and no conversion runs).

Actuation: sim/pybullet_hw.py (gazebo_ros_control's DefaultRobotHWSim limits).
Joint damping, springs and Coulomb friction as ODE applies them: sim/joint_dynamics.py.
"""
import logging
import math

import pybullet as p

from .. import sim_math
from ..errors import GurdyError
from .joint_dynamics import JointDynamics
from .pybullet_hw import PybulletHW
from .urdf_loader import check_total_mass, written

LOG = logging.getLogger(__name__)
IDENTITY_Q = (0.0, 0.0, 0.0, 1.0)
# A set joint position may lie this share of the joint's range (at least 1 rad or m: so 1e-9 of
# it) outside the limits: float noise of a position read back from joint_states.
LIMIT_TOLERANCE = 1e-9
ZERO3 = (0.0, 0.0, 0.0)


def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _add(a, b):
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


def _sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def normalize_pose(pose):
    """(xyz, rpy or quaternion xyzw) -> (xyz tuple, unit quaternion tuple)."""
    if pose is None:
        return ZERO3, IDENTITY_Q
    try:
        xyz, rot = pose
        xyz = tuple(float(v) for v in xyz)
        rot = tuple(float(v) for v in rot)
    except (TypeError, ValueError):
        raise GurdyError('pose must be (xyz, rpy) or (xyz, quaternion xyzw), got %r'
                         % (pose,)) from None
    if len(xyz) != 3 or len(rot) not in (3, 4):
        raise GurdyError('pose must be (xyz, rpy) or (xyz, quaternion xyzw), got %r' % (pose,))
    if not all(math.isfinite(v) for v in xyz + rot):
        raise GurdyError('pose must be finite, got %r' % (pose,))
    if len(rot) == 3:
        return xyz, sim_math.quaternion_from_rpy(*rot)
    n = math.sqrt(sum(v * v for v in rot))
    if n < 1e-9:
        raise GurdyError('pose quaternion has zero length: %r' % (rot,))
    return xyz, tuple(v / n for v in rot)


def check_pose(pose, params):
    """normalize_pose, then GurdyError for a coordinate beyond limits.max_position."""
    xyz, q = normalize_pose(pose)
    bound = params['limits']['max_position']
    for axis, v in zip('xyz', xyz):
        if abs(v) > bound:
            raise GurdyError("position %s = %g m is beyond the simulator's bound +-%g m"
                             % (axis, v, bound))
    return xyz, q


def check_twist(linear, angular, params):
    """(linear, angular) as float tuples; GurdyError unless finite and every component within
    limits.max_joint_velocity (pybullet clamps each velocity coordinate of a body there, the
    floating base's included: a faster speed would silently not be the one set)."""
    try:
        lin, ang = tuple(map(float, linear)), tuple(map(float, angular))
    except (TypeError, ValueError):
        raise GurdyError('twist must be numbers, got %r %r' % (linear, angular)) from None
    if len(lin) != 3 or len(ang) != 3:
        raise GurdyError('twist must have 3 + 3 components, got %r %r' % (linear, angular))
    if not all(math.isfinite(v) for v in lin + ang):
        raise GurdyError('twist must be finite, got %r %r' % (linear, angular))
    bound = params['limits']['max_joint_velocity']
    for what, unit, vec in (('linear', 'm/s', lin), ('angular', 'rad/s', ang)):
        for axis, v in zip('xyz', vec):
            if abs(v) > bound:
                raise GurdyError("%s velocity %s = %g %s is beyond the simulator's bound +-%g %s"
                                 % (what, axis, v, unit, bound, unit))
    return lin, ang


class Robot:
    """A model spawned in a `World` (see the module docstring for frames and actuation).

    Attributes: name, namespace (gazebo_ros_control robotNamespace), parsed (ParsedUrdf),
    gazebo (GazeboTags), joints (name -> JointData, URDF order), hw (PybulletHW), body_id,
    client, link_index (link name -> pybullet index, -1 = root), spawn_pose, spawn_joints,
    warnings, static (the root link fixed in the world, as an SDF <static> model).
    """

    dynamics = None          # JointDynamics, made by the first load

    def __init__(self, world, name, parsed, spawn_pose, spawn_joints, namespace=None,
                 static=False):
        self.world = world
        self.static = bool(static)
        self.client = world.client
        self.name = name
        self.parsed = parsed
        self.gazebo = parsed.gazebo
        # the controller manager's namespace: gazebo_ros_control's (its own <robotNamespace>,
        # else the spawn's, else the model name), or the spawn's for a robot without one
        if parsed.gazebo.control is not None:
            self.namespace = parsed.gazebo.control.robot_namespace
        else:
            self.namespace = namespace or name
        self.spawn_pose = check_pose(spawn_pose, world.params)
        self.warnings = list(parsed.warnings)
        self.body_id = None
        self.load()
        try:
            known = set(self.joint_index)
            unknown = [j for j in spawn_joints if j not in known]
            if unknown:
                raise GurdyError("model '%s' has no joint %s"
                                 % (name, ', '.join(map(repr, unknown))))
            self.spawn_joints = {j: self.check_joint_position(j, v)
                                 for j, v in spawn_joints.items()}
        except GurdyError:
            self.remove()
            raise
        self.hw = PybulletHW(self, [j for j in parsed.joints], world.time_step)
        self.joints = self.hw.joints
        self.reset_to_spawn()

    # ---------------------------------------------------------------------------- loading
    def load(self):
        """Load the URDF into the world's client (again after a world rebuild)."""
        params = self.world.params
        flags = p.URDF_USE_INERTIA_FROM_FILE
        self_collide = {l for l, t in self.gazebo.links.items() if t.self_collide}
        if self_collide:
            flags |= p.URDF_USE_SELF_COLLISION | p.URDF_USE_SELF_COLLISION_EXCLUDE_PARENT
        with written(self.parsed) as path:
            try:
                body = p.loadURDF(path, self.spawn_pose[0], self.spawn_pose[1], flags=flags,
                                  useFixedBase=self.static, physicsClientId=self.client)
            except p.error as e:
                raise GurdyError("model '%s': pybullet cannot load the URDF: %s"
                                 % (self.name, e)) from None
        self.body_id = body
        cid = self.client
        self.link_index = {p.getBodyInfo(body, physicsClientId=cid)[0].decode(): -1}
        self.joint_index = {}
        moving = []
        for i in range(p.getNumJoints(body, physicsClientId=cid)):
            info = p.getJointInfo(body, i, physicsClientId=cid)
            self.link_index[info[12].decode()] = i
            if info[2] != p.JOINT_FIXED:
                self.joint_index[info[1].decode()] = i
                moving.append(info[1].decode())
        self.moving_joints = moving
        info = p.getDynamicsInfo(body, -1, physicsClientId=cid)
        self._inertial_pos, self._inertial_q = tuple(info[3]), tuple(info[4])
        self._inertial_identity = (max(abs(v) for v in self._inertial_pos) < 1e-12
                                   and abs(abs(self._inertial_q[3]) - 1.0) < 1e-12)
        self._configure_joints()
        self._configure_surfaces(params)
        self._configure_self_collision(self_collide)
        if not self.static:          # pybullet reports a fixed base as massless
            check_total_mass(self.parsed, self.total_mass)     # tiny masses included: < 0.1 %
        if hasattr(self, 'hw'):
            self.hw.bind()

    def _configure_joints(self):
        """Joint damping, springs and friction (sim/joint_dynamics.py), after every load."""
        if getattr(self, 'dynamics', None) is None:
            self.dynamics = JointDynamics(self)
        self.dynamics.configure()

    def set_joint_damping(self, joint, damping):
        """A joint's viscous damping from now on (gazebo set_joint_properties), implicit where
        the joint has <implicitSpringDamper>, explicit otherwise (as ODE)."""
        if joint not in self.joint_index:
            raise GurdyError("model '%s' has no joint '%s'" % (self.name, joint))
        self.dynamics.set_damping(joint, damping)

    def _configure_surfaces(self, params):
        """Per link: friction (ODE's min() under pybullet's product), kp/kd, restitution; no
        pybullet-only velocity damping; the joint speed cap lifted."""
        cid, body = self.client, self.body_id
        ground, defaults = params['ground'], params['link_defaults']
        cap = params['limits']['friction_cap']
        for link, index in self.link_index.items():
            tags = self.gazebo.link(link)
            mu1 = defaults['mu1'] if tags.mu1 is None else tags.mu1
            mu2 = defaults['mu2'] if tags.mu2 is None else tags.mu2
            mu1c, mu2c = min(mu1, ground['mu']), min(mu2, ground['mu2'])
            mu = min(mu1c, mu2c)
            if mu1c != mu2c:
                self._warn("model '%s' link '%s': mu1 %g / mu2 %g against the ground: pybullet "
                           "friction is isotropic, %g is used" % (self.name, link, mu1c, mu2c,
                                                                 mu))
            if mu > cap:
                self._warn("model '%s' link '%s': friction %g capped at pybullet's %g"
                           % (self.name, link, mu, cap))
                mu = cap
            kwargs = dict(lateralFriction=mu, restitution=defaults['restitution'])
            if tags.kp is not None or tags.kd is not None:
                kwargs['contactStiffness'] = defaults['kp'] if tags.kp is None else tags.kp
                kwargs['contactDamping'] = defaults['kd'] if tags.kd is None else tags.kd
            elif defaults.get('apply_kp_kd'):
                kwargs['contactStiffness'] = defaults['kp']
                kwargs['contactDamping'] = defaults['kd']
            if params['contact'].get('friction_anchor'):
                kwargs['frictionAnchor'] = 1
            if tags.gravity is False:
                self._warn("model '%s' link '%s': <gravity>false is not supported by pybullet "
                           "(ignored)" % (self.name, link))
            p.changeDynamics(body, index, physicsClientId=cid, **kwargs)
        # Body-wide settings: pybullet rejects the whole changeDynamics call (silently) when
        # these come with a link index other than -1.
        p.changeDynamics(body, -1, linearDamping=0.0, angularDamping=0.0,
                         maxJointVelocity=params['limits']['max_joint_velocity'],
                         physicsClientId=cid)

    def _configure_self_collision(self, self_collide):
        """Gazebo's <selfCollide>: only pairs of links that both have it collide."""
        if not self_collide:
            return
        cid, body = self.client, self.body_id
        links = list(self.link_index.items())
        for a in range(len(links)):
            for b in range(a + 1, len(links)):
                both = links[a][0] in self_collide and links[b][0] in self_collide
                if not both:
                    p.setCollisionFilterPair(body, body, links[a][1], links[b][1], 0,
                                             physicsClientId=cid)

    def _warn(self, message):
        if message not in self.warnings:
            self.warnings.append(message)
            LOG.warning(message)

    def remove(self):
        """Remove the body from the physics (World.delete calls this)."""
        if self.body_id is not None:
            p.removeBody(self.body_id, physicsClientId=self.client)
            self.body_id = None

    # ------------------------------------------------------------------------------ queries
    @property
    def total_mass(self):
        """Mass of the loaded body (kg), tiny masses of inertial-less links included."""
        cid, body = self.client, self.body_id
        return sum(p.getDynamicsInfo(body, i, physicsClientId=cid)[0]
                   for i in self.link_index.values())

    def _inertial_offset(self, q_link):
        """World vector from the root link frame origin to its centre of mass."""
        return sim_math.rotate(q_link, self._inertial_pos)

    def base_pose(self):
        """(position, quaternion xyzw) of the root link frame in the world."""
        pos, q = p.getBasePositionAndOrientation(self.body_id, physicsClientId=self.client)
        if self._inertial_identity:
            return tuple(pos), tuple(q)
        q_link = sim_math.quaternion_multiply(q, sim_math.quaternion_conjugate(self._inertial_q))
        return _sub(pos, self._inertial_offset(q_link)), q_link

    def base_twist(self):
        """(linear, angular) velocity of the root link frame origin, world frame."""
        lin, ang = p.getBaseVelocity(self.body_id, physicsClientId=self.client)
        if self._inertial_identity:
            return tuple(lin), tuple(ang)
        _, q_link = self.base_pose()
        return _sub(lin, _cross(ang, self._inertial_offset(q_link))), tuple(ang)

    def set_base_pose(self, position, orientation):
        """Teleport the root link frame (orientation: quaternion xyzw or rpy); GurdyError (and
        nothing changed) beyond the bounds of check_pose."""
        self._apply_pose(*check_pose((position, orientation), self.world.params))
        self.world.state_set(self)

    def _apply_pose(self, pos, q):
        if not self._inertial_identity:
            pos = _add(pos, self._inertial_offset(q))
            q = sim_math.quaternion_multiply(q, self._inertial_q)
        p.resetBasePositionAndOrientation(self.body_id, pos, q, physicsClientId=self.client)

    def set_base_twist(self, linear, angular):
        """Set the root link frame's world linear and angular velocity; GurdyError (and nothing
        changed) beyond the bounds of check_twist."""
        self._apply_twist(*check_twist(linear, angular, self.world.params))
        self.world.state_set(self)

    def _apply_twist(self, lin, ang):
        if not self._inertial_identity:
            _, q_link = self.base_pose()
            lin = _add(lin, _cross(ang, self._inertial_offset(q_link)))
        p.resetBaseVelocity(self.body_id, lin, ang, physicsClientId=self.client)

    def set_base_state(self, position, orientation, linear, angular):
        """Pose and twist together (gazebo set_model_state): both are checked before either is
        applied, so a refused twist leaves the pose alone too."""
        pose = check_pose((position, orientation), self.world.params)
        twist = check_twist(linear, angular, self.world.params)
        self._apply_pose(*pose)
        self._apply_twist(*twist)
        self.world.state_set(self)

    def link_state(self, link):
        """(position, quaternion, linear velocity, angular velocity) of a link frame's origin,
        world frame (Gazebo's Link::WorldPose / WorldLinearVel / WorldAngularVel)."""
        try:
            index = self.link_index[link]
        except KeyError:
            raise GurdyError("model '%s' has no link '%s'" % (self.name, link)) from None
        if index == -1:
            pos, q = self.base_pose()
            lin, ang = self.base_twist()
            return pos, q, lin, ang
        s = p.getLinkState(self.body_id, index, computeLinkVelocity=1,
                           computeForwardKinematics=1, physicsClientId=self.client)
        com, frame_pos, frame_q, v_com, ang = s[0], s[4], s[5], s[6], s[7]
        lin = _add(v_com, _cross(ang, _sub(frame_pos, com)))
        return tuple(frame_pos), tuple(frame_q), lin, tuple(ang)

    def imu_body_state(self, body_name=None):
        """(world orientation, world angular velocity, world linear velocity) of the IMU's
        body (default the root link), as GazeboRosIMU reads them."""
        _, q, lin, ang = self.link_state(body_name or self.parsed.root_link)
        return q, ang, lin

    def joint_positions(self):
        """name -> position of every non-fixed joint (read now)."""
        idx = [self.joint_index[j] for j in self.moving_joints]
        if not idx:
            return {}
        states = p.getJointStates(self.body_id, idx, physicsClientId=self.client)
        return {j: s[0] for j, s in zip(self.moving_joints, states)}

    # ------------------------------------------------------------------------------ setters
    def set_joint_positions(self, positions):
        """Teleport joints (gazebo set_model_configuration): velocities become 0. GurdyError,
        and no joint moved, for an unknown joint or a position outside the joint's limits
        (continuous joints: beyond +-limits.max_continuous_position)."""
        items = []
        for name, value in positions.items():
            if name not in self.joint_index:
                raise GurdyError("model '%s' has no joint '%s'" % (self.name, name))
            items.append((self.joint_index[name], self.check_joint_position(name, value)))
        for index, value in items:
            p.resetJointState(self.body_id, index, value, 0.0, physicsClientId=self.client)
        self.hw.read()
        self.world.state_set(self)

    def check_joint_position(self, name, value):
        """`value` as a float if joint `name` can be set there, else GurdyError saying why."""
        try:
            value = float(value)
        except (TypeError, ValueError):
            raise GurdyError("joint '%s' position must be a number, got %r" % (name, value)) \
                from None
        if not math.isfinite(value):
            raise GurdyError("joint '%s' position must be finite, got %r" % (name, value))
        joint = next(j for j in self.parsed.joints if j.name == name)
        if joint.has_position_limits:
            tol = LIMIT_TOLERANCE * max(1.0, joint.upper - joint.lower)
            if not joint.lower - tol <= value <= joint.upper + tol:
                raise GurdyError("joint '%s' position %g is outside its limits [%g, %g]"
                                 % (name, value, joint.lower, joint.upper))
        else:
            bound = self.world.params['limits']['max_continuous_position']
            if abs(value) > bound:
                raise GurdyError("joint '%s' position %g is beyond the simulator's bound "
                                 "+-%g rad" % (name, value, bound))
        return value

    def reset_to_spawn(self):
        """Spawn pose, zero velocities, spawn joint positions (0 for the others)."""
        self._apply_pose(*self.spawn_pose)
        p.resetBaseVelocity(self.body_id, ZERO3, ZERO3, physicsClientId=self.client)
        for j in self.moving_joints:
            p.resetJointState(self.body_id, self.joint_index[j], self.spawn_joints.get(j, 0.0),
                              0.0, physicsClientId=self.client)
        self.hw.reset()
        self.hw.read()
        if self.dynamics is not None:
            self.dynamics.stale()
