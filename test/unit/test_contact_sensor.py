"""Contact and force-torque sensor readings on real pybullet physics (ROS-free): a box resting on
the ground plane carries its weight, reported with Gazebo's collision names (a fixed-joint child
lumped into its parent), a joint's force-torque sensor carries the load hanging from it, and the
README's foot sensors on Gurdy report the feet's contacts."""
import os
import re
import subprocess
import sys

import pytest

from my_gurdy_description.errors import GurdyError
from my_gurdy_description.resources import resource
from my_gurdy_description.sim.harness import Harness
from my_gurdy_description.sim.readings import ContactSensor, enable_joint_wrench, joint_wrench
from my_gurdy_description.sim.world import World

INERTIA = '<inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/>'
BOX = ('<robot name="b"><link name="box"><inertial><mass value="2"/>%s</inertial><collision>'
       '<geometry><box size="0.2 0.3 0.1"/></geometry></collision></link>'
       '<link name="foot"><inertial><mass value="0.5"/>%s</inertial><collision><geometry>'
       '<sphere radius="0.05"/></geometry></collision></link><joint name="f" type="fixed">'
       '<parent link="box"/><child link="foot"/><origin xyz="0.3 0 0.03"/></joint></robot>'
       % (INERTIA, INERTIA))
PENDULUM = ('<robot name="p"><link name="top"><inertial><mass value="1"/>%s</inertial></link>'
            '<link name="bob"><inertial><origin xyz="0 0 -0.5"/><mass value="1.5"/>%s'
            '</inertial></link><joint name="j" type="revolute"><parent link="top"/>'
            '<child link="bob"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="10" '
            'velocity="10"/></joint></robot>' % (INERTIA, INERTIA))
G = 9.8
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


@pytest.fixture(scope='module')
def world():
    w = World()
    box = w.spawn('crate', BOX, pose=((0, 0, 0.06), (0, 0, 0)))
    pendulum = w.spawn('pendulum', PENDULUM, pose=((3, 0, 1), (0, 0, 0)), static=True)
    enable_joint_wrench(pendulum, pendulum.joint_index['j'])
    for _ in range(500):
        w.step()
    yield w, box, pendulum
    w.close()


def test_a_resting_box_carries_its_weight(world):
    w, box, _ = world
    (state,) = ContactSensor(w, box, 'bump', 'box', 'box_collision').states()
    assert state.collision1_name == 'crate::box::box_collision'
    assert state.collision2_name == 'ground_plane::link::collision'
    force, torque = state.total_wrench
    assert force[2] == pytest.approx(2.5 * G, rel=0.02)       # box and its lumped foot
    assert abs(force[0]) < 0.01 * G and abs(force[1]) < 0.01 * G
    assert len(state.contact_positions) == len(state.depths) == len(state.wrenches) >= 3
    assert all(n == pytest.approx((0, 0, 1), abs=1e-6) for n in state.contact_normals)
    assert all(0 <= d < 0.005 for d in state.depths)
    assert sum(f[2] for f, _ in state.wrenches) == pytest.approx(force[2])


def test_a_lumped_childs_collision_has_gazebos_name_and_only_its_contacts(world):
    w, box, _ = world
    sensor = ContactSensor(w, box, 'bump', 'foot', 'foot_collision')
    assert sensor.scoped == 'crate::box::box_fixed_joint_lump__foot_collision_1'
    assert sensor.states() == []            # the foot hangs beside the box, touching nothing
    with pytest.raises(GurdyError, match="link 'foot' has no collision 'toe_collision'"):
        ContactSensor(w, box, 'bump', 'foot', 'toe_collision')


def test_a_joint_force_torque_sensor_carries_the_hanging_load(world):
    _, _, pendulum = world
    fx, fy, fz, mx, my, mz = joint_wrench(pendulum, pendulum.joint_index['j'])
    assert fz == pytest.approx(1.5 * G, rel=0.02)              # the joint holds the bob up
    assert abs(fx) + abs(fy) + abs(mx) + abs(my) + abs(mz) < 1e-6


def readme_feet_example():
    """The README's foot contact example (the xml block that defines `foot_contact`)."""
    with open(os.path.join(ROOT, 'README.md')) as f:
        blocks = re.findall(r'```xml\n(.*?)```', f.read(), flags=re.S)
    (block,) = [b for b in blocks if 'name="foot_contact"' in b]
    return block


def test_the_readme_foot_sensors_on_gurdy(tmp_path):
    path = tmp_path / 'gurdy_feet.urdf.xacro'
    path.write_text(readme_feet_example())
    out = subprocess.run([sys.executable, '-m', 'my_gurdy_description.description.xacro_cli',
                          str(path)], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    h = Harness(out.stdout)
    try:
        bumpers = h.robot.gazebo.bumpers
        assert [(b.robot_namespace, b.topic_name, b.update_rate) for b in bumpers] == [
            ('/gurdy', 'footM%d/contacts' % n, 100.0) for n in (1, 2, 3)]
        assert not [w for w in h.robot.warnings if 'bumper' in w or 'contact' in w]
        h.load_params(resource('config', 'gurdy_control.yaml'))
        h.start(*[c for c in h.params('/gurdy') if c.endswith('position_controller')])
        h.run(0.5)
        for b in bumpers:
            (state,) = ContactSensor(h.world, h.robot, b.name, b.link, b.collision).states()
            n = b.link[5]
            assert state.collision1_name == ('gurdy::lowerlegM%s_link::lowerlegM%s_link_fixed_'
                                             'joint_lump__footM%s_link_collision_1' % (n, n, n))
            assert state.collision2_name == 'ground_plane::link::collision'
            force = state.total_wrench[0]                # in the lower leg's (tilted) frame
            assert sum(f * f for f in force) ** 0.5 > 0.1  # each foot carries some weight
    finally:
        h.close()
