"""The measurements behind config/sim.yaml and config/gait/walk.yaml, written as docs/tuning.md.

    python3 -m my_gurdy_description.bench.tuning [--quick] [--out docs/tuning.md]

Simulator: the feet's contact at rest, then the course's hop (the joint mover's init and 15 hops,
bench/rig.py) for angle changes 0.2 .. 0.7 under the configuration of config/sim.yaml and under
each alternative tried (one value changed at a time). Walking: the walking benchmark
(bench/walk.py) on the yaw_joints model and the base model's turning, with config/gait/walk.yaml
as it is. ROS-free, the real simulation; one run gives every figure of the document.
"""
import argparse
import copy
import datetime
import logging
import sys

from ..resources import resource
from ..sim.params import sim_params
from .rig import GurdyRig, hop_session, standing_drift
from ..sim.world import World
from . import walk as bench_walk

# (label, {section: {key: value}}) changed from config/sim.yaml, one at a time
VARIANTS = (
    ('config/sim.yaml', {}),
    ('faithful: joints.default_friction_share 0', {'joints': {'default_friction_share': 0.0}}),
    ('joints.default_friction_share 0.1', {'joints': {'default_friction_share': 0.1}}),
    ('physics.solver_iterations 20', {'physics': {'solver_iterations': 20}}),
    ('physics.solver_iterations 100', {'physics': {'solver_iterations': 100}}),
    ('contact.friction_anchor false', {'contact': {'friction_anchor': False}}),
    ('link_defaults.apply_kp_kd true', {'link_defaults': {'apply_kp_kd': True}}),
    ('physics.time_step 0.0005', {'physics': {'time_step': 0.0005}}),
    ('limits.max_joint_velocity 20', {'limits': {'max_joint_velocity': 20.0}}),
)
QUICK_VARIANTS = 3
UPRIGHT_GOAL = 0.95          # share of the time with tilt < 30 deg
STANDING = 120.0             # s sim standing still, for the drift per 10 min
MOVE_GOAL = 0.5              # s sim per move

HEADER = '''# Tuning measurements

The figures behind the values of `config/sim.yaml` (the simulator) and `config/gait/walk.yaml`
(walking), from one run of `python3 -m my_gurdy_description.bench.tuning{quick}` ({date}).
The YAML files keep each value with one line of why; this page keeps the measurements.

'''

SIM_TEXT = '''## Simulator (config/sim.yaml)

Every value is Gazebo's default, or the pybullet setting that reproduces it, with two exceptions:
`joints.default_friction_share`, a Coulomb friction in every joint whose URDF has no `<dynamics>`
(a zero-velocity motor whose max torque is this share of the joint's effort limit, standing in for
the servo friction the course's URDF leaves out: 5 % of Gurdy's 1 N m is 0.05 N m; a URDF's own
`<dynamics friction>` wins where given); and `contact.friction_anchor`, bullet's static friction
(no ODE setting: ODE's feet do not creep), without which a standing Gurdy turns (the table).

Contacts: ODE combines two surfaces' friction with min(), pybullet multiplies (and caps at 10), so
the ground gets friction 1 and each link min(link mu, ground mu). Stiffness and damping combine as
in ODE (series stiffness, summed damping; contact ERP/CFM from dt kp and kd by ODE's mapping), so
Gurdy's soft feet (kp 1000, kd 1000) are a spring-damper: at rest each carries a third of the
weight and sinks F / kp, approached with a time constant of about kd / kp = 1 s.

'''

HOP_TEXT = '''
The course's hop: the joint mover's init and {hops} hops (config/gait/hop.yaml, moves handed over
every 0.2 s as the course's script checks), the course's controllers (p 3, i 1, d 0), angle change
c = {changes}: one session each. A session is good when the tilt stays under 30 deg at least
{goal:.0f} % of the time and it does not end upside down; the slowest move of all sessions is given
(the goal: {move_goal} s). Standing: Gurdy standing still {standing:.0f} s sim with its joints held
at 0, its yaw and horizontal drift scaled to 10 min (the goals: 0.5 deg and 5 mm). Bullet's
friction works on velocities only, so without its friction anchor (`contact.friction_anchor`:
stiction, contact points held where they touched) the feet creep under the joints' jitter and a
standing Gurdy turns by degrees per 10 min.

| configuration | good sessions | slowest move (s) | worst upright share | standing drift per 10 min (yaw, position) |
|---|---|---|---|---|
'''

