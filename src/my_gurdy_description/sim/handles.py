"""The sensor handles of a simulated robot's hardware interface (control/hardware.py), filled
from the physics in read() while a controller uses them.

IMU handles: one per IMU plugin of the URDF (named as the plugin), on its body: world
orientation, body-frame angular velocity and specific force (finite difference of the body's
world velocity between two reads, minus gravity, rotated into the body: +9.8 up at rest), as
ros_control's ImuSensorHandle carries them (REP 145). Base state: 'base', the root link's pose and
twist (world frame).
"""
from .. import sim_math
from ..control.hardware import BaseStateData, ImuSensorData

BASE_STATE = 'base'


class SensorReader:
    """Creates a robot's sensor handles in its hardware interface and fills the active ones."""

    def __init__(self, robot, hw):
        self.robot = robot
        for spec in robot.gazebo.imus:
            hw.imu_sensors[spec.name] = ImuSensorData(spec.name, spec.frame_name or spec.body_name,
                                                      spec.body_name)
        hw.base_states[BASE_STATE] = BaseStateData(BASE_STATE)
        self.imus = list(hw.imu_sensors.values())
        self.bases = list(hw.base_states.values())
        self._last = {}          # imu name -> (time, world linear velocity)

    def reset(self):
        self._last.clear()

    def read(self):
        robot = self.robot
        for base in self.bases:
            if base.active:
                pos, q = robot.base_pose()
                lin, ang = robot.base_twist()
                base.position, base.orientation = pos, q
                base.linear_velocity, base.angular_velocity = lin, ang
        for imu in self.imus:
            if imu.active:
                self._read_imu(imu)

    def _read_imu(self, imu):
        robot = self.robot
        _, q, lin, ang = robot.link_state(imu.body or robot.parsed.root_link)
        time = robot.world.time
        last_time, last_lin = self._last.get(imu.name, (None, lin))
        dt = None if last_time is None else time - last_time
        accel = (0.0, 0.0, 0.0) if not dt else tuple((a - b) / dt for a, b in zip(lin, last_lin))
        self._last[imu.name] = (time, lin)
        inv = sim_math.quaternion_conjugate(q)
        gravity = robot.world.gravity
        imu.orientation = q
        imu.angular_velocity = sim_math.rotate(inv, ang)
        imu.linear_acceleration = sim_math.rotate(inv, tuple(a - g for a, g in zip(accel, gravity)))
