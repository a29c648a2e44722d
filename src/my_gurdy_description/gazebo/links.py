"""Link and force services of gazebo_ros over the World: apply_body_wrench, clear_body_wrenches,
apply_joint_effort, clear_joint_forces, get_link_state, set_link_state, and the
/gazebo/link_states topic. Texts are upstream's; bad numbers (NaN, inf) get success false and one
line, the world unchanged (poses and speeds within the bounds set_model_state takes; a force
that blows a model up is caught by the stepping loop's guard, which puts it back).

set_link_state: pybullet keeps every joint exact, so setting a link moves its whole model
rigidly (the joints keep their angles) until the link is where asked; in Gazebo the link alone
jumps and its joints pull the rest after it.
"""
import rospy
from gazebo_msgs import msg as gmsg, srv as gsrv

from .. import sim_math
from ..errors import GurdyError
from . import bounds
from . import conversions as conv
from . import entities
from .forces import EffortJob, ForceJobs, WrenchJob, cross, rigid_cluster, wrench_in_frame


def _vec(v):
    return (v.x, v.y, v.z)


def _duration_ns(d):
    return d.secs * 1000000000 + d.nsecs


class LinkServices:
    """The services above; `step_hook(model)` is the per-step function of models with jobs."""

    def __init__(self, server):
        self.server, self.world, self.sim = server, server.world, server.sim
        self.jobs = ForceJobs()
        self._hooks = {}                    # model name -> Simulation hook
        self.world.subscribe(self._on_world_event)
        self.states_pub = None

    # ------------------------------------------------------------------ jobs in the loop
    def _now_ns(self):
        return self.world.time_ns

    def _ensure_hook(self, model):
        if model.name not in self._hooks:
            self._hooks[model.name] = self.sim.add_control(
                model, lambda _t, _period, m=model: self._step(m), self.world.time_step)

    def _step(self, model):
        # Gazebo's update sees the time this step reaches
        self.jobs.step(model, self.world.time_ns + int(round(self.world.time_step * 1e9)))

    def drop_idle_hooks(self):
        """Remove the per-step hooks of models without jobs (outside Simulation.step)."""
        busy = self.jobs.models()
        for name in [n for n in self._hooks if n not in busy]:
            self.sim.remove_hook(self._hooks.pop(name))

    def _on_world_event(self, event, model):
        if event == 'delete':
            self.jobs.drop_model(model)
            self._hooks.pop(model.name, None)      # the Simulation dropped its hooks

    # ----------------------------------------------------------------------- services
    def apply_body_wrench(self, req):
        fail = gsrv.ApplyBodyWrenchResponse
        link = entities.find_link(self.world, req.body_name)
        if link is None:
            rospy.logerr('ApplyBodyWrench: body [%s] does not exist', req.body_name)
            return fail(False, 'ApplyBodyWrench: body does not exist')
        force, torque = _vec(req.wrench.force), _vec(req.wrench.torque)
        point = _vec(req.reference_point)
        if not conv.is_finite(*force, *torque, *point):
            return fail(False, 'ApplyBodyWrench: wrench and reference_point must be finite')
        try:
            bounds.check_norm('wrench.force', force, bounds.FORCE_MAX)
            bounds.check_norm('wrench.torque', torque, bounds.TORQUE_MAX)
            bounds.check_norm('reference_point', point, bounds.POINT_MAX)
        except GurdyError as exc:
            return fail(False, 'ApplyBodyWrench: %s (nothing applied)' % exc)
        if req.reference_frame in entities.WORLD_FRAMES:
            frame_pose = None
        else:
            frame = entities.find_frame(self.world, req.reference_frame)
            if frame is None:
                rospy.logerr('ApplyBodyWrench: reference_frame is not a valid entity name')
                return fail(False, 'ApplyBodyWrench: reference_frame not found')
            frame_pose = frame.state()[:2]
        body_pose = link.state()[:2]
        f, t = wrench_in_frame(force, torque, point, frame_pose, body_pose)
        if frame_pose is not None:
            rospy.logerr('wrench defined as [%s]:[%f %f %f, %f %f %f] --> applied as '
                         '[%s]:[%f %f %f, %f %f %f]', req.reference_frame, *force, *torque,
                         link.name, *f, *t)
        start = max(req.start_time.to_nsec(), self._now_ns())
        self.jobs.add(WrenchJob(link.model, link.name, f, t, start, _duration_ns(req.duration),
                                rigid_cluster(link.model, link.name)))
        self._ensure_hook(link.model)
        return fail(True, '')

    def clear_body_wrenches(self, req):
        self.jobs.clear_body(req.body_name)
        return gsrv.BodyRequestResponse()

    def apply_joint_effort(self, req):
        fail = gsrv.ApplyJointEffortResponse
        joint = entities.find_joint(self.world, req.joint_name)
        if joint is None:
            return fail(False, 'ApplyJointEffort: joint not found')
        if not conv.is_finite(req.effort):
            return fail(False, 'ApplyJointEffort: effort must be finite, got %r' % req.effort)
        try:
            bounds.check('effort', req.effort, bounds.TORQUE_MAX)
        except GurdyError as exc:
            return fail(False, 'ApplyJointEffort: %s (nothing applied)' % exc)
        start = max(req.start_time.to_nsec(), self._now_ns())
        self.jobs.add(EffortJob(joint.model, joint.name, float(req.effort), start,
                                _duration_ns(req.duration)))
        self._ensure_hook(joint.model)
        return fail(True, 'ApplyJointEffort: effort set')

    def clear_joint_forces(self, req):
        self.jobs.clear_joint(req.joint_name)
        return gsrv.JointRequestResponse()

    def get_link_state(self, req):
        resp = gsrv.GetLinkStateResponse()
        link = entities.find_link(self.world, req.link_name)
        if link is None:
            resp.status_message = 'GetLinkState: link not found' + entities.NOT_SCOPED
            return resp
        state = link.state()
        pose, twist = state[:2], state[2:]
        if req.reference_frame not in entities.WORLD_FRAMES:
            frame = entities.find_frame(self.world, req.reference_frame)
            if frame is None:
                resp.status_message = ('GetLinkState: reference reference_frame not found'
                                       + entities.NOT_SCOPED)
                return resp
            pose, twist = entities.relative_state(state, frame.state())
        ls = resp.link_state
        ls.link_name, ls.reference_frame = req.link_name, req.reference_frame
        conv.pose_to_msg(*pose, ls.pose)
        conv.twist_to_msg(*twist, ls.twist)
        resp.success, resp.status_message = True, 'GetLinkState: got state'
        return resp

    def set_link_state(self, req):
        fail = gsrv.SetLinkStateResponse
        st = req.link_state
        link = entities.find_link(self.world, st.link_name)
        if link is None:
            rospy.logerr('Updating LinkState: link [%s] does not exist', st.link_name)
            return fail(False, 'SetLinkState: link does not exist')
        if link.model.static:
            return fail(False, 'SetLinkState: link %s is static: it cannot be moved' % link.scoped)
        o = st.pose.orientation
        if not conv.is_finite(*_vec(st.pose.position), o.x, o.y, o.z, o.w,
                              *_vec(st.twist.linear), *_vec(st.twist.angular)):
            return fail(False, 'SetLinkState: pose and twist must be finite')
        pos, q = conv.pose_from_msg(st.pose)
        lin, ang = conv.twist_from_msg(st.twist)
        if st.reference_frame not in entities.WORLD_FRAMES:
            frame = entities.find_frame(self.world, st.reference_frame)
            if frame is None or frame.link is None:       # Gazebo casts the frame to a link
                rospy.logerr('Updating LinkState: reference_frame is not a valid entity name')
                return fail(False, 'SetLinkState: failed')
            fpos, fq, flin, fang = frame.state()
            pos, q = sim_math.compose_pose(fpos, fq, pos, q)
            # upstream subtracts the frame's world velocity, unrotated
            lin = tuple(a - b for a, b in zip(lin, flin))
            ang = tuple(a - b for a, b in zip(ang, fang))
        try:
            move_link(link, pos, q, lin, ang)
        except GurdyError as exc:
            return fail(False, 'SetLinkState: %s (nothing set)' % exc)
        return fail(True, 'SetLinkState: success')

    # -------------------------------------------------------------------------- topics
    def link_states(self):
        msg = gmsg.LinkStates()
        for model in self.world.models.values():
            for name in model.link_index:
                pos, q, lin, ang = model.link_state(name)
                msg.name.append('%s::%s' % (model.name, name))
                msg.pose.append(conv.pose_to_msg(pos, q))
                msg.twist.append(conv.twist_to_msg(lin, ang))
        return msg


def move_link(link, pos, q, lin, ang):
    """Put link `link` at world pose (pos, q) with origin velocity lin and angular velocity ang
    by moving its model rigidly (joint angles and rates kept)."""
    model = link.model
    lpos, lq, _, _ = link.state()
    bpos, bq = model.base_pose()
    # the base relative to the link stays: base = target * (link^-1 * base)
    rel_pos, rel_q = sim_math.relative_pose(lpos, lq, bpos, bq)
    new_bpos, new_bq = sim_math.compose_pose(pos, q, rel_pos, rel_q)
    # rigid motion: v_base = v_link + w x (p_base - p_link)
    r = tuple(b - a for a, b in zip(pos, new_bpos))
    model.set_base_state(new_bpos, new_bq, tuple(v + c for v, c in zip(lin, cross(ang, r))), ang)
