"""Benchmark: raw pybullet stepping of Gurdy vs the Simulation loop with six position controllers,
and the loop with N robots in one world.

    python3 -m my_gurdy_description.bench.stepping [--steps N] [--repeat R] [--scale]
        [--robots 1,2,4,8,16,32] [--plot build/artifacts/bench_scale.png] [--implicit-damping B]

All in one run and from the same physical state (Gurdy standing, settled, restored with
pybullet.saveState/restoreState before each timing):
  raw     p.stepSimulation() only (no torques: the legs go limp, the contact load differs a bit)
  replay  p.setJointMotorControlArray(TORQUE_CONTROL) with the efforts the loop applied, then
          p.stepSimulation(): bit-for-bit the loop's trajectory, without any Python control
  calls   replay plus p.getJointStates() of the joints every step: the pybullet calls any loop
          that reads and writes the joints every step through pybullet's Python API makes,
          without any Python of its own (the most such a loop could reach)
  loop    Simulation.step(): read -> 6 effort_controllers/JointPositionController (course PID)
          -> saturation/gating -> write -> step
  guard   the loop's state guard (sim/guard.py: non-finite and unphysical states) alone: its
          per-step test plus its state keeping (every SNAPSHOT_EVERY steps), per robot and step,
          and as a share of a loop step
Prints steps/s, sim seconds per wall second and the ratios loop/raw (also in CPU time of the
timing thread, which other processes' load does not stretch) and loop/replay. The three
are timed in turns (raw, replay, loop, raw, ...) and the best of `repeat` turns counts, so a
neighbour's load hits them alike.

--implicit-damping B: the same for Gurdy with damping B and friction 0.01 N m in every joint and
<implicitSpringDamper> (sim/joint_dynamics.py: a motor write per step, the effective inertias every
10 ms), against the plain Gurdy's loop / raw.

--scale: N Gurdys in one World, each with the controller manager the server runs (the 7
controllers of config/gurdy_control.yaml), stepped by one Simulation: aggregate robot-sim-seconds
per wall second, as a share of raw single-robot stepping timed in turns with it; also raw
stepping of the N robots alone (the physics' own scaling) and with each robot's joint read and
torque write per step (the pybullet calls of the loop, no Python of its own). Plot in --plot.
"""
import argparse
import logging
import sys
import time

import pybullet as p

from ..sim.guard import SNAPSHOT_EVERY
from .rig import GurdyRig, with_joint_dynamics
from ..resources import gurdy_urdf_text


def _stepping(cid, state, steps):
    """Raw stepping: restore `state`, then `steps` bare pybullet steps."""
    def run():
        p.restoreState(state, physicsClientId=cid)
        for _ in range(steps):
            p.stepSimulation(physicsClientId=cid)
    return run


def _turns(fns, repeat, cpu=None):
    """Best wall time of each function, timed in turns; with a list `cpu`, also the best CPU
    time of this thread for each (unlike wall time, not stretched by other processes' load)."""
    best = [float('inf')] * len(fns)
    if cpu is not None:
        cpu[:] = [float('inf')] * len(fns)
    for _ in range(repeat):
        for n, fn in enumerate(fns):
            c0, t0 = time.thread_time(), time.perf_counter()
            fn()
            best[n] = min(best[n], time.perf_counter() - t0)
            if cpu is not None:
                cpu[n] = min(cpu[n], time.thread_time() - c0)
    return best


