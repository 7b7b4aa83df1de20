# The SE(3) controller: an attitude loop not faster than the position loop it serves.
duration_s: 1
controller:
  type: se3
  gains: {attitude_roll_pitch_kp_1_s2: 40}
