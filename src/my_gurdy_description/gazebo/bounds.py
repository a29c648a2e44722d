"""The bounds of every service field that can break the physics (ROS-free), and their check.

A value outside its bound is refused with one line naming the field, the bound and the value
(`success: false`, nothing changed); the physics guard (sim/guard.py) stays as the second line
for what gets through. The README's table "Bounds of the services' values" gives each bound and
its reason; keep the two together.
"""
import math

from ..errors import GurdyError

FORCE_MAX = 1e6          # N: apply_body_wrench force (lifts 100 t; far beyond any robot here)
TORQUE_MAX = 1e6         # N m: apply_body_wrench torque, apply_joint_effort effort
POINT_MAX = 1e3          # m: apply_body_wrench reference_point (then |point x force| <= 1e9)
# rad/s (m/s): set_joint_properties vel. Bullet clamps every joint's speed there anyway
# (btMultiBody's m_maxCoordinateVelocity, 100), so a larger target only loads the motor.
JOINT_VEL_MAX = 100.0
JOINT_FMAX_MAX = 1e6     # N m (N): set_joint_properties fmax, the motor's most effort
# N m s/rad: set_joint_properties damping. Bullet's joint damping at a 1 ms step holds Gurdy
# still at 100 and throws it (base 900 m away in 1 s) at 200: python3 -m
# my_gurdy_description.gazebo.bounds prints the run.
JOINT_DAMPING_MAX = 100.0
JOINT_STOP_MAX = 1e6     # rad (m): set_joint_properties hiStop, loStop
GRAVITY_MAX = 1000.0     # m/s^2 per axis: set_physics_properties gravity (100 g)
# s: set_physics_properties time_step (and ~time_step, the world file's). The loop steps Gurdy
# with its controllers at ~15 000 steps/s here (python3 -m my_gurdy_description.bench.stepping:
# 14 925, 67 us a step; 123 us with the harness on a loaded machine), so at 0.2 ms (5 000 steps
# per sim second) it keeps real time with room for the server's topics; 1e-9 ran at a real-time
# factor of 1e-6.
MIN_TIME_STEP = 0.0002
MAX_TIME_STEP = 0.1      # s: beyond this nothing here stays stable (Gazebo has no bound)


def check(field, value, bound, low=None):
    """GurdyError unless value is finite and within [low, bound] (low default -bound)."""
    low = -bound if low is None else low
    if not math.isfinite(value) or not low <= value <= bound:
        raise GurdyError('%s must be in [%g, %g], got %r' % (field, low, bound, value))


def check_norm(field, vector, bound):
    """GurdyError unless the vector's length is finite and at most `bound`."""
    if not math.hypot(*vector) <= bound:      # NaN compares false
        raise GurdyError('|%s| must be <= %g, got %s' % (field, bound,
                                                        ' '.join('%g' % v for v in vector)))


def check_time_step(field, value):
    check(field, value, MAX_TIME_STEP, low=MIN_TIME_STEP)


def damping_run(values=(100.0, 200.0), seconds=1.0):
    """[(damping, base distance from its start in m)] of Gurdy standing with every joint's
    damping at each value."""
    import pybullet as p
    from ..resources import resource
    from ..sim.harness import Harness
    from ..resources import gurdy_urdf_text
    rows = []
    with Harness(gurdy_urdf_text()) as h:
        h.load_params(resource('config', 'gurdy_control.yaml'))
        h.start('joint_state_controller')
        for value in values:
            h.reset_simulation()
            robot = h.robot
            start = robot.base_pose()[0]
            for index in robot.joint_index.values():
                p.changeDynamics(robot.body_id, index, jointDamping=value,
                                 physicsClientId=robot.client)
            h.run(seconds)
            rows.append((value, math.dist(start, robot.base_pose()[0])))
    return rows


if __name__ == '__main__':
    for damping, moved in damping_run():
        print('joint damping %g N m s/rad: Gurdy moved %.4f m in 1 s' % (damping, moved))
