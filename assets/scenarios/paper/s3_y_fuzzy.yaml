# The paper's S3 (Section 3.3, Fig. 9) with the fuzzy controller: hovering at 5 m, a
# 5 m step in y at t = 3 s while the altitude is held. Bounds are the study's
# specification (docs/controllers.md).
name: s3_y_fuzzy
duration_s: 15
initial:
  p_W_m: [0, 0, 5]
controller:
  type: fuzzy
reference:
  type: axes
  z: 5
  y: {type: step, t_s: 3.0, initial: 0.0, final: 5.0}
expectations:
  - metric: {signal: y, name: settling_time_s, max: 6}
  - metric: {signal: y, name: overshoot_percent, max: 10}
  - metric: {signal: y, name: steady_state_error, max: 0.02}
  - metric: {signal: z, name: max_error, max: 0.15}
  - no_collision: true
