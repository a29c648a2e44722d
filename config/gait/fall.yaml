# Fall detection and recovery (gait/fall.py), run by the behaviour controllers
# (control/legged.py). Angles in degrees (classifier) and radians (joint targets), times in sim s.
classifier:
  # State from the tilt of base_link's Z axis against the world's Z axis (IMU orientation):
  #   upright [0, tilted), tilted [tilted, on_side), on_side [on_side, upside_down),
  #   upside_down [upside_down, 180].
  bounds_deg: {tilted: 30.0, on_side: 60.0, upside_down: 120.0}
  hysteresis_deg: 5.0         # leaving the current state needs the bound crossed by this much
  hold_time: 0.2              # s a new state must persist before it is reported (IMU at 10 Hz)

recovery:
  fallen_states: [upside_down, on_side]   # states that start the recovery routine
  # One attempt = these steps in order, each held for its duration. Leg targets (upper = the hip,
  # lower = the knee, of the robot's legs as its URDF has them) per group: `odd` is one leg
  # (the first attempt's: see odd_leg below; a retry takes the next leg in name order, so it pushes from another side),
  # `pushers` are the other two. Why it works upside down: the head is a flat disc lying on its top; with the
  # legs straight (pointing up) the two pushers swing out and fold their knees over the rim
  # (+1.57), pressing that side of the disc up while the odd leg stays up as a lever arm whose
  # weight (legs are 90 % of Gurdy's mass) tips the body over the third side.
  # Step durations: 4 attempts of 2.3 s fit in 10 s (3 of 2.9 s did before: 0.6, 0.6, 0.9,
  # 0.8); fewer are up at the first attempt (150 of 200 in turn against 164) but a fourth
  # attempt saves the rest (bench_fall: 199/200 within 10 s sim against 198/200).
  steps:
    - name: straighten        # every leg straight (upside down: pointing at the sky)
      duration: 0.4
      odd: {upper: 0.0, lower: 0.0}
      pushers: {upper: 0.0, lower: 0.0}
    - name: push              # the pushers swing out and press the ground over the rim
      duration: 0.6
      odd: {upper: 0.0, lower: 0.0}
      pushers: {upper: -1.55, lower: 1.57}
    - name: curl              # knees fully in: a body left on its rim rolls onto its feet
      # a body still rolling when the stand starts is often thrown back onto its side
      # (bench_fall --count 50 --verbose, the attempts column: 39 of 50 trials up at the
      # first attempt after a 0.6 s curl, 42 after 0.9 s; 0.7 s with the shorter attempts)
      duration: 0.7
      odd: {upper: -0.8, lower: -2.9}
      pushers: {upper: -0.8, lower: -2.9}
    - name: stand             # the course's standing pose (end of the init sequence)
      duration: 0.6
      odd: {upper: -1.55, lower: -1.55}
      pushers: {upper: -1.55, lower: -1.55}
  max_attempts: 4             # attempts (2.3 s each) before giving up (then cooldown, then again if fallen)
  cooldown: 2.0               # s
  # The first attempt's odd leg: highest (the leg on the side of the body that is highest, so
  # the pushers are on the low side, nearest the ground they press), lowest, or in_turn (the
  # first in name order); the retries take the next legs in name order. bench_fall with the
  # steps above: highest 199/200, 160 up at the first attempt, 6 needing 3 or 4 attempts;
  # in_turn 199/200, 150, 9.
  odd_leg: highest
