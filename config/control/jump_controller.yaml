# The jump controller (control/jump_controller.py), loaded by launch/gurdy_jump.launch on top of
# config/control/jump.yaml; while it runs it owns the leg joints (legs_controller is stopped).
# The jump phases are config/gait/jump.yaml (loaded as jump_controller/jump). Gains: the jump
# gains of config/control/jump.yaml (p 10: the 3 N m of the jump actuator for errors > 0.3 rad).
gurdy:
  jump_controller:
    type: my_gurdy_description/JumpController
    pid: {p: 10.0, i: 0.0, d: 0.0}
    rate: 0                             # phase starts checked every control period
    jumps: 0                            # 0 = keep jumping
    fall_recovery: true                 # a landing on the side is recovered, then it jumps on
