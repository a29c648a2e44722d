"""The vectorised position controllers (control/bank.py) against the scalar ones
(controllers.EffortJointPositionController with pid.Pid): bit-identical efforts, PID states and
whole simulated trajectories, for one robot and several, across switches, resets, velocity targets
and group commands."""
import math
import random
import subprocess
import sys
import textwrap

import numpy as np
import pytest

from my_gurdy_description.control import bank as bank_mod
from my_gurdy_description.control.bank import ControlBank
from my_gurdy_description.control.controllers import (EffortJointGroupPositionController,
                                                      EffortJointPositionController)
from my_gurdy_description.control.hardware import JointData, RobotHW
from my_gurdy_description.control.manager import ControllerManager
from my_gurdy_description.sim.pybullet_hw import BankJoint
from my_gurdy_description.bench.rig import COURSE_PID, DEFAULT_SPAWN_Z
from my_gurdy_description.resources import gurdy_urdf_text
from my_gurdy_description.sim.simulation import Simulation
from my_gurdy_description.sim.world import World

DT = 0.001
GURDY = gurdy_urdf_text()


class ScalarView(RobotHW):
    """The same joints as a simulated robot's hardware, without its bank: controllers made on it
    take the scalar path (their commands still reach the same joints)."""

    def __init__(self, hw):
        super().__init__(list(hw.joints.values()))


def _bits(values):
    return np.asarray(values, float).tobytes()


# ------------------------------------------------------------------------------ random inputs
def _random_joint(rng, n):
    kind = rng.choice(['revolute', 'revolute', 'continuous', 'prismatic'])
    lower = rng.uniform(-4.0, 1.0)
    upper = lower + rng.choice([rng.uniform(0.1, 7.0), -0.5])   # some with lower > upper
    return JointData('j%d' % n, kind, lower=lower, upper=upper, effort_limit=1.0,
                     velocity_limit=0.005, interface='effort')


def _random_gains(rng):
    i_clamp = rng.choice([0.0, rng.uniform(0.01, 2.0)])
    return {'p': rng.uniform(-2, 10), 'i': rng.choice([0.0, rng.uniform(-3, 3)]),
            'd': rng.choice([0.0, rng.uniform(0, 0.5)]), 'i_clamp': i_clamp,
            'antiwindup': rng.random() < 0.5}


@pytest.fixture(params=['compiled', 'python'])
def kernels(request, monkeypatch):
    """The bank's kernels as numba compiled them, or the same functions run as Python (what a
    server uses while numba loads in the background): both give the scalar path's bits."""
    ControlBank()                              # the first bank compiles them
    assert bank_mod.KERNELS.compiled
    if request.param == 'python':
        for name, fn in (('slot_update', bank_mod._slot_update), ('compute', bank_mod._compute),
                         ('saturate', bank_mod._saturate)):
            monkeypatch.setattr(bank_mod.KERNELS, name, fn)
    return request.param


class BankHW(RobotHW):
    pass


def _two_hardwares(joints):
    """A plain RobotHW (the scalar backend) and one on a ControlBank's columns (the bank's)."""
    scalar_hw = RobotHW([JointData(j.name, j.type, j.lower, j.upper, j.effort_limit,
                                   j.velocity_limit, 'effort') for j in joints])
    bank = ControlBank(capacity=2)            # grows while slots are added
    cols = bank.add_robot(joints)
    bank_hw = BankHW([BankJoint(j, bank, cols.column[j.name]) for j in joints])
    bank_hw.bank, bank_hw.bank_columns = bank, cols
    return scalar_hw, bank, cols, bank_hw


