# Fall recovery alone (control/legged.py FallRecoveryController), for a robot spawned with
# spawn_gurdy.launch: `rosparam load` this file, then
#   rosrun my_gurdy_description behaviour_spawner __ns:=/gurdy fall_controller
# (it stops the position controllers on the legs while it runs). It holds the legs where they
# are and, when the IMU says Gurdy has fallen, runs config/gait/fall.yaml's routine.
gurdy:
  fall_controller:
    type: my_gurdy_description/FallRecoveryController
    pid: {p: 3.0, i: 1.0, d: 0.0}       # the course's position controller gains
