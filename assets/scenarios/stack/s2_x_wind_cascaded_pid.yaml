# The paper's S2 (a 5 m step in x at t = 3 s, hovering at 5 m) in a constant 5 m/s wind
# along x, flown by the cascaded PID (docs/controllers.md, "Cascaded PID"). Its velocity
# integral holds the set point against the drag: the paper's PD sits 0.72 m off here
# (quadsim paper, report.md's wind section), this one within 2 cm.
name: s2_x_wind_cascaded_pid
duration_s: 15
initial:
  p_W_m: [0, 0, 5]
world:
  wind: {mean_W_m_s: [5, 0, 0]}
controller:
  type: cascaded_pid
reference:
  type: axes
  z: 5
  x: {type: step, t_s: 3.0, initial: 0.0, final: 5.0}
expectations:
  - metric: {signal: x, name: steady_state_error, max: 0.02}
  - metric: {signal: x, name: settling_time_s, max: 6}
  - metric: {signal: x, name: overshoot_percent, max: 10}
  - metric: {signal: z, name: max_error, max: 0.15}
  - no_collision: true
