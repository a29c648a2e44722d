"""An IMU with GazeboRosIMU's semantics (gazebo_plugins/src/gazebo_ros_imu.cpp), ROS-free.

Upstream (libgazebo_ros_imu.so), at each update (every `updateRate` Hz; 0 = every step):
  rot   = rpyOffset_quaternion * body world orientation            -> orientation
  accel = (v_world - v_world_at_last_update) / (t - t_last_update)  (finite difference, no gravity:
          ~0 at rest)
  angular_velocity    = rot.RotateVector(w_world + noise)
  linear_acceleration = rot.RotateVector(accel + noise)
  covariances: gaussianNoise^2 on the three diagonals (orientation, rates, acceleration);
  orientation carries no noise; xyzOffset moves only the (unpublished) position.
Note `RotateVector` applies the orientation itself (body -> world), not its inverse: upstream's
vectors are R(q)·v_world, which equals the world-frame value when the body is level at zero yaw
and is neither the world nor the body frame otherwise. We reproduce it exactly.

`rep145=True` gives libgazebo_ros_imu_sensor.so / REP 145 behaviour instead: angular velocity in
the body frame (R^T·w_world) and the specific force in the body frame, gravity included
(R^T·(a_world - g): +9.8 on the body's up axis at rest). Orientation stays the world one.

Clean values are computed first (`measure`), noise is applied separately (`add_noise`) from a
seeded RNG (`random.Random(seed)`, Box-Muller gauss), so runs are reproducible.
"""
import math
import random
from typing import NamedTuple, Tuple

from .. import sim_math
from ..errors import GurdyError
from ..timing import period_of_rate

Vec3 = Tuple[float, float, float]


class ImuReading(NamedTuple):
    """sensor_msgs/Imu contents (covariances row-major 3x3)."""
    stamp: float
    frame_id: str
    orientation: Tuple[float, float, float, float]    # x, y, z, w
    angular_velocity: Vec3
    linear_acceleration: Vec3
    orientation_covariance: Tuple[float, ...]
    angular_velocity_covariance: Tuple[float, ...]
    linear_acceleration_covariance: Tuple[float, ...]


def _diag(value):
    return (value, 0.0, 0.0, 0.0, value, 0.0, 0.0, 0.0, value)


class Imu:
    """GazeboRosIMU (or, with rep145, a REP 145 IMU) on one body of a robot.

    update_rate Hz -> `update_period` s (0 = every step); any rate is taken: libgazebo_ros_imu.so
    throttles by elapsed time (`sensor_schedule` False), the REP 145 sensor plugin updates with
    its <sensor> (Sensor.cc due times, `sensor_schedule` True); see timing.py. `start(time, state)`
    sets the finite-difference origin (upstream: at
    plugin load); `update(time, state)` returns an ImuReading; state = (orientation xyzw,
    world angular velocity, world linear velocity) of the body, as Robot.imu_body_state gives.
    """

    def __init__(self, body_name, time_step, frame_name='', update_rate=0.0, gaussian_noise=0.0,
                 rpy_offset=(0.0, 0.0, 0.0), gravity=(0.0, 0.0, -9.8), rep145=False, seed=0):
        if not body_name:
            raise GurdyError('IMU: bodyName is required')
        if not (gaussian_noise >= 0 and math.isfinite(gaussian_noise)):
            raise GurdyError('IMU: gaussianNoise must be >= 0, got %r' % (gaussian_noise,))
        self.body_name = body_name
        self.frame_name = frame_name or body_name
        self.time_step = time_step
        self.update_rate = float(update_rate)
        self.update_period = period_of_rate(self.update_rate, 'IMU %s update' % body_name)
        self.sensor_schedule = bool(rep145)
        self.gaussian_noise = float(gaussian_noise)
        self.offset_q = sim_math.quaternion_from_rpy(*rpy_offset)
        self.gravity = tuple(gravity)
        self.rep145 = bool(rep145)
        self.seed = seed
        cov = self.gaussian_noise ** 2
        self._cov = _diag(cov)
        self.start(0.0, ((0.0, 0.0, 0.0, 1.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)))

    @classmethod
    def from_plugin(cls, plugin, time_step, gravity=(0.0, 0.0, -9.8), seed=0):
        """From a gazebo_plugins.ImuConfig record."""
        return cls(plugin.body_name, time_step, frame_name=plugin.frame_name,
                   update_rate=plugin.update_rate, gaussian_noise=plugin.gaussian_noise,
                   rpy_offset=plugin.rpy_offset, gravity=gravity, rep145=plugin.rep145,
                   seed=seed)

    def start(self, time, state):
        """Restart: finite-difference origin at (time, state), RNG reseeded."""
        self._last_time = time
        self._last_v = tuple(state[2])
        self._accel = (0.0, 0.0, 0.0)
        self._rng = random.Random(self.seed)

    def measure(self, time, state) -> ImuReading:
        """The clean (noise-free) reading for the body state at `time`."""
        q_body, w_world, v_world = state
        q = sim_math.quaternion_multiply(self.offset_q, q_body)
        n = math.sqrt(sum(c * c for c in q))
        q = tuple(c / n for c in q)
        dt = time - self._last_time
        if dt != 0:
            self._accel = tuple((v - lv) / dt for v, lv in zip(v_world, self._last_v))
            self._last_v = tuple(v_world)
            self._last_time = time
        if self.rep145:
            inv = sim_math.quaternion_conjugate(q)
            w = sim_math.rotate(inv, w_world)
            a = sim_math.rotate(inv, tuple(a - g for a, g in zip(self._accel, self.gravity)))
        else:
            w = sim_math.rotate(q, w_world)
            a = sim_math.rotate(q, self._accel)
        return ImuReading(time, self.frame_name, q, w, a, self._cov, self._cov, self._cov)

    def add_noise(self, reading) -> ImuReading:
        """The reading with gaussianNoise added to the rates and accelerations (upstream adds
        it before the rotation; for isotropic noise that is the same distribution, here it is
        rotated the same way so the sequence matches upstream's structure)."""
        sigma = self.gaussian_noise
        if sigma == 0:
            return reading
        gauss = self._rng.gauss
        q = reading.orientation
        if self.rep145:
            rot = sim_math.quaternion_conjugate(q)
        else:
            rot = q
        nw = sim_math.rotate(rot, (gauss(0, sigma), gauss(0, sigma), gauss(0, sigma)))
        na = sim_math.rotate(rot, (gauss(0, sigma), gauss(0, sigma), gauss(0, sigma)))
        return reading._replace(
            angular_velocity=tuple(c + e for c, e in zip(reading.angular_velocity, nw)),
            linear_acceleration=tuple(c + e for c, e in zip(reading.linear_acceleration, na)))

    def update(self, time, state) -> ImuReading:
        """measure() then add_noise()."""
        return self.add_noise(self.measure(time, state))
