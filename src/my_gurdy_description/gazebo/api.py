"""The rest of gazebo_ros' ROS API, beside the services of server.py (node `gazebo`, so `~x` is
`/gazebo/x`):

  Services  ~spawn_sdf_model (SpawnModel)   ~apply_body_wrench (ApplyBodyWrench)
            ~clear_body_wrenches (BodyRequest)   ~apply_joint_effort (ApplyJointEffort)
            ~clear_joint_forces (JointRequest)   ~get_link_state / ~set_link_state
            ~get_model_properties   ~get_joint_properties   ~get_link_properties
            ~set_link_properties   ~set_joint_properties
            ~get_physics_properties / ~set_physics_properties
            ~get_light_properties / ~set_light_properties   ~delete_light
  Topics    ~link_states (gazebo_msgs/LinkStates, every step while subscribed)
            ~set_model_state (ModelState) and ~set_link_state (LinkState) subscribers: each
            message goes through the service of the same name (errors only in the log)
and the world file's models (gazebo/worlds.py). Every handler runs under the server's lock.
"""
import rospy
from gazebo_msgs import msg as gmsg, srv as gsrv

from ..ros_util import sim_publisher
from .links import LinkServices
from .physics import PhysicsServices
from .properties import PropertyServices
from .worlds import SdfSpawner, populate


class GazeboApi:
    def __init__(self, server, spec):
        self.server = server
        self.links = LinkServices(server)
        self.properties = PropertyServices(server)
        self.physics = PhysicsServices(server, spec.ode, [])
        self.spawner = SdfSpawner(server, self.physics)
        populate(server, spec, self.physics)
        if not rospy.get_param('~enable_ros_network', True):
            rospy.logwarn('enable_ros_network is false: the /gazebo services are offered anyway '
                          '(nothing could spawn a model without them here)')
        self.services, self.subscribers, self.link_states_pub = [], [], None

    def advertise(self):
        """The services and topics above (after the server's own: see GazeboServer)."""
        lk, pr, ph = self.links, self.properties, self.physics
        locked = self.server._locked
        self.services = [rospy.Service('~' + name, srv, locked(handler)) for name, srv, handler in (
            ('spawn_sdf_model', gsrv.SpawnModel, self.spawner.spawn_sdf_model),
            ('apply_body_wrench', gsrv.ApplyBodyWrench, lk.apply_body_wrench),
            ('clear_body_wrenches', gsrv.BodyRequest, lk.clear_body_wrenches),
            ('apply_joint_effort', gsrv.ApplyJointEffort, lk.apply_joint_effort),
            ('clear_joint_forces', gsrv.JointRequest, lk.clear_joint_forces),
            ('get_link_state', gsrv.GetLinkState, lk.get_link_state),
            ('set_link_state', gsrv.SetLinkState, lk.set_link_state),
            ('get_model_properties', gsrv.GetModelProperties, pr.get_model_properties),
            ('get_joint_properties', gsrv.GetJointProperties, pr.get_joint_properties),
            ('get_link_properties', gsrv.GetLinkProperties, pr.get_link_properties),
            ('set_link_properties', gsrv.SetLinkProperties, pr.set_link_properties),
            ('set_joint_properties', gsrv.SetJointProperties, pr.set_joint_properties),
            ('get_physics_properties', gsrv.GetPhysicsProperties, ph.get_physics_properties),
            ('set_physics_properties', gsrv.SetPhysicsProperties, ph.set_physics_properties),
            ('get_light_properties', gsrv.GetLightProperties, ph.get_light_properties),
            ('set_light_properties', gsrv.SetLightProperties, ph.set_light_properties),
            ('delete_light', gsrv.DeleteLight, ph.delete_light))]
        self.link_states_pub = sim_publisher('~link_states', gmsg.LinkStates)
        self.subscribers = [
            rospy.Subscriber('~set_model_state', gmsg.ModelState, self._model_state_topic,
                             queue_size=10),
            rospy.Subscriber('~set_link_state', gmsg.LinkState, self._link_state_topic,
                             queue_size=10)]

    def _model_state_topic(self, msg):
        with self.server.lock:
            resp = self.server.set_model_state(gsrv.SetModelStateRequest(model_state=msg))
        if not resp.success:
            rospy.logerr('Updating ModelState: %s', resp.status_message)

    def _link_state_topic(self, msg):
        with self.server.lock:
            resp = self.links.set_link_state(gsrv.SetLinkStateRequest(link_state=msg))
        if not resp.success:
            rospy.logerr('Updating LinkState: %s', resp.status_message)

    def after_step(self):
        """After the server's steps (under its lock): /gazebo/link_states, idle force hooks."""
        if self.link_states_pub is not None and self.link_states_pub.get_num_connections():
            self.link_states_pub.publish(self.links.link_states())
        self.links.drop_idle_hooks()

    def shutdown(self):
        for s in self.services:
            s.shutdown('simulation closed')
        for s in self.subscribers:
            s.unregister()
        if self.link_states_pub is not None:
            self.link_states_pub.unregister()
