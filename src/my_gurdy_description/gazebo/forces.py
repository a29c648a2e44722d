"""apply_body_wrench / apply_joint_effort jobs, run every physics step as gazebo_ros's
wrench and force schedulers run at each world update (ROS-free but for the time types).

Times are integer nanoseconds of sim time. A job starts at max(start_time, now); at each step
whose time t (the time the step reaches, as Gazebo's update sees it) satisfies t >= start and
(t <= start + duration or duration < 0) it applies; once t > start + duration (duration >= 0)
it is dropped. Negative durations run until cleared, as the srv files say.
  wrench: a world-frame force at the link's centre of mass and a world-frame torque, SET for that
          step (Link::SetForce): with several jobs on one link the last queued one wins. The
          centre of mass is that of the link with every link joined to it by fixed joints:
          Gazebo merges those into one body (Gurdy's base_link and head_link), pybullet keeps
          them apart;
  effort: Joint::SetForce on axis 0, ADDED to what the joint gets that step (the controllers'
          effort too), each job's value truncated to the joint's effort limit.
"""
import math
from typing import List, NamedTuple

import pybullet as p

from .. import sim_math


class WrenchJob(NamedTuple):
    model: object
    link: str
    force: tuple
    torque: tuple
    start_ns: int
    duration_ns: int
    cluster: tuple = ()          # pybullet indices of the rigid body the link belongs to

    @property
    def scoped(self):
        return '%s::%s' % (self.model.name, self.link)


class EffortJob(NamedTuple):
    model: object
    joint: str
    effort: float
    start_ns: int
    duration_ns: int


def active(job, t_ns):
    return t_ns >= job.start_ns and (job.duration_ns < 0 or t_ns <= job.start_ns + job.duration_ns)


def expired(job, t_ns):
    return job.duration_ns >= 0 and t_ns > job.start_ns + job.duration_ns


def wrench_in_frame(force, torque, point, frame_pose, body_pose):
    """gazebo_ros's transform for a wrench given in an entity's frame: torque += point x force,
    then both rotated by the frame's pose relative to the body, torque += offset x force. The
    result is applied as world vectors (gazebo_ros_pkgs bug 310: not back into the world frame)."""
    torque = tuple(t + c for t, c in zip(torque, cross(point, force)))
    if frame_pose is None:
        return tuple(force), torque
    offset, q = sim_math.relative_pose(body_pose[0], body_pose[1], frame_pose[0], frame_pose[1])
    force = sim_math.rotate(q, force)
    torque = sim_math.rotate(q, torque)
    torque = tuple(t + c for t, c in zip(torque, cross(offset, force)))
    return force, torque


def cross(a, b):
    """a x b of 3-vectors."""
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


class ForceJobs:
    """The queued jobs of a Simulation; `step(model, t_ns)` applies a model's due jobs for the
    step reaching t_ns (call it before that physics step)."""

    def __init__(self):
        self.wrenches: List[WrenchJob] = []
        self.efforts: List[EffortJob] = []

    def models(self):
        return {j.model.name: j.model for j in self.wrenches + self.efforts}

    def add(self, job):
        (self.wrenches if isinstance(job, WrenchJob) else self.efforts).append(job)

    def clear_body(self, scoped_name):
        """clear_body_wrenches: every wrench job on the link with that scoped name."""
        self.wrenches = [j for j in self.wrenches if j.scoped != scoped_name]

    def clear_joint(self, short_name):
        """clear_joint_forces: every effort job on a joint of that short name (any model)."""
        self.efforts = [j for j in self.efforts if j.joint != short_name]

    def drop_model(self, model):
        """delete_model: the model's wrench jobs, and effort jobs on joints with its joints' names."""
        self.wrenches = [j for j in self.wrenches if j.model is not model]
        names = set(model.joint_index)
        self.efforts = [j for j in self.efforts if j.joint not in names]

    def step(self, model, t_ns):
        last = {}
        for job in self.wrenches:
            if job.model is model and active(job, t_ns):
                last[job.link] = job
        for job in last.values():
            _apply_wrench(model, job)
        efforts = {}
        for job in self.efforts:
            if job.model is model and active(job, t_ns):
                limit = model.joints[job.joint].effort_limit if job.joint in model.joints \
                    else math.inf
                value = min(max(job.effort, -limit), limit)
                efforts[job.joint] = efforts.get(job.joint, 0.0) + value
        if efforts:
            names = list(efforts)
            p.setJointMotorControlArray(model.body_id, [model.joint_index[n] for n in names],
                                        p.TORQUE_CONTROL, forces=[efforts[n] for n in names],
                                        physicsClientId=model.client)
        self.wrenches = [j for j in self.wrenches if not (j.model is model and expired(j, t_ns))]
        self.efforts = [j for j in self.efforts if not (j.model is model and expired(j, t_ns))]


def rigid_cluster(model, link):
    """pybullet indices of `link` and every link joined to it through fixed joints (Gazebo's
    merged body)."""
    parsed = model.parsed
    moving = {parsed.joint_children[j] for j in model.joint_index if j in parsed.joint_children}
    root = link
    while root in parsed.parents and root not in moving:
        root = parsed.parents[root]
    members, todo = [], [root]
    while todo:
        current = todo.pop()
        members.append(current)
        todo += [c for c, parent in parsed.parents.items() if parent == current
                 and c not in moving]
    return tuple(model.link_index[m] for m in members if m in model.link_index)


def _centre_of_mass(model, indices):
    cid, body = model.client, model.body_id
    total, weighted = 0.0, [0.0, 0.0, 0.0]
    for index in indices:
        mass = p.getDynamicsInfo(body, index, physicsClientId=cid)[0]
        if index == -1:
            com = p.getBasePositionAndOrientation(body, physicsClientId=cid)[0]
        else:
            com = p.getLinkState(body, index, computeForwardKinematics=1,
                                 physicsClientId=cid)[0]
        total += mass
        weighted = [w + mass * c for w, c in zip(weighted, com)]
    return tuple(w / total for w in weighted) if total > 0 else com


def _apply_wrench(model, job):
    index = model.link_index[job.link]
    cid, body = model.client, model.body_id
    com = _centre_of_mass(model, job.cluster or (index,))
    if any(job.force):
        p.applyExternalForce(body, index, job.force, com, p.WORLD_FRAME, physicsClientId=cid)
    if any(job.torque):
        p.applyExternalTorque(body, index, job.torque, p.WORLD_FRAME, physicsClientId=cid)