def test_random_updates_are_bit_identical_to_the_scalar_controller(kernels):
    rng = random.Random(7)
    joints = [_random_joint(rng, n) for n in range(40)]
    params = [{'joint': j.name, 'pid': _random_gains(rng)} for j in joints]
    scalar_hw, bank, cols, bank_hw = _two_hardwares(joints)
    scalar, vector = [], []
    for p in params:
        a, b = EffortJointPositionController(), EffortJointPositionController()
        a.init(p['joint'], p, scalar_hw)
        b.init(p['joint'], p, bank_hw)
        a.starting(0.0)
        b.starting(0.0)
        scalar.append(a)
        vector.append(b)
    assert all(v.vectorised for v in vector) and not any(s.vectorised for s in scalar)
    for step in range(300):
        dt = rng.choice([DT, DT, DT, 0.0, 0.004])
        for n, (a, b) in enumerate(zip(scalar, vector)):
            pos = rng.choice([rng.uniform(-7, 7), math.pi, -math.pi, 0.0, float('nan')])
            vel = rng.uniform(-2, 2)
            scalar_hw.joints[a.joint.name].position = pos
            scalar_hw.joints[a.joint.name].velocity = vel
            b.joint.position, b.joint.velocity = pos, vel
            if rng.random() < 0.1:
                target = rng.uniform(-8, 8)
                velocity = rng.choice([None, rng.uniform(-1, 1)])
                assert a.set_command(target, velocity) == b.set_command(target, velocity)
        t = step * DT
        for a in scalar:
            a.update(t, dt)
        bank.mark_due(cols.row, t, dt)
        bank.compute()
        for a, b in zip(scalar, vector):
            pa, pb = a.pid, b.pid
            assert _bits([a.joint.command, pa.p_error_last, pa.p_error, pa.i_error, pa.d_error,
                          pa.cmd]) == _bits([b.joint.command, pb.p_error_last, pb.p_error,
                                             pb.i_error, pb.d_error, pb.cmd]), (step, a.joint)
            assert _bits([a.command]) == _bits([b.command])
            if step % 10 == 0:
                assert _bits(a.snapshot[:11]) == _bits(b.snapshot[:11])
                assert a.snapshot.antiwindup == b.snapshot.antiwindup
        if rng.random() < 0.05:                                  # a restart now and then
            k = rng.randrange(len(scalar))
            scalar[k].starting(t)
            vector[k].starting(t)


def test_group_backends_update_directly_to_the_same_bits(kernels):
    """A group controller's update() on either backend (the bank's slots updated one by one
    outside the stepping loop): the same efforts, targets and member snapshots."""
    rng = random.Random(5)
    joints = [_random_joint(rng, n) for n in range(6)]
    params = {'joints': [j.name for j in joints], **{j.name: {'pid': _random_gains(rng)}
                                                      for j in joints}}
    scalar_hw, _bank, _cols, bank_hw = _two_hardwares(joints)
    a, b = EffortJointGroupPositionController(), EffortJointGroupPositionController()
    a.init('g', params, scalar_hw)
    b.init('g', params, bank_hw)
    assert b.vectorised and not a.vectorised
    a.starting(0.0)
    b.starting(0.0)
    for step in range(200):
        for j in joints:
            pos, vel = rng.uniform(-5, 5), rng.uniform(-2, 2)
            scalar_hw.joints[j.name].position = bank_hw.joints[j.name].position = pos
            scalar_hw.joints[j.name].velocity = bank_hw.joints[j.name].velocity = vel
        if step % 17 == 0:
            targets = [rng.uniform(-6, 6) for _ in joints]
            assert a.set_command(targets) and b.set_command(targets)
        a.update(step * DT, DT)
        b.update(step * DT, DT)
        assert _bits([j.command for j in scalar_hw.joints.values()]) == _bits(
            [j.command for j in bank_hw.joints.values()]), step
        assert _bits(a.commands) == _bits(b.commands)
        for ma, mb in zip(a.members, b.members):
            assert _bits(ma.snapshot[:11]) == _bits(mb.snapshot[:11])


