# The gap in a steady 5 m/s crosswind, flown by the example's PID. The drag on the wind
# needs D w / m = 2.7 m/s^2 of sideways acceleration: the integral term finds it while
# the vehicle waits before the gap, and holds the centre line through it, where the
# paper's PD would sit 0.72 m off it and hit a wall (docs/controllers.md).
name: wind_gap_pid
duration_s: 14
initial:
  p_W_m: [-2, 0, 1]
world:
  wind: {mean_W_m_s: [0, 5, 0]}
  obstacles:
    - {name: wall_left, shape: box, half_extents_m: [0.25, 1.0, 1.0], p_W_m: [0, 1.65, 1]}
    - {name: wall_right, shape: box, half_extents_m: [0.25, 1.0, 1.0], p_W_m: [0, -1.65, 1]}
controller:
  type: pid
  position_ki_1_s3: 1.5
reference:
  type: waypoints
  travel_speed_m_s: 1.0
  waypoints:
    - {p_W_m: [-2, 0, 1], dwell_s: 6}
    - {p_W_m: [2, 0, 1], dwell_s: 0}
expectations:
  - no_collision: true
  - min_clearance: {obstacles: [wall_left, wall_right], min_m: 0.2}
  - final_position: {p_W_m: [2, 0, 1], tolerance_m: 0.05}
  - metric: {signal: y, name: max_error, max: 0.1, after_s: 6}
