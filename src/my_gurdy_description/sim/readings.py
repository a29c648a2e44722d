"""pybullet readings of the contact and force-torque sensors (ROS-free; gazebo/more_plugins.py
publishes them). The maths and the naming rules are sensors/contact.py's."""
import pybullet as p

from ..errors import GurdyError
from ..gazebo.forces import _centre_of_mass, rigid_cluster
from ..sensors import contact


class CollisionNames:
    """pybullet (body, link index) -> Gazebo's scoped collision name, for every model of the
    world (sensors/contact.py's rules; a link's first collision names its contacts, pybullet
    does not tell a link's collisions apart)."""

    def __init__(self, world):
        self.world = world
        self._by_body = {}

    @staticmethod
    def _model_names(model):
        if hasattr(model, 'collision_names'):          # the ground plane: link::collision
            return {i: '%s::%s::%s' % (model.name, link, model.collision_names(link)[0])
                    for link, i in model.link_index.items()}
        table = contact.sdf_collisions(model.parsed.model, model.gazebo.joint_tags)
        out = {}
        for link, index in model.link_index.items():
            record = table.get(link)
            if record is not None and record.names:
                out[index] = '%s::%s::%s' % (model.name, record.link, record.names[0])
        return out

    def name(self, body, link_index):
        known = self._by_body.get(body)
        if (known is None or self.world.models.get(known[0].name) is not known[0]
                or known[0].body_id != body):
            model = next((m for m in self.world.models.values() if m.body_id == body), None)
            if model is None:
                return 'body%d::link%d' % (body, link_index)
            known = self._by_body[body] = (model, self._model_names(model))
        return known[1].get(link_index, '%s::link%d' % (known[0].name, link_index))


class ContactSensor:
    """A Gazebo contact sensor on one collision of a robot (`collision` as the sensor's
    <contact><collision> names it, in <gazebo reference="link">): `states()` are the
    sensors.contact.ContactState records of its contacts now. GurdyError for a collision the
    link does not have."""

    def __init__(self, world, robot, name, link, collision):
        table = contact.sdf_collisions(robot.parsed.model, robot.gazebo.joint_tags)
        sdf_name = contact.sensor_collision(collision, link, table)
        if sdf_name is None:
            have = table[link].names if link in table else ()
            raise GurdyError("contact sensor %s: link '%s' has no collision '%s' (it has %s)"
                             % (name, link, collision, ', '.join(have) or 'none'))
        urdf_link = next(l for l, r in table.items() if sdf_name in r.names)
        self.robot = robot
        self.sdf_link = table[urdf_link].link
        self.scoped = '%s::%s::%s' % (robot.name, self.sdf_link, sdf_name)
        self.index = robot.link_index[urdf_link]
        self.cluster = rigid_cluster(robot, self.sdf_link)
        self.names = CollisionNames(world)

    def states(self):
        robot = self.robot
        points = p.getContactPoints(bodyA=robot.body_id, linkIndexA=self.index,
                                    physicsClientId=robot.client)
        pairs = [(self.names.name(c[2], c[4]), contact.point_from_pybullet(c)) for c in points]
        if not pairs:
            return []
        _, q, _, _ = robot.link_state(self.sdf_link)
        com = _centre_of_mass(robot, self.cluster)
        return [contact.contact_state(self.scoped, other, pts, q, com)
                for other, pts in contact.group(pairs)]


def enable_joint_wrench(robot, joint_index):
    """Turn on pybullet's force-torque sensor of a joint (libgazebo_ros_ft_sensor.so)."""
    p.enableJointForceTorqueSensor(robot.body_id, joint_index, True,
                                   physicsClientId=robot.client)


def joint_wrench(robot, joint_index):
    """The joint's reaction wrench (Fx, Fy, Fz, Mx, My, Mz) from the last step: what the joint
    transmits to its child link, in the joint frame (a URDF child link's frame)."""
    return p.getJointState(robot.body_id, joint_index, physicsClientId=robot.client)[2]
