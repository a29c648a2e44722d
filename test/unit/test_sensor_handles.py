"""The hardware interface's sensor handles (control/hardware.py, sim/handles.py) on the real
simulation: the IMU handle (as ros_control's ImuSensorHandle: world orientation, body-frame rates
and specific force, gravity included) and the base state handle, read in the control loop."""
import math

import pytest

from my_gurdy_description import sim_math
from my_gurdy_description.errors import GurdyError
from my_gurdy_description.sim.harness import Harness
from my_gurdy_description.resources import gurdy_urdf_text


@pytest.fixture(scope='module')
def harness():
    h = Harness(gurdy_urdf_text())
    yield h
    h.close()


def test_the_robot_has_its_imu_and_base_state(harness):
    hw = harness.robot.hw
    assert list(hw.imu_sensors) == ['gazebo_ros_imu_controller']
    imu = hw.imu_sensor()
    assert (imu.name, imu.frame_id, imu.body) == ('gazebo_ros_imu_controller', 'base_link',
                                                  'base_link')
    assert hw.imu_sensor('gazebo_ros_imu_controller') is imu and imu.active
    assert hw.base_state().name == 'base'
    with pytest.raises(GurdyError, match=r"Could not find resource 'nope' in "
                       r"'hardware_interface::ImuSensorInterface'\."):
        hw.imu_sensor('nope')


def test_imu_at_rest_and_tilted(harness):
    hw = harness.robot.hw
    imu, base = hw.imu_sensor(), hw.base_state()
    harness.run(1.0)                           # standing still
    hw.read()
    imu.linear_acceleration
    harness.step(20)
    hw.read()
    assert imu.orientation == pytest.approx(harness.robot.base_pose()[1], abs=1e-12)
    assert imu.linear_acceleration == pytest.approx((0.0, 0.0, 9.8), abs=0.05)
    assert imu.angular_velocity == pytest.approx((0.0, 0.0, 0.0), abs=0.01)
    assert base.position == pytest.approx(harness.robot.base_pose()[0], abs=1e-12)
    harness.robot.set_base_pose((0.0, 0.0, 0.5), (math.radians(30), 0.0, 0.0))
    harness.robot.set_base_twist((0, 0, 0), (0.0, 0.0, 0.4))
    hw.read()
    assert math.degrees(sim_math.tilt_from_quaternion(imu.orientation)) == pytest.approx(30.0)
    w = imu.angular_velocity                   # world z seen from a body rolled by 30 deg
    assert w == pytest.approx((0.0, 0.4 * math.sin(math.radians(30)),
                               0.4 * math.cos(math.radians(30))), abs=1e-6)
    assert base.position[2] == pytest.approx(0.5)
    assert base.angular_velocity == pytest.approx((0.0, 0.0, 0.4))


def test_values_are_read_once_per_hardware_read(harness):
    hw = harness.robot.hw
    base = hw.base_state()
    hw.read()
    first = base.position
    harness.robot.set_base_pose((0.1, 0.2, 0.3), (0, 0, 0))
    assert base.position == first              # the reading of this control period
    hw.read()
    assert base.position == pytest.approx((0.1, 0.2, 0.3))
