"""An in-memory robot for running the controller stack without the simulator (tests, dry runs).

Each joint is a unit inertia with viscous damping, integrated by write(): effort joints
accelerate by (command - damping*velocity) / inertia, position joints jump to the target and
velocity joints take it. No limits are enforced: that is the simulator's job.
"""
from my_gurdy_description.control.hardware import INTERFACES, JointData, RobotHW

INERTIA = 0.01    # kg m^2
DAMPING = 0.1     # N m s / rad


class FakeRobotHW(RobotHW):
    """RobotHW whose write() integrates a toy joint model over `dt` seconds."""

    def __init__(self, joints, dt=0.001):
        super().__init__(joints)
        self.dt = dt

    @classmethod
    def from_urdf(cls, model, dt=0.001):
        """The transmission-driven joints of a description.urdf_model.Model, with URDF limits."""
        joints = []
        for name in model.actuated_joints():
            joint = model.joints[name]
            ifaces = model.transmission_for(name).joints[0].hardware_interfaces
            limit = joint.limit
            kw = dict(lower=limit.lower, upper=limit.upper, effort_limit=limit.effort,
                      velocity_limit=limit.velocity) if limit and joint.type != 'continuous' else {}
            joints.append(JointData(name, joint.type, interface=INTERFACES.get(ifaces[0]), **kw))
        return cls(joints, dt)

    def write(self):
        dt = self.dt
        for j in self.joints.values():
            if j.interface == 'effort':
                j.effort = j.command
                j.velocity += (j.command - DAMPING * j.velocity) / INERTIA * dt
                j.position += j.velocity * dt
            elif j.interface == 'position':
                j.velocity = (j.command - j.position) / dt
                j.position = j.command
            elif j.interface == 'velocity':
                j.velocity = j.command
                j.position += j.velocity * dt
