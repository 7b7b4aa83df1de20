# The paper's S1 (Section 3.1, Fig. 7) with the pd controller: from rest on the
# ground, rotors at hover speed and the set point at the rest height, a step to
# z = 5 m at t = 1 s. Bounds are the study's specification (docs/controllers.md).
name: s1_altitude_pd
duration_s: 15
initial:
  p_W_m: [0, 0, 0.081]
controller:
  type: pd
reference:
  type: axes
  z: {type: step, t_s: 1.0, initial: 0.081, final: 5.0}
expectations:
  - metric: {signal: z, name: settling_time_s, max: 5}
  - metric: {signal: z, name: overshoot_percent, max: 5}
  - metric: {signal: z, name: steady_state_error, max: 0.005}
  - no_collision: {after_s: 1.5}
  - max_tilt: 1
