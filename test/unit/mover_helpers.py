"""Shared pieces of the test_mover*.py tests: a small Gurdy-like URDF, the controller params, a
fake clock and fake joints that follow the commands."""
from pathlib import Path

import yaml

from my_gurdy_description.gait.config import load_gait_config, load_poses
from my_gurdy_description.gait.joints import JointTable
from my_gurdy_description.gait.mover import MovePlanner

ROOT = Path(__file__).resolve().parents[2]
HIP = (-1.55, 0.0)
KNEE = (-2.9, 1.5708)


HIPS = {1: ('-0.02165 -0.0125 -0.008', '3.14159265 0 0.52359878'),
        2: ('0.02165 -0.0125 -0.008', '3.14159265 0 2.61799388'),
        3: ('0 0.025 -0.008', '3.14159265 0 -1.57079633')}


def joint_xml(name, parent, child, jtype='revolute', limits=HIP, xyz='0 0 0', rpy='0 0 0',
              axis='0 1 0'):
    limit = '' if limits is None else '<limit lower="%s" upper="%s" effort="1" velocity="0.005"/>' % limits
    return ('<joint name="%s" type="%s"><parent link="%s"/><child link="%s"/>'
            '<origin xyz="%s" rpy="%s"/><axis xyz="%s"/>%s</joint>'
            % (name, jtype, parent, child, xyz, rpy, axis, limit))


def gurdy_urdf(legs=(1, 2, 3), extra=''):
    """URDF text with Gurdy's tree, joint placements and the course's limits (no geometry)."""
    links = ['base_link', 'head_link']
    joints = [joint_xml('base_head_joint', 'base_link', 'head_link', 'fixed', None)]
    for n in legs:
        up, low, foot = 'upperlegM%d_link' % n, 'lowerlegM%d_link' % n, 'footM%d_link' % n
        links += [up, low, foot]
        joints += [joint_xml('head_upperlegM%d_joint' % n, 'head_link', up, limits=HIP,
                             xyz=HIPS[n][0], rpy=HIPS[n][1]),
                   joint_xml('upperlegM%d_lowerlegM%d_joint' % (n, n), up, low, limits=KNEE,
                             xyz='0 0.0095 0.06', rpy='0 0 3.14159265'),
                   joint_xml('lowerlegM%d_footM%d_joint' % (n, n), low, foot, 'fixed', None,
                             xyz='0 0 0.06')]
    body = ''.join('<link name="%s"/>' % l for l in links) + ''.join(joints) + extra
    return '<robot name="gurdy">%s</robot>' % body


def control_params():
    """The `gurdy:` block of the repository's config/gurdy_control.yaml."""
    with open(ROOT / 'config' / 'gurdy_control.yaml') as f:
        return yaml.safe_load(f)['gurdy']


def gurdy_table():
    return JointTable.from_description(gurdy_urdf(), control_params(), '/gurdy')


def gurdy_planner():
    return MovePlanner(gurdy_table(), load_gait_config(), load_poses())


class FakeClock:
    """now() and sleep(dt) of a clock that only advances when slept; calls `on_sleep(dt)` hooks."""

    def __init__(self, start=100.0):
        self.t = start
        self.hooks = []

    def now(self):
        return self.t

    def sleep(self, dt):
        assert dt > 0
        self.t += dt
        for hook in self.hooks:
            hook(dt)


class FakeJoints:
    """Joints moving toward the last sent target at `speed` rad/s; `stuck` joints never move and
    `missing` joints are never reported."""

    def __init__(self, clock, start, speed=5.0, stuck=(), missing=()):
        self.positions = dict(start)
        self.targets = {}
        self.speed, self.stuck, self.missing = speed, set(stuck), set(missing)
        self.sent = []
        clock.hooks.append(self.step)
        self.clock = clock

    def send(self, targets):
        self.sent.append((self.clock.now(), dict(targets)))
        self.targets.update(targets)

    def step(self, dt):
        for name, target in self.targets.items():
            if name in self.stuck:
                continue
            pos = self.positions[name]
            delta = max(-self.speed * dt, min(self.speed * dt, target - pos))
            self.positions[name] = pos + delta

    def read(self):
        return {n: p for n, p in self.positions.items() if n not in self.missing}