def test_a_direct_update_call_computes_at_once(kernels):
    world = World()
    try:
        robot = world.spawn('g', GURDY, pose=((0, 0, 0.3), (0, 0, 0)))
        joint = next(iter(robot.joints))
        c = EffortJointPositionController()
        c.init('c', {'joint': joint, 'pid': {'p': 2.0}}, robot.hw)
        c.starting(0.0)
        assert c.vectorised and c.snapshot is None
        c.set_command(-0.5)
        c.update(0.0, DT)
        assert robot.joints[joint].command == 2.0 * (-0.5 - robot.joints[joint].position)
        assert c.snapshot.set_point == -0.5 and c.snapshot.command == robot.joints[joint].command
    finally:
        world.close()


def test_saturation_matches_gazebo_rules(kernels):
    rng = random.Random(3)
    joints = [JointData('j%d' % n, 'revolute', lower=-1.0, upper=1.0, effort_limit=0.7,
                        velocity_limit=0.5, interface='effort') for n in range(200)]
    bank = ControlBank()
    cols = bank.add_robot(joints)
    J = bank.J
    for n in range(200):
        J[bank_mod.J_POS, n] = rng.choice([rng.uniform(-1.5, 1.5), 1.0, -1.0])
        J[bank_mod.J_VEL, n] = rng.choice([rng.uniform(-1, 1), 0.5, -0.5])
        J[bank_mod.J_CMD, n] = rng.choice([rng.uniform(-2, 2), float('nan'), 0.7, -0.7])
    bank.saturate(cols)
    for n in range(200):
        pos, vel, cmd = J[bank_mod.J_POS, n], J[bank_mod.J_VEL, n], J[bank_mod.J_CMD, n]
        lo, hi = -0.7, 0.7
        if pos < -1.0:
            lo = 0.0
        elif pos > 1.0:
            hi = 0.0
        if vel < -0.5:
            lo = 0.0
        elif vel > 0.5:
            hi = 0.0
        want = 0.0 if cmd != cmd else min(max(cmd, lo), hi)
        assert J[bank_mod.J_EFFORT, n] == want


# ------------------------------------------------------------------------ whole trajectories
def _params(joint, pid=None):
    return {'type': EffortJointPositionController.TYPE, 'joint': joint,
            'pid': dict(pid or COURSE_PID)}


def _world(n_robots):
    world = World()
    sim = Simulation(world)
    robots = [world.spawn('g%d' % n, GURDY, pose=((0.4 * n, 0.0, DEFAULT_SPAWN_Z), (0, 0, 0)))
              for n in range(n_robots)]
    return world, sim, robots


def _managers(sim, robots, vectorised, group=False):
    """A controller manager per robot with a position controller per joint (or one group
    controller), all started; on a ScalarView of the hardware unless vectorised."""
    managers = []
    for robot in robots:
        names = list(robot.joints)
        params = {'/%s/%s_pc' % (robot.name, j): _params(j) for j in names}
        params['/%s/legs' % robot.name] = dict(
            type=EffortJointGroupPositionController.TYPE, joints=names,
            **{j: {'pid': dict(COURSE_PID)} for j in names})
        hw = robot.hw if vectorised else ScalarView(robot.hw)
        m = ControllerManager(hw, robot.name, params.get)
        ctrls = ['legs'] if group else ['%s_pc' % j for j in names]
        for c in ctrls:
            assert m.load(c)
        assert m.switch_now(ctrls, [], sim.world.time)
        sim.add_control(robot, m.update)
        managers.append(m)
    return managers