def measure(steps=20000, repeat=3, settle=1.0, urdf_xml=None):
    """{'raw', 'replay', 'loop': steps per wall s; 'raw_cpu', 'loop_cpu': steps per CPU s of
    this thread; 'time_step': dt}."""
    rig = GurdyRig(urdf_xml=urdf_xml)
    try:
        rig.run(settle)
        cid, body, dt = rig.world.client, rig.robot.body_id, rig.world.time_step
        state = p.saveState(physicsClientId=cid)
        hw = rig.robot.hw
        joints = [j for j in rig.robot.joints.values() if j.interface == 'effort']
        idx = [rig.robot.joint_index[j.name] for j in joints]
        efforts = []

        def record(time_, period):
            efforts.append([j.effort for j in joints])   # applied by the previous write()
        hook = rig.sim.add_control(rig.robot, record)
        p.restoreState(state, physicsClientId=cid)
        rig.world.state_set(rig.robot)
        rig.sim.step(steps + 1)
        rig.sim.remove_hook(hook)
        efforts = efforts[1:steps + 1]

        raw = _stepping(cid, state, steps)

        def replaying(read_idx):
            def run():
                p.restoreState(state, physicsClientId=cid)
                for forces in efforts:
                    p.setJointMotorControlArray(body, idx, p.TORQUE_CONTROL, forces=forces,
                                                physicsClientId=cid)
                    p.stepSimulation(physicsClientId=cid)
                    if read_idx:
                        p.getJointStates(body, read_idx, physicsClientId=cid)
            return run
        replay, calls = replaying(None), replaying(hw.read_indices)

        def loop():
            p.restoreState(state, physicsClientId=cid)
            rig.world.state_set(rig.robot)
            rig.sim.step(steps)

        cpu = []
        t_raw, t_replay, t_calls, t_loop = _turns((raw, replay, calls, loop), repeat, cpu)
        guard = rig.sim.guard
        if rig.world.steps % SNAPSHOT_EVERY == 0:
            rig.sim.step(1)                  # a step at which check() only tests

        def checks():
            for _ in range(steps):
                guard.check()

        def keeps():
            for _ in range(steps // SNAPSHOT_EVERY):
                guard.keep(rig.robot)
        t_guard = sum(_turns((checks, keeps), repeat))
        return {'raw': steps / t_raw, 'replay': steps / t_replay, 'calls': steps / t_calls,
                'loop': steps / t_loop, 'raw_cpu': steps / cpu[0], 'calls_cpu': steps / cpu[2],
                'loop_cpu': steps / cpu[3],
                'guard_us': t_guard / steps * 1e6, 'guard_share': t_guard / t_loop,
                'time_step': dt}
    finally:
        rig.close()


def paced_physics(seconds=5.0, real_time_factor=1.0):
    """% of one core (CPU time of this thread) that bare pybullet stepping of a standing Gurdy
    takes paced to real_time_factor by the simulation server's Pacer: the physics' own share at
    real time. A paced loop runs a few steps between two sleeps, each burst on cold caches, so a
    step costs more than in a flat-out loop (measured here: 39 us flat out, 62 us in bursts of
    4), and the sleeps themselves cost CPU; the server pays both, as this does."""
    from ..gazebo.pacing import Pacer
    rig = GurdyRig()
    try:
        rig.run(0.5)
        cid, dt = rig.world.client, rig.world.time_step
        pacer = Pacer(dt, real_time_factor)
        steps = int(seconds * real_time_factor / dt)
        c0, t0 = time.thread_time(), time.perf_counter()
        for _ in range(steps):
            p.stepSimulation(physicsClientId=cid)
            pacer.wait()
        return 100.0 * (time.thread_time() - c0) / (time.perf_counter() - t0)
    finally:
        rig.close()


def _control_params():
    import yaml
    from ..resources import resource
    with open(resource('config', 'gurdy_control.yaml')) as f:
        return yaml.safe_load(f)['gurdy']


def scaled_world(n_robots):
    """(world, sim, robots): n Gurdys standing on a 0.4 m grid in one World, each with a controller
    manager running the controllers of config/gurdy_control.yaml, settled 0.3 s."""
    from ..control.manager import ControllerManager
    from .rig import DEFAULT_SPAWN_Z
    from ..resources import gurdy_urdf_text
    from ..sim.simulation import Simulation
    from ..sim.world import World
    config, urdf = _control_params(), gurdy_urdf_text()
    world = World()
    sim = Simulation(world)
    robots = []
    for n in range(n_robots):
        robot = world.spawn('gurdy%d' % n, urdf, pose=(((n % 6) * 0.4, (n // 6) * 0.4,
                                                        DEFAULT_SPAWN_Z), (0.0, 0.0, 0.0)))
        params = {'/gurdy%d/%s' % (n, name): value for name, value in config.items()}
        manager = ControllerManager(robot.hw, 'gurdy%d' % n, params.get)
        for name in config:
            manager.load(name)
        manager.switch_now(list(config), [], world.time)
        sim.add_control(robot, manager.update)
        robots.append(robot)
    sim.run(0.3)
    return world, sim, robots


def scale(counts=(1, 2, 4, 8, 16, 32), robot_steps=8000, repeat=3):
    """[{'robots', 'loop', 'physics', 'calls', 'raw1'}]: aggregate robot-sim-s per wall s of the
    loop, of raw stepping of the same robots and of that with their pybullet calls, and raw
    single-robot stepping (sim s per wall s), timed in turns per N; `robot_steps` robot-steps per
    timing."""
    rig = GurdyRig()
    rows = []
    try:
        rig.run(1.0)
        cid1, dt = rig.world.client, rig.world.time_step
        state1 = p.saveState(physicsClientId=cid1)
        for n in counts:
            steps = max(100, robot_steps // n)
            world, sim, robots = scaled_world(n)
            try:
                cid = world.client
                state = p.saveState(physicsClientId=cid)

                raw1 = _stepping(cid1, state1, steps * n)
                physics = _stepping(cid, state, steps)
                bodies = [(r.body_id, r.hw.read_indices, r.hw.effort_indices) for r in robots]

                def calls():
                    p.restoreState(state, physicsClientId=cid)
                    for _ in range(steps):
                        for body, read_idx, effort_idx in bodies:
                            p.setJointMotorControlArray(body, effort_idx, p.TORQUE_CONTROL,
                                                        forces=[0.0] * len(effort_idx),
                                                        physicsClientId=cid)
                        p.stepSimulation(physicsClientId=cid)
                        for body, read_idx, effort_idx in bodies:
                            p.getJointStates(body, read_idx, physicsClientId=cid)

                def loop():
                    p.restoreState(state, physicsClientId=cid)
                    for robot in robots:
                        world.state_set(robot)
                    sim.step(steps)
                t_raw1, t_phys, t_calls, t_loop = _turns((raw1, physics, calls, loop), repeat)
            finally:
                world.close()
            rows.append({'robots': n, 'raw1': steps * n * dt / t_raw1,
                         'physics': n * steps * dt / t_phys, 'calls': n * steps * dt / t_calls,
                         'loop': n * steps * dt / t_loop})
            r = rows[-1]
            print('  %2d robots: loop %6.1f robot-sim-s/s (%.2f of raw single-robot %.1f x), '
                  'raw stepping of them %6.1f (%.2f), with their joint reads and torque writes '
                  '%6.1f (%.2f)'
                  % (n, r['loop'], r['loop'] / r['raw1'], r['raw1'], r['physics'],
                     r['physics'] / r['raw1'], r['calls'], r['calls'] / r['raw1']), flush=True)
    finally:
        rig.close()
    return rows


def plot_scale(rows, path):
    """The scale table as a figure: share of raw single-robot stepping against robots."""
    from ..tools.figures import pyplot, save
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    n = [r['robots'] for r in rows]
    ax.plot(n, [r['loop'] / r['raw1'] for r in rows], 'o-', label='loop: 7 controllers per robot')
    ax.plot(n, [r['physics'] / r['raw1'] for r in rows], 's--', label='raw stepping of the N robots')
    ax.plot(n, [r['calls'] / r['raw1'] for r in rows], 'd:',
            label='... with their joint reads and torque writes')
    ax.axhline(0.7, color='grey', lw=0.8, ls=':', label='goal 0.7')
    ax.set_xscale('log', base=2)
    ax.set_xticks(n)
    ax.set_xticklabels([str(v) for v in n])
    ax.set_ylim(0, 1.2)
    ax.set_xlabel('robots in one world')
    ax.set_ylabel('aggregate robot-sim-s per wall s / raw 1 robot')
    ax.set_title('Gurdys in one world (raw 1 robot: %.1f x real time)'
                 % (sum(r['raw1'] for r in rows) / len(rows)))
    ax.grid(alpha=0.3)
    ax.legend(loc='lower left', fontsize=8)
    fig.tight_layout()
    return save(fig, path)


def main(argv=None):
    parser = argparse.ArgumentParser(
        description='Time raw pybullet stepping of Gurdy against the simulation loop with its six '
                    'position controllers, from the same state, and print the ratios.')
    parser.add_argument('--steps', type=int, default=20000)
    parser.add_argument('--repeat', type=int, default=3)
    parser.add_argument('--scale', action='store_true', help='also N robots in one world')
    parser.add_argument('--robots', default='1,2,4,8,16,32', help='robot counts for --scale')
    parser.add_argument('--plot', default=None, help='--scale figure (PNG)')
    parser.add_argument('--implicit-damping', type=float, default=None, metavar='B',
                        help='also Gurdy with damping B and friction 0.01 in every joint, '
                             'implicit (<implicitSpringDamper>): the loop with its dampers')
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.ERROR)
    if args.scale:
        rows = scale([int(v) for v in args.robots.split(',')], repeat=args.repeat)
        if args.plot:
            print('plot: %s' % plot_scale(rows, args.plot))
    r = measure(args.steps, args.repeat)
    dt = r['time_step']
    for key in ('raw', 'replay', 'calls', 'loop'):
        print('%-7s %8.0f steps/s  %6.1f x real time' % (key, r[key], r[key] * dt))
    print('loop / raw    = %.2f (CPU time of this thread: %.2f)'
          % (r['loop'] / r['raw'], r['loop_cpu'] / r['raw_cpu']))
    print('calls / raw   = %.2f (CPU: %.2f): the pybullet calls alone'
          % (r['calls'] / r['raw'], r['calls_cpu'] / r['raw_cpu']))
    print('loop / replay = %.2f' % (r['loop'] / r['replay']))
    print('guard   %.2f us per robot and step = %.1f %% of a loop step'
          % (r['guard_us'], 100 * r['guard_share']))
    if args.implicit_damping is not None:
        xml = with_joint_dynamics(gurdy_urdf_text(), args.implicit_damping, 0.01)
        d = measure(args.steps, args.repeat, urdf_xml=xml)
        print('implicit damping %g: loop %.0f steps/s, loop / raw = %.2f (without: %.2f)'
              % (args.implicit_damping, d['loop'], d['loop'] / d['raw'], r['loop'] / r['raw']))
    return 0


if __name__ == '__main__':
    sys.exit(main())
