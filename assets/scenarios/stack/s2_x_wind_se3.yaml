# The paper's S2 (a 5 m step in x at t = 3 s, hovering at 5 m) in a constant 5 m/s wind
# along x, flown by the geometric SE(3) controller (docs/controllers.md, "Geometric
# SE(3)"). Its position integral, which runs only inside the position error's cut (1 m)
# and while the thrust is inside its band, holds the set point against the drag: the
# paper's PD sits 0.72 m off here (quadsim paper, report.md's wind section); this one is
# 5.5e-7 m off at the end, overshoots 0.04 % and settles in 4.41 s.
name: s2_x_wind_se3
duration_s: 15
initial:
  p_W_m: [0, 0, 5]
world:
  wind: {mean_W_m_s: [5, 0, 0]}
controller:
  type: se3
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
