"""A ROS-free harness: one robot in a World, its controller manager (control/manager.py) loading
controllers by `type` from parameters, stepped in lockstep (sim/simulation.py) as the simulation
server steps it. Unit tests and the ROS-free benchmarks drive the controllers users run here.

    h = Harness(urdf_xml)                       # spawned; no controller loaded yet
    h.load_params('config/gurdy_control.yaml')  # as `rosparam load` (top-level key = namespace)
    h.start('joint_state_controller', 'walk_controller')
    h.controller('walk_controller').set_command(0.03, 0.0, 0.0)
    h.run(10.0)

Parameters are a nested dict, as on the parameter server; `params(ns)` looks a namespace up.
"""
import copy

import yaml

from ..control.manager import ControllerManager, RecordingLog
from ..errors import GurdyError
from .simulation import Simulation
from .world import World


def merge(into, data):
    """Merge mapping `data` into `into` recursively (later values win), as rosparam load does."""
    for key, value in data.items():
        if isinstance(value, dict) and isinstance(into.get(key), dict):
            merge(into[key], value)
        else:
            into[key] = copy.deepcopy(value)
    return into


# spawn_gurdy.launch's default z (m): 4 mm above Gurdy's standing height, so the harness starts
# where a launched robot does
SPAWN_Z = 0.14

class Harness:
    """World + Simulation + one robot + its ControllerManager (see the module docstring)."""

    def __init__(self, urdf_xml, namespace=None, name='gurdy', pose=((0.0, 0.0, SPAWN_Z), (0, 0, 0)),
                 joint_positions=None, world=None, params=None, control_period=None):
        self.world = world or World()
        self.sim = Simulation(self.world)
        self.robot = self.world.spawn(name, urdf_xml, pose=pose, joint_positions=joint_positions,
                                      namespace=namespace)
        self.namespace = '/' + self.robot.namespace.strip('/')
        self.param_tree = copy.deepcopy(params or {})
        self.log = RecordingLog()
        self.manager = ControllerManager(self.robot.hw, self.namespace, self.params, self.log)
        self.hook = self.sim.add_control(self.robot, self.manager.update, control_period)

    # -- parameters ---------------------------------------------------------------------------
    def params(self, namespace):
        node = self.param_tree
        for part in (p for p in namespace.split('/') if p):
            if not isinstance(node, dict) or part not in node:
                return None
            node = node[part]
        return node

    def set_params(self, namespace, data):
        node = self.param_tree
        parts = [p for p in namespace.split('/') if p]
        for part in parts[:-1]:
            node = node.setdefault(part, {})
        if parts:
            node[parts[-1]] = copy.deepcopy(data)
        else:
            merge(node, data)

    def load_params(self, path, namespace='/'):
        """A YAML file's contents into `namespace` (merged, as `rosparam load FILE NS`)."""
        with open(path, encoding='utf-8') as f:
            data = yaml.safe_load(f) or {}
        node = self.param_tree
        for part in (p for p in namespace.split('/') if p):
            node = node.setdefault(part, {})
        merge(node, data)

    # -- controllers --------------------------------------------------------------------------
    def controller(self, name):
        return self.manager.controller(name)

    def load(self, *names):
        """Load controllers; GurdyError with the manager's error lines if one fails."""
        for name in names:
            before = len(self.log.records)
            if not self.manager.load(name):
                raise GurdyError('; '.join(t for lv, t in self.log.records[before:]
                                           if lv == 'error'))
        return [self.controller(n) for n in names]

    def switch(self, start=(), stop=(), strict=True):
        """switch_controller (STRICT or BEST_EFFORT), carried out by the next control update;
        GurdyError with the manager's error lines when refused."""
        before = len(self.log.records)
        request = self.manager.request_switch(list(start), list(stop), 2 if strict else 1)
        if request is None:
            raise GurdyError('; '.join(t for lv, t in self.log.records[before:] if lv == 'error'))
        while not request.done.is_set():
            self.sim.step(1)

    def start(self, *names):
        """Load (if needed) and start controllers."""
        self.load(*(n for n in names if self.controller(n) is None))
        self.switch(start=names)
        return [self.controller(n) for n in names]

    # -- time ---------------------------------------------------------------------------------
    @property
    def time(self):
        return self.world.time

    def step(self, n=1):
        self.sim.step(n)

    def run(self, seconds):
        self.sim.run(seconds)

    def reset_simulation(self):
        """/gazebo/reset_simulation: the world rebuilt at spawn state, time 0, and every running
        controller restarted at once (as the server's reset does)."""
        self.world.reset_simulation()
        self.robot.hw.read()
        self.manager.restart_now(self.world.time)

    def close(self):
        self.manager.close()
        self.world.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
