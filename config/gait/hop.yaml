# The course's joint mover (Unit 3, Exercise U3-1 solution) as data, for gurdy_joint_mover.
# Targets are written per role, the robot's leg joints as its leg map (gait/legs.py) reads them
# from the URDF: upper = the hips (head_upperlegM{n}_joint), lower = the knees, yaw, foot; a key
# that is a joint name sets that joint alone and wins over its role.

init:                         # gurdy_init_pos_sequence: two moves
  - name: init_upper          # upper legs to -1.55 with the lower legs at 0
    targets: {upper: -1.55, lower: 0.0}
  - name: init_lower          # then the lower legs to -1.55
    targets: {upper: -1.55, lower: -1.55}

hop:                          # gurdy_hop
  basic_angle: -1.55          # b
  angle_change_range: [0.2, 0.7]  # c is drawn uniformly from here (seeded) unless given
  hops: 15                    # moves, as the course's num_hops (one move per loop turn)
  # Move i targets b + k * c for each role, k from phases[i % len(phases)]. The course's loop:
  #   upper_delta = +1: upper = b,     lower = b - upper_delta * 2c = b - 2c
  #   upper_delta = -1: upper = b + c, lower = b - upper_delta * 2c = b + 2c
  # Targets beyond the URDF limits (b - 2c < -2.9 for c > 0.675) are clamped, as the controller does.
  phases:
    - {upper: 0.0, lower: -2.0}
    - {upper: 1.0, lower: 2.0}

random:                       # gurdy_moverandomly: uniform targets within the URDF limits
  moves: 5

run:                          # defaults of the command line options
  tolerance: 0.1              # rad; readings and targets compared modulo 2 pi
  timeout: 5.0                # sim s per move before it is reported as not arrived
  check_rate: 50.0            # Hz; arrival checks (joint_states come at 50 Hz)
  resend_rate: 5.0            # Hz; targets republished while waiting (the course's check_rate)
  # s; an arrived move hands over at the first multiple of this after its arrival, as the
  # course's script, which checks every 0.2 s: the robot settles that long before the next move.
  # Measured (make demo --seed 1..6, 15 hops): with 0 (hand over at once) c >= 0.6 stayed upright
  # only 79 % of the time; the arrival time reported stays the real one.
  move_period: 0.2
