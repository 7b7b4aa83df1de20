# The paper's S2 (Section 3.2, Fig. 8) with the pd controller: hovering at 5 m, a
# 5 m step in x at t = 3 s while the altitude is held. Bounds are the study's
# specification (docs/controllers.md).
name: s2_x_pd
duration_s: 15
initial:
  p_W_m: [0, 0, 5]
controller:
  type: pd
reference:
  type: axes
  z: 5
  x: {type: step, t_s: 3.0, initial: 0.0, final: 5.0}
expectations:
  - metric: {signal: x, name: settling_time_s, max: 6}
  - metric: {signal: x, name: overshoot_percent, max: 10}
  - metric: {signal: x, name: steady_state_error, max: 0.02}
  - metric: {signal: z, name: max_error, max: 0.15}
  - no_collision: true
