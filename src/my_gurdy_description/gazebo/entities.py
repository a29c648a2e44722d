"""Gazebo's name lookups over the World (ROS-free): models, links (`model::link` or a short
name), joints, and reference frames, with their poses and velocities.

As Gazebo's World::EntityByName: a scoped name `model::link` names that link; a short name is
the first entity of that name in world order, a model before its links, so a short link name
that is also a model's name is the model (and a link service then says "not found"). Joints as
Model::GetJoint over the models in world order: `model::joint` or the short name; the first
model that has it wins. Fixed joints do not count, as in Gazebo, which merges the links they
join. Frames "", "world", "map", "/map" are the world.
"""
from typing import NamedTuple, Optional

from .. import sim_math

WORLD_FRAMES = ('', 'world', 'map', '/map')
NOT_SCOPED = ', did you forget to scope the link by model name?'     # upstream's hint
ZERO3 = (0.0, 0.0, 0.0)
IDENTITY = (ZERO3, (0.0, 0.0, 0.0, 1.0))


class Link(NamedTuple):
    model: object          # the World's Robot (or GroundPlane)
    name: str              # short link name

    @property
    def scoped(self):
        return '%s::%s' % (self.model.name, self.name)

    def state(self):
        """(position, quaternion, linear velocity of the link origin, angular velocity), world."""
        return self.model.link_state(self.name)


class Joint(NamedTuple):
    model: object
    name: str


class Frame(NamedTuple):
    """A reference frame: a model or a link (None for the world)."""
    model: object
    link: Optional[str]

    def state(self):
        if self.link is None:
            (pos, q), (lin, ang) = self.model.base_pose(), self.model.base_twist()
            return pos, q, lin, ang
        return self.model.link_state(self.link)


def find_model(world, name):
    return world.models.get(name)


def find_link(world, name) -> Optional[Link]:
    if '::' in name:
        model, _, link = name.rpartition('::')
        robot = world.models.get(model)
        return Link(robot, link) if robot is not None and link in robot.link_index else None
    if name in world.models:
        return None              # the model comes first: not a link
    for robot in world.models.values():
        if name in robot.link_index:
            return Link(robot, name)
    return None


def find_frame(world, name) -> Optional[Frame]:
    """The model or link named `name` (None when there is none; check WORLD_FRAMES first)."""
    robot = world.models.get(name)
    if robot is not None:
        return Frame(robot, None)
    link = find_link(world, name)
    return None if link is None else Frame(link.model, link.name)


def find_joint(world, name) -> Optional[Joint]:
    model, sep, short = name.rpartition('::')
    for robot in world.models.values():
        if sep and robot.name != model:
            continue
        if short in robot.joint_index:
            return Joint(robot, short)
    return None


def relative_state(state, frame_state):
    """(pose, twist) of `state` seen from `frame_state` as get_link_state / get_model_state do:
    pose in the frame; velocity differences rotated into the frame's axes (no w x r term)."""
    pos, q, lin, ang = state
    fpos, fq, flin, fang = frame_state
    rel_pos, rel_q = sim_math.relative_pose(fpos, fq, pos, q)
    inv = sim_math.quaternion_conjugate(fq)
    rel_lin = sim_math.rotate(inv, tuple(a - b for a, b in zip(lin, flin)))
    rel_ang = sim_math.rotate(inv, tuple(a - b for a, b in zip(ang, fang)))
    return (rel_pos, rel_q), (rel_lin, rel_ang)
