"""sensors.imu: GazeboRosIMU semantics (frames, finite-difference acceleration without gravity,
rpyOffset, noise, covariances, rate) and the REP 145 option; with real pybullet at the end."""
import math

import pytest

from my_gurdy_description import sim_math
from my_gurdy_description.errors import GurdyError
from my_gurdy_description.sensors.imu import Imu
from my_gurdy_description.bench.rig import GurdyRig

from repo_paths import COURSE_FIXTURE

Q0 = (0.0, 0.0, 0.0, 1.0)
YAW90 = sim_math.quaternion_from_rpy(0, 0, math.pi / 2)


def test_rate_to_steps():
    assert Imu('b', 0.001, update_rate=10.0).update_period == pytest.approx(0.1)
    assert Imu('b', 0.001, update_rate=0).update_period == 0.0
    assert Imu('b', 0.001, update_rate=3.0).update_period == pytest.approx(1 / 3.0)  # any rate
    with pytest.raises(GurdyError, match='rate must be >= 0'):
        Imu('b', 0.001, update_rate=-3.0)
    with pytest.raises(GurdyError, match='bodyName is required'):
        Imu('', 0.001)


def test_acceleration_is_the_finite_difference_without_gravity():
    imu = Imu('b', 0.001, update_rate=10.0)
    imu.start(0.0, (Q0, (0, 0, 0), (1.0, 0, 0)))
    r = imu.update(0.1, (Q0, (0, 0, 0), (1.5, 0, -0.2)))
    assert r.linear_acceleration == pytest.approx((5.0, 0.0, -2.0))
    r = imu.update(0.2, (Q0, (0, 0, 0), (1.5, 0, -0.2)))
    assert r.linear_acceleration == pytest.approx((0.0, 0.0, 0.0))     # at rest: ~0, no g
    assert r.stamp == 0.2 and r.frame_id == 'b'


def test_upstream_rotates_by_the_orientation_not_its_inverse():
    """gazebo_ros_imu.cpp: angular_velocity = rot.RotateVector(w_world): R(q) w, not R^T w."""
    imu = Imu('b', 0.001)
    r = imu.update(0.001, (YAW90, (1.0, 0.0, 0.0), (0, 0, 0)))
    assert r.angular_velocity == pytest.approx((0.0, 1.0, 0.0))
    assert r.orientation == pytest.approx(YAW90)
    rep = Imu('b', 0.001, rep145=True)
    r = rep.update(0.001, (YAW90, (1.0, 0.0, 0.0), (0, 0, 0)))
    assert r.angular_velocity == pytest.approx((0.0, -1.0, 0.0))        # the body frame


def test_rep145_includes_gravity_in_the_body_frame():
    rep = Imu('b', 0.001, rep145=True)
    rep.start(0.0, (Q0, (0, 0, 0), (0, 0, 0)))
    assert rep.update(0.001, (Q0, (0, 0, 0), (0, 0, 0))).linear_acceleration == pytest.approx(
        (0, 0, 9.8))
    rolled = sim_math.quaternion_from_rpy(math.pi / 2, 0, 0)
    assert rep.update(0.002, (rolled, (0, 0, 0), (0, 0, 0))).linear_acceleration == \
        pytest.approx((0, 9.8, 0), abs=1e-9)


def test_rpy_offset_is_applied_before_the_body_rotation():
    imu = Imu('b', 0.001, rpy_offset=(0, 0, math.pi / 2))
    r = imu.update(0.001, (sim_math.quaternion_from_rpy(0.3, 0, 0), (0, 0, 0), (0, 0, 0)))
    expected = sim_math.quaternion_multiply(YAW90, sim_math.quaternion_from_rpy(0.3, 0, 0))
    assert r.orientation == pytest.approx(expected)


def test_noise_is_seeded_and_separate_from_the_clean_value():
    state = (Q0, (0.1, 0.2, 0.3), (0, 0, 0))
    a = Imu('b', 0.001, gaussian_noise=0.05, seed=7)
    b = Imu('b', 0.001, gaussian_noise=0.05, seed=7)
    ra = [a.update(k * 0.001, state) for k in range(1, 200)]
    rb = [b.update(k * 0.001, state) for k in range(1, 200)]
    assert ra == rb
    clean = Imu('b', 0.001, gaussian_noise=0.05).measure(0.001, state)
    assert clean.angular_velocity == pytest.approx((0.1, 0.2, 0.3))
    errors = [r.angular_velocity[0] - 0.1 for r in ra]
    sigma = math.sqrt(sum(e * e for e in errors) / len(errors))
    assert 0.035 < sigma < 0.065 and ra[0].orientation == Q0            # no noise on orientation
    assert ra[0].angular_velocity_covariance == pytest.approx(
        (0.0025, 0, 0, 0, 0.0025, 0, 0, 0, 0.0025))
    assert ra[0].orientation_covariance[4] == pytest.approx(0.05 ** 2)


def test_from_the_course_plugin_at_rest_and_following_a_set_pose():
    rig = GurdyRig(urdf_xml=open(COURSE_FIXTURE).read())
    try:
        spec = rig.robot.gazebo.imus[0]
        imu = Imu.from_plugin(spec, rig.world.time_step, gravity=rig.world.gravity)
        readings = []
        rig.sim.add_sensor(rig.robot, imu, lambda t, r: readings.append(r))
        rig.run(1.0)
        assert len(readings) == 10                                        # 10 Hz
        assert [r.stamp for r in readings] == pytest.approx([0.1 * k for k in range(1, 11)])
        last = readings[-1]
        assert last.frame_id == 'base_link'
        assert max(abs(a) for a in last.linear_acceleration) < 0.05      # no gravity at rest
        assert sim_math.tilt_from_quaternion(last.orientation) < math.radians(1)
        # orientation follows a pose set from outside (set_model_state)
        q = sim_math.quaternion_from_rpy(0.4, -0.2, 1.0)
        rig.robot.set_base_pose((0, 0, 1.0), q)
        rig.robot.set_base_twist((0, 0, 0), (0, 0, 0))
        rig.sim.step(100)
        roll, pitch, _ = sim_math.rpy_from_quaternion(readings[-1].orientation)
        assert (roll, pitch) == pytest.approx((0.4, -0.2), abs=0.02)      # 0.1 s of free fall
    finally:
        rig.close()
