# The collision suite's gap (1.3 m between two walls, 0.3 m to spare on each side) in a
# steady 5 m/s crosswind along +y, flown by the cascaded PID: it hovers 5 s at the start
# while its velocity integral takes up the drag, then crosses at 1 m/s. Measured: 3.5 mm
# off in y before it leaves, at most 9.1 cm while crossing, 0.28 m clear of wall_left.
# The paper's PD (--set controller.type=pd) sits 0.97 m downwind and hits wall_left with
# rotor_1 at 6.6 s; SE(3) (--set controller.type=se3) crosses 0.4 mm off.
name: gap_crosswind_cascaded_pid
duration_s: 12
initial:
  p_W_m: [-2, 0, 1]
world:
  obstacles:
    - {name: wall_left, shape: box, half_extents_m: [0.25, 1.0, 1.0], p_W_m: [0, 1.65, 1]}
    - {name: wall_right, shape: box, half_extents_m: [0.25, 1.0, 1.0], p_W_m: [0, -1.65, 1]}
  wind: {mean_W_m_s: [0, 5, 0]}
controller:
  type: cascaded_pid
reference:
  type: waypoints
  travel_speed_m_s: 1.0
  waypoints:
    - {p_W_m: [-2, 0, 1], dwell_s: 5}
    - {p_W_m: [2, 0, 1], dwell_s: 0}
expectations:
  - no_collision: true
  - min_clearance: {obstacles: [wall_left, wall_right], min_m: 0.25}
  - metric: {signal: y, name: max_error, max: 0.12, after_s: 5}
  - metric: {signal: y, name: steady_state_error, max: 0.01, window_s: 1, after_s: 4, before_s: 5}
  - final_position: {p_W_m: [2, 0, 1], tolerance_m: 0.02}