WALK_TEXT = '''
## Walking (config/gait/walk.yaml)

The walking controller on the yaw_joints model (what gurdy_walk.launch starts) at 0.01, 0.02,
0.03 m/s and its max speed in 8 directions for {seconds:.0f} s sim each from a settled stand, and
turning on the spot at +-angular/z/max_velocity (`python3 -m my_gurdy_description.bench.walk`):

```
{yaw}
```

The base model (hip pitch and knee only) turning on the spot with base_turn
(`python3 -m my_gurdy_description.bench.walk --base-model`): its wave gait slips and yaws when
asked to walk; it turns both ways closed-loop.

```
{base}
```

Values tried before these (each with bench/walk.py on the changed walk.yaml):

- yaw_gait period / swing_share: 1.0 / 0.3 leaves 0.033 s with all feet down between two swings;
  the body then sometimes tips over the two stance feet (2 of 48 30-s walks: 16 directions x 3
  gait phases); 0.9 / 0.27 (0.057 s) tipped none. 1.0 / 0.25 walks slower (0.028 m/s at worst);
  0.85 / 0.25 walked +x 15-20 deg to the left in its first 6 s.
- yaw_gait shift: less walks slower, more tips over (0.0225: 1 of 48 walks at max speed). Walking
  slowly the stance feet stay near their neutral spots and 0.02 tipped Gurdy over them (0.01 and
  0.02 m/s, 8 directions each: 2 of 16 30-s walks fell, tilts up to 42 deg); 0.015 tipped none
  (14 deg at most) but reached only 0.027-0.031 m/s at 0.04 commanded, hence slow_shift 0.015
  growing to shift 0.02 at shift_speed 0.05 m/s (32 of 32 walks at 0.01-0.04 m/s within 20 %).
- yaw_gait velocity loop: the open-loop gait reached 27-70 % of a commanded 0.03 m/s through ROS
  with the course off by up to 55 deg; the integral (velocity_gain 0.5 / s over velocity_window
  1.8 s, two periods: the body's speed pulses with the steps) brings the 30-s mean within 15 %.
- yaw_gait turn shift: with the wave in the turn's sense the two stance feet are 0.0035 m nearer
  the body centre than walking, so the walking shift tips Gurdy over (0.02: 7 of 24 turns from
  different gait phases fell, 0.0185: 4, 0.0175: none). The walking period and swing share turn
  clockwise at only 0.14..0.22 rad/s; against the wave the turn is slow (+0.2 rad/s at +0.5).
- yaw_gait stand: the hips stop at the horizontal (-1.55), so with the course's stand (0.085,
  0.069) a foot cannot reach further out; at 0.09 below base_link a foot reaches 0.02..0.11 m
  from the head's axis, 0.07 below (lifted) up to 0.125 m.
- base_turn stride: open loop at period 0.45, 0.038..0.045 turn +0.67..+1.04 and -0.49..-0.73
  rad/s; 0.03, or period 0.5, does not turn clockwise. base_turn period: closed loop at +-0.3
  rad/s for 6 s from 4 start phases, the slowest clockwise turn is 1.57 rad at 0.42 (0.45: 1.16),
  counter-clockwise 1.73.
'''


def variant_params(changes):
    params = copy.deepcopy(sim_params())
    for section, values in changes.items():
        params[section].update(values)
    return params


def contact_at_rest(seconds=8.0):
    """(mean foot depth m, expected weight / 3 / kp m) after `seconds` of standing."""
    import pybullet as p
    rig = GurdyRig()
    try:
        rig.run(seconds)
        contacts = p.getContactPoints(rig.robot.body_id, rig.world.ground_id,
                                      physicsClientId=rig.world.client)
        depth = -sum(c[8] for c in contacts) / len(contacts)
        weight = sum(c[9] for c in contacts)
        return depth, weight / 3 / 1000.0
    finally:
        rig.close()


def hop_row(label, changes, cs, hops, standing=STANDING):
    good, slowest, worst = 0, 0.0, 1.0
    for c in cs:
        rig_world = World(params=variant_params(changes))
        init, moves, upright, flipped, _ = hop_session(hops, change=c, world=rig_world)
        slowest = max([slowest] + [m.duration for m in init + moves])
        worst = min(worst, upright)
        good += upright >= UPRIGHT_GOAL and not flipped
    creep, _, _, yaw = standing_drift(standing, world=World(params=variant_params(changes)))
    per10 = 600.0 / standing
    return '| %s | %d/%d | %.2f | %.0f %% | %.2f deg, %.2f mm |' % (
        label, good, len(cs), slowest, 100 * worst, abs(yaw) * per10, creep * per10)


def build_parser():
    parser = argparse.ArgumentParser(
        prog='python3 -m my_gurdy_description.bench.tuning',
        description='Measure what config/sim.yaml and config/gait/walk.yaml are tuned for and '
                    'write the figures as a Markdown page (docs/tuning.md).')
    parser.add_argument('--quick', action='store_true',
                        help='Fewer configurations, angle changes and seconds (a smoke run).')
    parser.add_argument('--out', default=resource('docs', 'tuning.md'),
                        help='The page to write (default: docs/tuning.md of the package).')
    return parser


def main(argv=None):
    args = build_parser().parse_args(argv)
    logging.basicConfig(level=logging.ERROR)
    steps = 3 if args.quick else 11
    cs = [round(0.2 + 0.5 * k / (steps - 1), 3) for k in range(steps)]
    hops = 5 if args.quick else 15
    variants = VARIANTS[:QUICK_VARIANTS] if args.quick else VARIANTS
    seconds = 5.0 if args.quick else 30.0
    parts = [HEADER.format(quick=' --quick' if args.quick else '',
                           date=datetime.date.today().isoformat()), SIM_TEXT]
    depth, expected = contact_at_rest()
    parts.append('Measured at rest (8 s): mean foot depth %.3f mm, weight / 3 / kp = %.3f mm.\n'
                 % (1000 * depth, 1000 * expected))
    parts.append(HOP_TEXT.format(hops=hops, changes=', '.join('%g' % c for c in cs),
                                 goal=100 * UPRIGHT_GOAL, move_goal=MOVE_GOAL,
                                 standing=STANDING))
    for label, changes in variants:
        row = hop_row(label, changes, cs, hops)
        print(row, flush=True)
        parts.append(row + '\n')
    yaw_walks, yaw_turns, top = bench_walk.run_bench(seconds)
    _, base_turns, _ = bench_walk.run_bench(seconds, yaw_joints=False)
    parts.append(WALK_TEXT.format(
        seconds=seconds, yaw='\n'.join(bench_walk.summary(yaw_walks, yaw_turns, top)),
        base='\n'.join(bench_walk.report_turns(base_turns))))
    text = ''.join(parts)
    with open(args.out, 'w', encoding='utf-8') as f:
        f.write(text)
    print('wrote %s' % args.out)
    return 0


if __name__ == '__main__':
    sys.exit(main())
