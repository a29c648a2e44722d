"""Gazebo's ground_plane model: a static infinite plane, one link `link` with a collision
`collision`, as model://ground_plane (or a world's inline plane model) gives it.

It is a model of the World like any robot (listed, posed, deletable, rebuilt on
reset_simulation), with the contact values of config/sim.yaml's `ground` section: friction 1 in
pybullet (each robot link takes min(link mu, ground mu), ODE's rule; see config/sim.yaml), the
plane's kp / kd and restitution.
"""
import os

import pybullet as p

from .robot import IDENTITY_Q, ZERO3, Robot
from .urdf_loader import prepare_for_pybullet

GROUND_NAME = 'ground_plane'
LINK, COLLISION = 'link', 'collision'


def _ground_visual():
    try:
        import pybullet_data
    except ImportError:
        return None
    path = os.path.join(pybullet_data.getDataPath(), 'plane100.obj')
    return path if os.path.exists(path) else None


def plane_body(cid, normal, pos, q):
    """The plane's pybullet body (collision and visual shapes, no contact values) in client
    `cid`; the camera's rendering process builds its copy of the world with it too."""
    shape = p.createCollisionShape(p.GEOM_PLANE, planeNormal=normal, physicsClientId=cid)
    visual, mesh = -1, _ground_visual()
    if mesh and tuple(normal) == (0.0, 0.0, 1.0):
        visual = p.createVisualShape(p.GEOM_MESH, fileName=mesh, physicsClientId=cid)
    return p.createMultiBody(baseMass=0, baseCollisionShapeIndex=shape,
                             baseVisualShapeIndex=visual, basePosition=pos,
                             baseOrientation=q, physicsClientId=cid)


class GroundPlane(Robot):
    """A static plane through the pose's origin, normal `normal` in the model frame."""

    def __init__(self, world, name=GROUND_NAME, pose=None, normal=(0.0, 0.0, 1.0)):
        self.normal = tuple(float(v) for v in normal)
        parsed = prepare_for_pybullet('<robot name="%s"><link name="%s"/></robot>' % (name, LINK))
        super().__init__(world, name, parsed, pose, {}, static=True)

    def load(self):
        cid, g = self.client, self.world.params['ground']
        body = plane_body(cid, self.normal, *self.spawn_pose)
        p.changeDynamics(body, -1, lateralFriction=1.0, restitution=g['restitution'],
                         contactStiffness=g['kp'], contactDamping=g['kd'], physicsClientId=cid)
        self.body_id = body
        self.link_index = {LINK: -1}
        self.joint_index = {}
        self.moving_joints = []
        self._inertial_pos, self._inertial_q = ZERO3, IDENTITY_Q
        self._inertial_identity = True
        if hasattr(self, 'hw'):
            self.hw.bind()

    @property
    def total_mass(self):
        return 0.0

    def collision_names(self, link):
        return [COLLISION]
