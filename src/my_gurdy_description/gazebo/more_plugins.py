"""The contact, force, force-torque and joint-state plugins of a spawned model, as ROS interfaces
(gazebo/plugins.py attaches them; their tags are read by sim/gazebo_plugins.py).

  libgazebo_ros_bumper.so   -> BumperPlugin: gazebo_msgs/ContactsState of the <sensor
  (in <sensor type="contact">) type="contact">'s <contact><collision> on <ns>/<bumperTopicName>
                               at the sensor's <update_rate> (Gazebo's sensor due times),
                               header frame_id <frameName> (tf_prefix-resolved), stamped with
                               the sim time; values as sensors/contact.py computes them
  libgazebo_ros_force.so    -> ForcePlugin: the last geometry_msgs/Wrench on <ns>/<topicName>
                               added at <bodyName>'s centre of mass every step (world frame,
                               gazebo_ros_force.cpp UpdateChild: AddForce / AddTorque)
  libgazebo_ros_ft_sensor.so -> FtSensorPlugin: geometry_msgs/WrenchStamped on <ns>/<topicName>
                               at <updateRate> of what joint <jointName> transmits to its child
                               (pybullet's joint force-torque sensor: the reaction wrench in the
                               joint frame, which a URDF joint shares with its child link),
                               frame_id the child link, <gaussianNoise> added
  libgazebo_ros_joint_state_publisher.so -> JointStatePublisherPlugin: sensor_msgs/JointState
                               (names, positions) of <jointName> on <ns>/joint_states at
                               <updateRate> (its own `last += period` schedule: Sensor.cc's rule)

Noise (here and in gazebo/plugins.py): every noisy plugin draws from its own random.Random
seeded with crc32("<seed>/<model>/<plugin name>"), <seed> the ROS parameter /gazebo/noise_seed
(an integer, default 0): the same parameter gives the same noise, run after run.
"""
import random
import zlib

import pybullet as p
import rospy
from gazebo_msgs.msg import ContactState, ContactsState
from geometry_msgs.msg import Vector3, Wrench, WrenchStamped
from sensor_msgs.msg import JointState

from ..control.ros_manager import sim_stamp
from ..errors import GurdyError
from ..ros_util import after_lock, sim_publisher, sim_subscriber
from ..sensors.camera import tf_resolve
from ..sim.readings import ContactSensor, enable_joint_wrench, joint_wrench
from ..timing import period_of_rate
from .forces import _centre_of_mass, rigid_cluster


def noise_rng(server, model, plugin_name):
    """The plugin's random stream (see the module docstring); the seed is the server's, read
    when it started (a spawn asks the master nothing while it holds the simulation)."""
    seed = server.noise_seed
    return random.Random(zlib.crc32(('%s/%s/%s' % (seed, model, plugin_name)).encode()))


def ns_join(namespace, name):
    """A plugin's topic: absolute names stay, relative ones go under the robot namespace."""
    if name.startswith('/'):
        return name
    return '/' + '/'.join(part for part in (namespace.strip('/'), name) if part)


class _Plugin:
    hook = None
    pub = None
    sub = None

    def __init__(self, server, robot):
        self.sim, self.world, self.robot = server.sim, server.world, robot

    def reset(self, time):
        pass

    def joints_set(self, time, names):
        pass

    def shutdown(self):
        if self.hook is not None:
            self.sim.remove_hook(self.hook)
        for endpoint in (self.pub, self.sub):
            if endpoint is not None:
                endpoint.unregister()


def _vec(v):
    return Vector3(*v)


def _wrench(force, torque):
    return Wrench(force=Vector3(*force), torque=Vector3(*torque))


class BumperPlugin(_Plugin):
    """gazebo_ros_bumper: see the module docstring."""

    def __init__(self, server, robot, spec):
        super().__init__(server, robot)
        self.sensor = ContactSensor(self.world, robot, spec.name, spec.link, spec.collision)
        self.frame_id = tf_resolve('', spec.frame_name)
        after_lock(lambda: self._frame(spec), 'read %s/tf_prefix' % spec.robot_namespace)
        self.pub = sim_publisher(ns_join(spec.robot_namespace, spec.topic_name), ContactsState)
        self.hook = self.sim.add_control(robot, self.update,
                                         period_of_rate(spec.update_rate, 'contact sensor'),
                                         schedule=True, what='contact sensor %s' % spec.name)

    def _frame(self, spec):
        # the frame with the robot's tf_prefix parameter: read from the master after the lock,
        # before the topic is advertised (nothing is sent in the frame without it)
        prefix = rospy.get_param(ns_join(spec.robot_namespace, 'tf_prefix'), '')
        self.frame_id = tf_resolve(prefix, spec.frame_name)

    def update(self, time, period):
        if self.pub.get_num_connections() == 0:       # gazebo_ros_bumper.cpp OnContact
            return
        msg = ContactsState()
        msg.header.stamp = sim_stamp(time)
        msg.header.frame_id = self.frame_id
        for s in self.sensor.states():
            msg.states.append(ContactState(
                info=s.info, collision1_name=s.collision1_name,
                collision2_name=s.collision2_name,
                wrenches=[_wrench(f, t) for f, t in s.wrenches],
                total_wrench=_wrench(*s.total_wrench),
                contact_positions=[_vec(v) for v in s.contact_positions],
                contact_normals=[_vec(v) for v in s.contact_normals], depths=list(s.depths)))
        self.pub.publish(msg)


