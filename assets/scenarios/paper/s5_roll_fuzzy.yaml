# The paper's S5 (Section 3.4, Fig. 11) with the fuzzy controller: a roll sine of 1 rad
# at 1 rad/s, tracked directly by the attitude loop while the altitude is held at 5 m.
# Bound: RMS error over [2 s, 10 s] (docs/controllers.md).
name: s5_roll_fuzzy
duration_s: 10
initial:
  p_W_m: [0, 0, 5]
controller:
  type: fuzzy
reference:
  type: axes
  attitude_direct: true
  z: 5
  phi: {type: sine, amplitude: 1.0, frequency_rad_s: 1.0}
expectations:
  - metric: {signal: phi, name: rms_error, max: 0.1, after_s: 2, before_s: 10}
  - no_collision: true
