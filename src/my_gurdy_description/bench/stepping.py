"""Benchmark: raw pybullet stepping of Gurdy vs the Simulation loop with six position controllers.

    python3 -m my_gurdy_description.bench.stepping [--steps N] [--repeat R]

All in one run and from the same physical state (Gurdy standing, settled, restored with
pybullet.saveState/restoreState before each timing):
  raw     p.stepSimulation() only (no torques: the legs go limp, the contact load differs a bit)
  replay  p.setJointMotorControlArray(TORQUE_CONTROL) with the efforts the loop applied, then
          p.stepSimulation(): bit-for-bit the loop's trajectory, without any Python control
  loop    Simulation.step(): read -> 6 effort_controllers/JointPositionController (course PID)
          -> saturation/gating -> write -> step
Prints steps/s, sim seconds per wall second and the ratios loop/raw and loop/replay.
"""
import argparse
import logging
import sys
import time

import pybullet as p

from ..sim.rig import GurdyRig


def _best(fn, repeat):
    best = float('inf')
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def measure(steps=20000, repeat=3, settle=1.0):
    """{'raw': steps/s, 'replay': steps/s, 'loop': steps/s, 'time_step': dt}."""
    rig = GurdyRig()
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
        hw.read()
        rig.sim.step(steps + 1)
        rig.sim.remove_hook(hook)
        efforts = efforts[1:steps + 1]

        def raw():
            p.restoreState(state, physicsClientId=cid)
            for _ in range(steps):
                p.stepSimulation(physicsClientId=cid)

        def replay():
            p.restoreState(state, physicsClientId=cid)
            for forces in efforts:
                p.setJointMotorControlArray(body, idx, p.TORQUE_CONTROL, forces=forces,
                                            physicsClientId=cid)
                p.stepSimulation(physicsClientId=cid)

        def loop():
            p.restoreState(state, physicsClientId=cid)
            hw.read()
            rig.sim.step(steps)

        t_raw, t_replay, t_loop = (_best(raw, repeat), _best(replay, repeat),
                                   _best(loop, repeat))
        return {'raw': steps / t_raw, 'replay': steps / t_replay, 'loop': steps / t_loop,
                'time_step': dt}
    finally:
        rig.close()


def main(argv=None):
    parser = argparse.ArgumentParser(description='raw pybullet stepping vs the Simulation loop')
    parser.add_argument('--steps', type=int, default=20000)
    parser.add_argument('--repeat', type=int, default=3)
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.ERROR)
    r = measure(args.steps, args.repeat)
    dt = r['time_step']
    for key in ('raw', 'replay', 'loop'):
        print('%-7s %8.0f steps/s  %6.1f x real time' % (key, r[key], r[key] * dt))
    print('loop / raw    = %.2f' % (r['loop'] / r['raw']))
    print('loop / replay = %.2f' % (r['loop'] / r['replay']))
    return 0


if __name__ == '__main__':
    sys.exit(main())
