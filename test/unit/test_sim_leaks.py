"""Spawn/delete leaves nothing behind: a deleted model is freed at once (no reference cycle
waiting for the cyclic GC), the control bank reuses its columns, and pybullet sees one file name
per URDF text (it keeps memory per file name it loaded)."""
import gc
import weakref

from my_gurdy_description.description.namespaces import with_robot_namespace
from my_gurdy_description.bench.rig import DEFAULT_SPAWN_Z
from my_gurdy_description.sim.simulation import Simulation
from my_gurdy_description.sim.urdf_loader import prepare_for_pybullet, written
from my_gurdy_description.sim.world import World

from repo_paths import COURSE_FIXTURE

with open(COURSE_FIXTURE) as f:
    GURDY = f.read()
POSE = ((1.0, 0.0, DEFAULT_SPAWN_Z), (0.0, 0.0, 0.0))


def test_a_deleted_model_is_freed_without_the_cyclic_gc():
    world = World()
    try:
        sim = Simulation(world)
        sim.add_robot(world.spawn('keep', GURDY))
        robot = world.spawn('g2', with_robot_namespace(GURDY, '/g2'), pose=POSE)
        sim.add_robot(robot)
        sim.step(60)
        gone = weakref.ref(robot)
        parsed = weakref.ref(robot.parsed)
        gc.disable()
        try:
            world.delete('g2')
            del robot
            assert gone() is None and parsed() is None
        finally:
            gc.enable()
    finally:
        world.close()


def test_the_bank_reuses_a_deleted_robots_columns():
    world = World()
    try:
        world.spawn('keep', GURDY)
        world.spawn('g2', GURDY, pose=POSE)
        size = (world.bank.n_joints, world.bank.n_robots, world.bank.J.shape[1])
        for _ in range(20):
            world.delete('g2')
            robot = world.spawn('g2', GURDY, pose=POSE)
        assert (world.bank.n_joints, world.bank.n_robots, world.bank.J.shape[1]) == size
        sim = Simulation(world)
        sim.add_robot(robot)
        sim.step(10)                          # the reused columns work
        assert all(abs(j.position) < 0.2 for j in robot.joints.values())
    finally:
        world.close()


def test_one_file_name_per_urdf_text():
    a, b = prepare_for_pybullet(GURDY), prepare_for_pybullet(GURDY)
    other = prepare_for_pybullet(GURDY.replace('0.01', '0.02', 1))
    with written(a) as pa:
        first = pa
    with written(b) as pb:
        assert pb == first
    with written(other) as po:
        assert po != first


def test_a_large_model_gives_its_memory_back_when_deleted():
    """A URDF carrying a 20 MB element nothing reads: the model holds none of it (nor does what
    the web view draws), and once deleted the process is back within 10 MiB of before."""
    import psutil
    from my_gurdy_description.gazebo.properties import link_table
    from my_gurdy_description.sim.world import give_back_memory
    from my_gurdy_description.web import messages
    process = psutil.Process()
    world = World()
    try:
        sim = Simulation(world)

        def cycle(name, text):
            robot = world.spawn(name, text, pose=POSE)
            sim.add_robot(robot)
            sim.step(10)
            link_table(robot)
            drawn = messages.visual_urdf(robot.parsed.xml, lambda filename: None)[0]
            sizes = len(robot.parsed.xml), len(drawn)
            sim.remove_robot(robot)
            world.delete(name)
            give_back_memory()
            return sizes
        small = cycle('warm', GURDY)
        cycle('warm2', GURDY)
        before = process.memory_info().rss
        big = GURDY.replace('</robot>', '<notes>%s</notes></robot>' % ('x' * 20000000))
        assert cycle('big', big) == small
        del big
        give_back_memory()
        grown = (process.memory_info().rss - before) / 2 ** 20
        assert grown < 10, '%.1f MiB more after the model was deleted' % grown
    finally:
        world.close()
