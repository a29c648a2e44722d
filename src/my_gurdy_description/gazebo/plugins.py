"""The model plugins a spawned URDF's <gazebo> blocks ask for, as ROS interfaces.

  libgazebo_ros_control.so  -> RosControlPlugin: <ns>/controller_manager/* and the controllers,
                               updated every controlPeriod in lockstep with physics
  libgazebo_ros_imu.so      -> ImuPlugin: sensor_msgs/Imu on <ns>/<topicName> at updateRate and
                               the std_srvs/Empty <ns>/<serviceName> ("always calibrated")
  libgazebo_ros_p3d.so      -> P3dPlugin: nav_msgs/Odometry (ground truth) of <bodyName> on
                               <ns>/<topicName> at updateRate, in <frameName> (world)
  libgazebo_ros_camera.so   -> CameraPlugin: sensor_msgs/Image <ns>/<cameraName>/<imageTopicName>
  (in <sensor type="camera">)  and sensor_msgs/CameraInfo .../<cameraInfoTopicName> at the
                               sensor's rate, rendered (CPU) only while someone subscribes, in
                               a process beside the loop (sensors/camera_worker.py)

and the contact, force, ft_sensor and joint state publisher plugins of gazebo/more_plugins.py.
Every plugin object has reset(time) (reset_simulation), joints_set(time, names)
(set_model_configuration) and shutdown() (delete_model).
"""
import rospy
from nav_msgs.msg import Odometry
from sensor_msgs.msg import CameraInfo, Image, Imu as ImuMsg
from std_srvs.srv import Empty, EmptyResponse

from .. import sim_math
from ..errors import GurdyError
from ..ros_util import check_ros_name, sim_publisher, sim_service
from ..control.ros_manager import RosControllerManager, sim_stamp
from ..sensors.camera_worker import CameraFrames, snapshot
from ..sensors.imu import Imu
from ..timing import period_of_rate
from .more_plugins import attach_more, noise_rng, ns_join


class _Plugin:
    def reset(self, time):
        pass

    def joints_set(self, time, names):
        pass

    def shutdown(self):
        pass


class RosControlPlugin(_Plugin):
    """gazebo_ros_control: a controller manager for the robot's transmissions."""

    def __init__(self, server, robot):
        self.sim, self.robot = server.sim, robot
        self.cm = RosControllerManager(robot.namespace, robot.hw)
        self.hook = server.sim.add_control(robot, self.cm.update)
        rospy.loginfo("model '%s': controller manager in %s (control period %.4f s)",
                      robot.name, ns_join(robot.namespace, 'controller_manager'), self.hook.period)

    def reset(self, time):
        self._restart(time)

    def joints_set(self, time, names):
        # gazebo_ros_pkgs #93 fixed: running controllers restart, holding the new positions.
        self._restart(time)

    def _restart(self, time):
        # Called under the server's lock (the loop is not stepping): restart at once, so that a
        # command sent after the service returns is not overwritten by the restart.
        self.robot.hw.read()
        self.cm.manager.restart_now(time)

    def shutdown(self):
        self.sim.remove_hook(self.hook)
        self.cm.shutdown()


class ImuPlugin(_Plugin):
    """GazeboRosIMU: publishes readings of sensors.imu.Imu; see the module docstring."""

    def __init__(self, server, robot, spec):
        world = server.world
        self.sim = server.sim
        self.imu = Imu.from_plugin(spec, world.time_step, gravity=world.gravity,
                                   seed=noise_rng(server, robot.name, spec.name).getrandbits(32))
        ns = spec.robot_namespace      # resolved by its parser (sim/gazebo_plugins.py)
        service = check_ros_name(ns_join(ns, spec.service_name), 'IMU service')
        # gazebo_ros_imu_sensor.cpp: topic_name = robot_namespace + topicName (string joined)
        topic = spec.topic_name.lstrip('/') if spec.rep145 else spec.topic_name
        self.pub = sim_publisher(ns_join(ns, topic), ImuMsg)
        self.srv = sim_service(service, Empty, lambda _req: EmptyResponse())
        self.msg = ImuMsg()
        self.hook = server.sim.add_sensor(robot, self.imu, self.publish)

    def publish(self, time, reading):
        if self.pub.get_num_connections() == 0:
            return
        m = self.msg
        m.header.stamp = sim_stamp(time)
        m.header.frame_id = reading.frame_id
        o = m.orientation
        o.x, o.y, o.z, o.w = reading.orientation
        w = m.angular_velocity
        w.x, w.y, w.z = reading.angular_velocity
        a = m.linear_acceleration
        a.x, a.y, a.z = reading.linear_acceleration
        m.orientation_covariance = reading.orientation_covariance
        m.angular_velocity_covariance = reading.angular_velocity_covariance
        m.linear_acceleration_covariance = reading.linear_acceleration_covariance
        self.pub.publish(m)

    def shutdown(self):
        self.sim.remove_hook(self.hook)
        self.pub.unregister()
        self.srv.shutdown()