def _trajectory(n_robots, vectorised, seconds=1.2, group=False, at_step=None):
    world, sim, robots = _world(n_robots)
    try:
        managers = _managers(sim, robots, vectorised, group)
        rng = random.Random(11)
        out = []
        for step in range(int(seconds / DT)):
            if step % 97 == 0:                 # new targets (a hop pattern of sorts)
                for m, robot in zip(managers, robots):
                    targets = [rng.uniform(-1.2, 0.3) for _ in robot.joints]
                    if group:
                        m.controller('legs').set_command(targets)
                    else:
                        for j, v in zip(robot.joints, targets):
                            m.controller('%s_pc' % j).set_command(
                                v, rng.uniform(-0.2, 0.2) if step % 3 == 0 else None)
            if step == 400:                    # stop one controller (its effort stays), later start
                m = managers[0]
                first = m.list()[0].name if not group else 'legs'
                m.request_switch([], [first])
            if step == 600:
                m.request_switch([first], [])
            if step == 800:
                for m in managers:
                    m.reset()
            if at_step is not None:
                at_step(step)
            sim.step()
            for robot in robots:
                out.extend(j.position for j in robot.joints.values())
                out.extend(j.effort for j in robot.joints.values())
                out.extend(robot.base_pose()[0])
        return np.asarray(out, float).tobytes()
    finally:
        world.close()


@pytest.mark.parametrize('n_robots,group', [(1, False), (3, False), (2, True)])
def test_trajectories_are_bit_identical_to_the_scalar_path(n_robots, group):
    assert _trajectory(n_robots, True, group=group) == _trajectory(n_robots, False, group=group)


def test_compiled_kernels_arriving_mid_run_change_no_bit(monkeypatch):
    """A server starts on the Python kernels and takes the compiled ones when numba has loaded
    them (load_compiled_kernels(background=True)): the trajectory is the scalar path's."""
    ControlBank()
    compiled = {name: getattr(bank_mod.KERNELS, name) for name in ('slot_update', 'compute',
                                                                   'saturate')}
    python = {'slot_update': bank_mod._slot_update, 'compute': bank_mod._compute,
              'saturate': bank_mod._saturate}
    assert all(compiled[name] is not python[name] for name in compiled)

    def swap(step):
        for name, fn in (python if step == 0 else compiled if step == 450 else {}).items():
            monkeypatch.setattr(bank_mod.KERNELS, name, fn)
    assert _trajectory(1, True, at_step=swap) == _trajectory(1, False)


def test_background_loading_serves_at_once_and_swaps_when_done():
    """In a fresh process: the background load returns at once, a world steps on the Python
    kernels meanwhile, and the compiled ones are in place once wait_compiled() says so."""
    code = textwrap.dedent('''
        from my_gurdy_description.control import bank
        bank.load_compiled_kernels(background=True)
        assert not bank.KERNELS.compiled       # returned before numba is even imported
        from my_gurdy_description.bench.rig import GurdyRig
        rig = GurdyRig()
        rig.run(0.05)
        assert bank.wait_compiled(120)
        assert bank.KERNELS.compiled
        rig.run(0.05)
        rig.close()
        print('ok')
    ''')
    out = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True,
                         timeout=180)
    assert out.returncode == 0 and out.stdout.strip().endswith('ok'), out.stderr


def test_group_command_is_one_swap():
    world, sim, robots = _world(1)
    try:
        m = _managers(sim, robots, True, group=True)[0]
        legs = m.controller('legs')
        assert legs.vectorised
        with world.bank.lock:                  # the loop holds the lock around the update:
            import threading                   # a command waits until it is done
            t = threading.Thread(target=legs.set_command, args=([-0.2] * 6,))
            t.start()
            t.join(0.2)
            assert t.is_alive()
            assert all(member.command != -0.2 for member in legs.members)
        t.join()
        assert [member.command for member in legs.members] == [-0.2] * 6
        assert not legs.set_command([0.1] * 5) and legs.wrong_size == 1
    finally:
        world.close()


