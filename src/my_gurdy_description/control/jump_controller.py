"""The jump controller (ROS-free): gait/jump.py's jumps in the control loop.

type: my_gurdy_description/JumpController (config/control/jump.yaml, with the jump model:
xacro jump:=true). From starting() it runs the phases of config/gait/jump.yaml (`jump` param:
crouch, extend, tuck, land, then `rest` s) `jumps` times (0: until stopped), every leg joint's
target changing in the same control update when a phase starts (rate 0: checked every control
period). on_phase(text) gets 'jump <k> <phase>' at each phase start and 'done' after the last
jump. With fall_recovery (the default) a landing on the side is recovered and the next jump
starts once it is back on its feet.
"""
from ..gait.jump import JUMP_YAML, JumpSequence, parse_jump_config
from .legged import LeggedController, config_section, param_number

DONE = 'done'


class JumpController(LeggedController):
    TYPE = 'my_gurdy_description/JumpController'
    DEFAULT_RATE = 0.0

    def setup(self, params, namespace, hw):
        config = config_section(params, 'jump', JUMP_YAML, parse_jump_config, namespace)
        self.sequence = JumpSequence(config, self.legs)
        self.jumps = int(param_number(params, 'jumps', 0, namespace))
        self.on_phase = None
        self.first = 0            # the jump the sequence started at (after a recovery: the next)

    def starting(self, time):
        self.first = 0
        super().starting(time)

    def begin(self, time):
        self.start, self.current, self.finished = time, None, False

    def behaviour(self, time, dt):
        if self.finished:
            return None
        index, phase, targets = self.sequence.at(max(0.0, time - self.start))
        index += self.first
        if (index, phase) == self.current:
            return None
        if self.jumps and index >= self.jumps:
            self.finished = True
            self.phase(DONE)
            self.event('%d jumps done' % self.jumps)
            return None
        self.current = (index, phase)
        self.phase('jump %d %s' % (index + 1, phase))
        for leg in self.legs:
            if leg.yaw is not None:
                targets[leg.yaw.name] = 0.0
        return targets

    def _tick(self, time, dt):
        was = self.recovering
        super()._tick(time, dt)
        if self.recovering and not was and self.current is not None:
            self.first = self.current[0] + 1             # the next jump after the recovery
            self.current = None

    def phase(self, text):
        if self.on_phase is not None:
            self.on_phase(text)