class P3dPlugin(_Plugin):
    """gazebo_ros_p3d: the body's world pose and velocities as nav_msgs/Odometry (frame_id =
    frameName, child_frame_id = bodyName, covariances gaussianNoise^2, noise on the twist)."""

    def __init__(self, server, robot, spec):
        self.sim, self.robot, self.spec = server.sim, robot, spec
        if spec.frame_name not in ('world', '/world', 'map', '/map', ''):
            raise GurdyError('p3d %s: frameName %s: only the world frame is supported'
                             % (spec.name, spec.frame_name))
        robot.link_state(spec.body_name)   # GurdyError for an unknown body, at spawn
        self.pub = sim_publisher(ns_join(spec.robot_namespace, spec.topic_name or 'odom'),
                                 Odometry)
        self.offset_q = sim_math.quaternion_from_rpy(*spec.rpy_offset)
        self.multiply = sim_math.quaternion_multiply
        self.gauss = noise_rng(server, robot.name, spec.name).gauss
        self.msg = Odometry()
        self.msg.header.frame_id = spec.frame_name or 'world'
        self.msg.child_frame_id = spec.body_name
        cov = [0.0] * 36
        for i in range(6):
            cov[7 * i] = spec.gaussian_noise ** 2
        self.msg.pose.covariance = cov
        self.msg.twist.covariance = list(cov)
        # gazebo_ros_p3d.cpp UpdateChild: `cur_time - last_time_ >= 1 / update_rate_` (any rate)
        self.hook = server.sim.add_control(robot, self.update,
                                           period_of_rate(spec.update_rate, 'p3d ' + spec.name),
                                           what='p3d %s' % spec.name)

    def update(self, time, period):
        if self.pub.get_num_connections() == 0:
            return
        spec, m, g = self.spec, self.msg, self.gauss
        pos, q, lin, ang = self.robot.link_state(spec.body_name)
        noise = spec.gaussian_noise
        m.header.stamp = sim_stamp(time)
        pp, po = m.pose.pose.position, m.pose.pose.orientation
        pp.x, pp.y, pp.z = (c + o for c, o in zip(pos, spec.xyz_offset))
        po.x, po.y, po.z, po.w = self.multiply(self.offset_q, q)
        tl, ta = m.twist.twist.linear, m.twist.twist.angular
        if noise:
            lin = tuple(v + g(0, noise) for v in lin)
            ang = tuple(v + g(0, noise) for v in ang)
        tl.x, tl.y, tl.z = lin
        ta.x, ta.y, ta.z = ang
        self.pub.publish(m)

    def shutdown(self):
        self.sim.remove_hook(self.hook)
        self.pub.unregister()


class CameraPlugin(_Plugin):
    """gazebo_ros_camera: renders the world from a link with sensors.camera.CameraModel."""

    def __init__(self, server, robot, spec):
        self.server, self.sim, self.world, self.robot = server, server.sim, server.world, robot
        self.camera = spec       # its own <robotNamespace> or the spawn's, else global
        if spec.link not in robot.link_index:
            raise GurdyError("camera %s: no link '%s'" % (spec.name, spec.link))
        self.link = spec.link
        self.image_pub = sim_publisher(self.camera.image_topic, Image)
        self.info_pub = sim_publisher(self.camera.camera_info_topic, CameraInfo)
        self.frame_id = self.camera.frame_id()
        self.info = self._camera_info()
        self.frame_info = self._camera_info()       # the rendering thread's
        self.frames = CameraFrames(self.camera, self._publish_frame,
                                   '%s (%s)' % (self.camera.name, self.camera.image_topic))
        self.last = None           # sim time of the last frame published
        self.hook = server.sim.add_control(robot, self.update, self.camera.sensor_period,
                                           schedule=True, what='camera %s' % spec.name)

    def _camera_info(self):
        k = self.camera.intrinsics()
        info = CameraInfo(width=k.width, height=k.height, distortion_model=k.distortion_model)
        info.D, info.K, info.R, info.P = list(k.D), list(k.K), list(k.R), list(k.P)
        info.header.frame_id = self.frame_id
        return info

    def update(self, time, period):
        if self.frames.failed:
            return
        if not self.camera.plugin_due(time, self.last):
            return
        self.last = time
        if self.image_pub.get_num_connections():
            # rendered beside the loop; fast mode and stepping wait for the image (deterministic)
            wait = self.server.real_time_factor == 0 or self.server.paused
            self.frames.due(time, snapshot(self.world, self.robot, self.link), wait)
        elif self.info_pub.get_num_connections():
            self.info.header.stamp = sim_stamp(time)
            self.info_pub.publish(self.info)

    def _publish_frame(self, time, data):
        """An image of sim time `time` (the rendering thread), with its camera_info."""
        stamp = sim_stamp(time)
        img = Image(height=self.camera.height, width=self.camera.width,
                    encoding=self.camera.encoding, step=self.camera.step, data=data)
        img.header.stamp, img.header.frame_id = stamp, self.frame_id
        try:
            self.image_pub.publish(img)
            if self.info_pub.get_num_connections():
                self.frame_info.header.stamp = stamp
                self.info_pub.publish(self.frame_info)
        except rospy.ROSException:
            if not rospy.is_shutdown():     # (a frame out while the node shuts down: dropped)
                raise

    def shutdown(self):
        self.sim.remove_hook(self.hook)
        self.frames.close()
        self.image_pub.unregister()
        self.info_pub.unregister()


def attach_plugins(server, robot):
    """The plugin objects for a freshly spawned robot (its gazebo tags already parsed)."""
    plugins = []
    try:
        if robot.gazebo.control is not None:
            plugins.append(RosControlPlugin(server, robot))
        for spec in robot.gazebo.imus:
            plugins.append(ImuPlugin(server, robot, spec))
        for spec in robot.gazebo.p3ds:
            plugins.append(P3dPlugin(server, robot, spec))
        for spec in robot.gazebo.cameras:
            plugins.append(CameraPlugin(server, robot, spec))
        plugins += attach_more(server, robot)
    except Exception:
        for plugin in plugins:
            plugin.shutdown()
        raise
    return plugins
