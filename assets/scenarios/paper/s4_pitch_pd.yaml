# The paper's S4 (Section 3.4, Fig. 10) with the pd controller: a pitch sine of 1 rad
# at 1 rad/s, tracked directly by the attitude loop while the altitude is held at 5 m.
# Bound: RMS error over [2 s, 10 s] (docs/controllers.md).
name: s4_pitch_pd
duration_s: 10
initial:
  p_W_m: [0, 0, 5]
controller:
  type: pd
reference:
  type: axes
  attitude_direct: true
  z: 5
  theta: {type: sine, amplitude: 1.0, frequency_rad_s: 1.0}
expectations:
  - metric: {signal: theta, name: rms_error, max: 0.05, after_s: 2, before_s: 10}
  - no_collision: true
