"""Behaviour controllers' common part (ROS-free): legs from the leg map, driven through a
JointGroupPositionController, and fall detection and recovery from the IMU handle.

A LeggedController (as legged_control's LeggedController and ros_controllers' controllers) is
loaded by the controller manager by `type`, claims the leg joints it drives (effort interface:
one conflict with any position controller on them, by ros_control's rules) and is updated in the
simulator's control loop every control period:
  - every `rate` Hz (0 = every period) a tick: fall detection (when `fall_recovery`), then the
    recovery routine's targets while it recovers (pre-empting the behaviour, which starts
    afresh when the robot is back on its feet), else the behaviour's own targets;
  - every period the group's PIDs (effort_controllers' JointPositionController: control/pid.py,
    or, on a simulated robot, the world's ControlBank with every other position controller).
Params (besides each subclass's): pid {p, i, d, ...} for every leg joint (or <joint>/pid),
rate (Hz), fall_recovery (bool, default true), fall (config/gait/fall.yaml's contents; default
that file), imu (the IMU handle's name; default the robot's only one).
Hooks for the ROS side: on_fall_state(state, recovering) on every change, on_event(text).
"""
import math
from collections import deque

from ..errors import GurdyError
from ..gait.config import read_yaml
from ..gait.fall import FALL_YAML, FallClassifier, RecoveryMachine, parse_fall_config
from ..gait.legs import LegMap
from .controllers import Controller, EffortJointGroupPositionController
from .hardware import INTERFACE_NAMES

EVENTS_KEPT = 200


def config_section(params, key, default_path, parse, where):
    """A gait config from params[key] (a mapping, as `rosparam load` puts a YAML file there) or,
    without it, from the package's default file."""
    data = params.get(key)
    if data is None:
        return parse(read_yaml(default_path), str(default_path))
    if not isinstance(data, dict):
        raise GurdyError('%s/%s: expected the contents of a gait YAML file, got %r'
                         % (where, key, data))
    return parse(data, '%s/%s' % (where, key))


def param_number(params, key, default, where, positive=False):
    value = params.get(key, default)
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) \
            or value < 0 or (positive and value == 0):
        raise GurdyError("%s: parameter '%s' must be a number %s 0, got %r"
                         % (where, key, '>' if positive else '>=', value))
    return float(value)


class FallMode:
    """Fall detection (FallClassifier on the IMU handle's orientation) and the recovery routine
    (RecoveryMachine) of one controller."""

    def __init__(self, config, legs, imu):
        self.config, self.legs, self.imu = config, legs, imu
        self.reset()

    def reset(self):
        self.classifier = FallClassifier(self.config.classifier)
        self.machine = RecoveryMachine(self.config.recovery, self.legs)
        self.state = None

    def update(self, time):
        """(state, targets to command now or None) at sim `time`."""
        q = self.imu.orientation
        self.state = self.classifier.update(q, time)
        return self.state, self.machine.update(time, self.state, q)


class LeggedController(Controller):
    """See the module docstring. Subclasses implement begin(time) (the behaviour starts or takes
    the legs back) and behaviour(time, dt) -> {joint: target} or None (nothing new)."""
    INTERFACE = INTERFACE_NAMES['effort']
    ROLES = ('yaw', 'upper', 'lower')
    DEFAULT_RATE = 50.0

    def _init(self, params, namespace, hw):
        self.where = namespace
        try:
            self.legs = LegMap.from_model(hw.model)
        except GurdyError as exc:
            raise GurdyError('%s: %s' % (self.TYPE, exc)) from None
        names = self.legs.joints(*self.ROLES)
        group = {'joints': names}
        for joint in names:
            own = params.get(joint)
            group[joint] = {'pid': own.get('pid') if isinstance(own, dict) and 'pid' in own
                            else params.get('pid')}
        self.group = EffortJointGroupPositionController()
        self.group.init(self.name, group, hw, namespace)
        self.resources = list(names)
        self.rate = param_number(params, 'rate', self.DEFAULT_RATE, namespace)
        self.fall = None
        if params.get('fall_recovery', True):
            config = config_section(params, 'fall', FALL_YAML, parse_fall_config, namespace)
            self.fall = FallMode(config, self.legs, hw.imu_sensor(params.get('imu')))
        self.on_fall_state = None
        self.on_event = None
        self.events = deque(maxlen=EVENTS_KEPT)
        self.recovering = False
        self._every = None
        self._count = 0
        self.setup(params, namespace, hw)

    def setup(self, params, namespace, hw):
        """The subclass's own params."""

    def begin(self, time):
        raise NotImplementedError

    def behaviour(self, time, dt):
        raise NotImplementedError

    # -- lifecycle -------------------------------------------------------------------------
    def starting(self, time):
        self.group.starting(time)
        self._every, self._count = None, 0
        self.recovering = False
        if self.fall is not None:
            self.fall.reset()
        self.begin(time)

    def update(self, time, period):
        if self._every is None:
            self._every = 1 if self.rate == 0 else max(1, int(round(1.0 / (self.rate * period))))
        if self._count % self._every == 0:
            self._tick(time, self._every * period)
        self._count += 1
        if not self.group.vectorised:      # else the world's ControlBank runs the PIDs
            self.group.update(time, period)

    def stopping(self, time):
        self.group.stopping(time)

    def release(self):
        self.group.release()

    def _tick(self, time, dt):
        if self.fall is not None:
            before, log = self.fall.state, self.fall.machine.log
            seen = len(log)
            state, targets = self.fall.update(time)
            for _, text in log[seen:]:
                self.event(text)
            recovering = self.fall.machine.recovering
            if state != before or recovering != self.recovering:
                was, self.recovering = self.recovering, recovering
                if self.on_fall_state is not None:
                    self.on_fall_state(state, recovering)
                if was and not recovering:
                    self.event('back on its feet: %s resumes' % self.name)
                    self.begin(time)
            if recovering:
                if targets:
                    self.command(targets)
                return
        targets = self.behaviour(time, dt)
        if targets:
            self.command(targets)

    # -- helpers ---------------------------------------------------------------------------
    def command(self, targets):
        """New targets for some of the joints (the others keep theirs), all in this update."""
        members = self.group.members
        self.group.set_command([targets.get(m.joint.name, m.command) for m in members])

    def targets(self):
        """{joint: current target}."""
        return {m.joint.name: m.command for m in self.group.members}

    def event(self, text):
        self.events.append(text)
        if self.on_event is not None:
            self.on_event(text)


class FallRecoveryController(LeggedController):
    """my_gurdy_description/FallRecoveryController: fall detection and recovery alone. It holds
    the legs where they were when it started (after a recovery: in the routine's last pose)."""
    TYPE = 'my_gurdy_description/FallRecoveryController'

    def begin(self, time):
        pass

    def behaviour(self, time, dt):
        return None