def _named(table, name, kind, spec, robot):
    """table[name] (a link's or joint's index), or one line naming the plugin and what is missing."""
    if name not in table:
        raise GurdyError("%s: model '%s' has no %s '%s'" % (spec.name, robot.name, kind, name))
    return table[name]


class ForcePlugin(_Plugin):
    """gazebo_ros_force: see the module docstring."""

    def __init__(self, server, robot, spec):
        super().__init__(server, robot)
        self.index = _named(robot.link_index, spec.body_name, 'link', spec, robot)
        self.cluster = rigid_cluster(robot, spec.body_name)
        self.wrench = None
        self.sub = sim_subscriber(ns_join(spec.robot_namespace, spec.topic_name), Wrench,
                                  self._on_wrench, queue_size=1)
        self.hook = self.sim.add_control(robot, self.update, 0.0, what='force ' + spec.name)

    def _on_wrench(self, msg):
        self.wrench = ((msg.force.x, msg.force.y, msg.force.z),
                       (msg.torque.x, msg.torque.y, msg.torque.z))

    def update(self, time, period):
        wrench = self.wrench
        if wrench is None:
            return
        robot = self.robot
        cid, body = robot.client, robot.body_id
        force, torque = wrench
        if any(force):
            p.applyExternalForce(body, self.index, force, _centre_of_mass(robot, self.cluster),
                                 p.WORLD_FRAME, physicsClientId=cid)
        if any(torque):
            p.applyExternalTorque(body, self.index, torque, p.WORLD_FRAME, physicsClientId=cid)


class FtSensorPlugin(_Plugin):
    """gazebo_ros_ft_sensor: see the module docstring."""

    def __init__(self, server, robot, spec):
        super().__init__(server, robot)
        self.spec = spec
        self.joint = _named(robot.joint_index, spec.joint_name, 'joint', spec, robot)
        enable_joint_wrench(robot, self.joint)
        self.gauss = noise_rng(server, robot.name, spec.name).gauss
        self.msg = WrenchStamped()
        self.msg.header.frame_id = robot.parsed.joint_children.get(spec.joint_name, '')
        self.pub = sim_publisher(ns_join(spec.robot_namespace, spec.topic_name), WrenchStamped)
        self.hook = self.sim.add_control(robot, self.update,
                                         period_of_rate(spec.update_rate, 'ft_sensor'),
                                         what='ft_sensor ' + spec.name)

    def reset(self, time):
        enable_joint_wrench(self.robot, self.joint)     # reset_simulation rebuilt the body

    def wrench(self):
        """(force, torque) the joint transmits to its child now, noise added."""
        r = joint_wrench(self.robot, self.joint)
        sigma = self.spec.gaussian_noise
        values = [v + self.gauss(0.0, sigma) if sigma else v for v in r]
        return tuple(values[:3]), tuple(values[3:])

    def update(self, time, period):
        force, torque = self.wrench()
        m = self.msg
        m.header.stamp = sim_stamp(time)
        m.wrench = _wrench(force, torque)
        self.pub.publish(m)


class JointStatePublisherPlugin(_Plugin):
    """gazebo_ros_joint_state_publisher: see the module docstring."""

    def __init__(self, server, robot, spec):
        super().__init__(server, robot)
        missing = [j for j in spec.joint_names if j not in robot.joint_index]
        if missing:
            raise GurdyError("%s: model '%s' has no joint %s"
                             % (spec.name, robot.name, ', '.join(missing)))
        self.names = list(spec.joint_names)
        self.indices = [robot.joint_index[j] for j in self.names]
        self.pub = sim_publisher(ns_join(spec.robot_namespace, 'joint_states'), JointState)
        self.hook = self.sim.add_control(robot, self.update,
                                         period_of_rate(spec.update_rate, 'joint_state_publisher'),
                                         schedule=True, what='joint_state_publisher ' + spec.name)

    def update(self, time, period):
        robot = self.robot
        states = p.getJointStates(robot.body_id, self.indices, physicsClientId=robot.client)
        msg = JointState(name=self.names, position=[s[0] for s in states])
        msg.header.stamp = sim_stamp(time)
        self.pub.publish(msg)


def attach_more(server, robot):
    """The plugin objects of these kinds for a spawned robot (gazebo/plugins.py calls this)."""
    g = robot.gazebo
    made = []
    try:
        for kind, specs in ((BumperPlugin, g.bumpers), (ForcePlugin, g.forces),
                            (FtSensorPlugin, g.ft_sensors),
                            (JointStatePublisherPlugin, g.joint_state_publishers)):
            for spec in specs:
                made.append(kind(server, robot, spec))
    except Exception:
        for plugin in made:
            plugin.shutdown()
        raise
    return made
