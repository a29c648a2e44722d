"""Domain randomisation of one robot in a World, drawn from a seeded numpy Generator.

`sample(rng, ranges, links, time_step)` draws, in this order, one friction factor, one motor
strength factor, the latency (whole physics steps) and one mass factor per link (the robot's
link_index order), each uniform in its [low, high] of config/rl/walk.yaml's `randomisation`.
`apply(robot, controllers, nominal, draw)` puts them into the world after a reset (which rebuilds
every body from its URDF, so nothing of an earlier draw is left):
  friction        every link's contact friction (pybullet lateralFriction) x factor
  mass            each link's mass and inertia diagonal x its factor (the centre of mass stays)
  motor_strength  every position controller's PID gains (p, i, d, i_clamp) x factor and the joint's
                  effort limit (gazebo_ros_control's saturation) x factor: torque x factor
  latency         the env holds the previous targets this many physics steps into each step
"""
import pybullet as p

from ..control import bank as control_bank


def sample(rng, ranges, links, time_step):
    """{'friction', 'motor_strength', 'latency_steps', 'mass': {link: factor}} (see above)."""
    def uniform(key):
        lo, hi = ranges[key]
        return float(rng.uniform(lo, hi))
    friction = uniform('friction')
    strength = uniform('motor_strength')
    lo, hi = ranges['latency']
    latency = int(round(float(rng.uniform(lo, hi)) / time_step))
    lo, hi = ranges['mass']
    masses = rng.uniform(lo, hi, size=len(links))
    return {'friction': friction, 'motor_strength': strength, 'latency_steps': latency,
            'mass': {link: float(m) for link, m in zip(links, masses)}}


def nominal(robot, controllers):
    """What apply() scales: gains and effort limits (read once, before any draw)."""
    cols = robot.hw.bank_columns
    J = robot.world.bank.J
    return {'gains': [c.pid.gains for c in controllers],
            'effort_limit': {c.joint.name: float(J[control_bank.J_EFFORT_LIMIT,
                                                   cols.column[c.joint.name]])
                             for c in controllers}}


def apply(robot, controllers, nominal_values, draw):
    """Put a draw into the world (right after a reset; see the module docstring)."""
    cid, body = robot.client, robot.body_id
    f = draw['friction']
    for link, index in robot.link_index.items():
        info = p.getDynamicsInfo(body, index, physicsClientId=cid)
        m = draw['mass'][link]
        p.changeDynamics(body, index, lateralFriction=info[1] * f, mass=info[0] * m,
                         localInertiaDiagonal=[v * m for v in info[2]], physicsClientId=cid)
    s = draw['motor_strength']
    cols = robot.hw.bank_columns
    J = robot.world.bank.J
    for c, g in zip(controllers, nominal_values['gains']):
        c.pid.set_gains(g.p * s, g.i * s, g.d * s, g.i_max * s, g.i_min * s, g.antiwindup)
        J[control_bank.J_EFFORT_LIMIT, cols.column[c.joint.name]] = \
            nominal_values['effort_limit'][c.joint.name] * s


def ranges_hold(draw, ranges, time_step):
    """Whether every value of a draw lies in its range (the tests' and a user's check)."""
    def inside(v, key):
        lo, hi = ranges[key]
        return lo <= v <= hi
    lat = draw['latency_steps'] * time_step
    lo, hi = ranges['latency']
    return (inside(draw['friction'], 'friction') and inside(draw['motor_strength'],
                                                             'motor_strength')
            and lo - time_step / 2 <= lat <= hi + time_step / 2
            and all(inside(m, 'mass') for m in draw['mass'].values()))

