"""The sensor handles of a simulated robot's hardware interface (control/hardware.py), filled
from the physics in read() while a controller uses them.

IMU handles: one per IMU plugin of the URDF (named as the plugin), on its body: world
orientation, body-frame angular velocity and specific force (finite difference of the body's
world velocity between two reads, minus gravity, rotated into the body: +9.8 up at rest), as
ros_control's ImuSensorHandle carries them (REP 145); the acceleration is the difference between
two of its reads. Base state: 'base', the root link's pose and twist (world frame).
"""
from .. import sim_math
from ..control.hardware import BaseStateData, ImuSensorData

BASE_STATE = 'base'


class SensorReader:
    """Creates a robot's sensor handles in its hardware interface; read() marks the active ones
    stale, and each is read from the physics on its first access after that."""

    def __init__(self, robot, hw):
        self.robot = robot
        for spec in robot.gazebo.imus:
            imu = ImuSensorData(spec.name, spec.frame_name or spec.body_name, spec.body_name)
            imu.source = self._read_imu
            hw.imu_sensors[spec.name] = imu
        base = BaseStateData(BASE_STATE)
        base.source = self._read_base
        hw.base_states[BASE_STATE] = base
        self.handles = list(hw.imu_sensors.values()) + [base]
        self._last = {}          # imu name -> (time, world linear velocity)

    def reset(self):
        self._last.clear()

    def read(self):
        for handle in self.handles:
            if handle.active:
                handle._stale = True

    def _read_base(self, _handle):
        pos, q = self.robot.base_pose()
        lin, ang = self.robot.base_twist()
        return pos, q, lin, ang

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
        return (q, sim_math.rotate(inv, ang),
                sim_math.rotate(inv, tuple(a - g for a, g in zip(accel, gravity))))