def test_a_bank_per_physics_client_made_by_its_robots_hardware():
    """Every robot of a physics client shares one bank, another client has its own, and a world
    opened after one was closed (pybullet hands out the same client id) starts with an empty one."""
    first, other = World(ground=False), World(ground=False)
    try:
        a = first.spawn('a', GURDY, pose=((0, 0, DEFAULT_SPAWN_Z), (0, 0, 0)))
        b = first.spawn('b', GURDY, pose=((0.5, 0, DEFAULT_SPAWN_Z), (0, 0, 0)))
        c = other.spawn('c', GURDY, pose=((0, 0, DEFAULT_SPAWN_Z), (0, 0, 0)))
        assert a.hw.bank is b.hw.bank is first.bank and c.hw.bank is other.bank
        assert first.bank is not other.bank
        assert (first.bank.n_robots, other.bank.n_robots) == (2, 1)
        client = first.client
        first.close()
        again = World(ground=False)
        try:
            assert again.client == client and again.bank.n_robots == 0
            again.spawn('d', GURDY, pose=((0, 0, DEFAULT_SPAWN_Z), (0, 0, 0)))
            assert again.bank.n_robots == 1 and again.bank is not a.hw.bank
        finally:
            again.close()
    finally:
        first.close()
        other.close()


def test_unload_and_delete_free_the_slots():
    world, sim, robots = _world(2)
    try:
        managers = _managers(sim, robots, True)
        bank = world.bank
        used = sum(c is not None for c in bank.controllers)
        assert used == 2 * 6
        m = managers[0]
        name = m.list()[0].name
        m.request_switch([], [name])
        sim.step()
        assert m.unload(name)
        assert sum(c is not None for c in bank.controllers) == used - 1
        world.delete('g1')
        assert sum(c is not None for c in bank.controllers) == used - 1 - 6
        sim.step(10)                           # the other robot still runs
    finally:
        world.close()


def _fresh_process(code):
    out = subprocess.run([sys.executable, '-c', textwrap.dedent(code)], capture_output=True,
                         text=True, timeout=180)
    assert out.returncode == 0 and out.stdout.strip().endswith('ok'), out.stderr


def test_a_delayed_load_waits_for_the_first_controller_to_start():
    _fresh_process('''
        import time
        from my_gurdy_description.control import bank
        bank.load_compiled_kernels(background=True, delay=600)
        import yaml
        from my_gurdy_description.control.manager import ControllerManager
        from my_gurdy_description.resources import resource
        from my_gurdy_description.resources import gurdy_urdf_text
        from my_gurdy_description.sim.simulation import Simulation
        from my_gurdy_description.sim.world import World
        world = World()
        sim = Simulation(world)
        robot = world.spawn('gurdy', gurdy_urdf_text(), pose=((0, 0, 0.2), (0, 0, 0)))
        with open(resource('config', 'gurdy_control.yaml')) as f:
            config = yaml.safe_load(f)['gurdy']
        manager = ControllerManager(robot.hw, 'gurdy', {'/gurdy/' + k: v
                                                         for k, v in config.items()}.get)
        for name in config:
            manager.load(name)                # loaded, not started: no load yet
        sim.add_control(robot, manager.update)
        sim.step(50)
        assert not bank.KERNELS.compiled and not bank._loading['go'].is_set()
        manager.switch_now(list(config), [], world.time)   # they start: the load begins
        assert bank._loading['go'].is_set()
        assert bank.wait_compiled(120) and bank.KERNELS.compiled
        sim.step(50)
        world.close()
        print('ok')
    ''')


def test_a_delayed_load_starts_after_its_delay_and_is_called_off_at_shutdown():
    _fresh_process('''
        import time
        from my_gurdy_description.control import bank
        bank.load_compiled_kernels(background=True, delay=0.2)
        assert bank._loading['done'].wait(120) and bank.KERNELS.compiled
        print('ok')
    ''')
    _fresh_process('''
        import time
        from my_gurdy_description.control import bank
        bank.load_compiled_kernels(background=True, delay=600)
        t0 = time.monotonic()
        assert bank.wait_compiled(30) and time.monotonic() - t0 < 5
        assert not bank.KERNELS.compiled
        print('ok')
    ''')
