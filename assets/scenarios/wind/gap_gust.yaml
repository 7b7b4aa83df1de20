# The collision suite's gap (1.3 m between two walls, 0.3 m to spare on each side) with a
# 1 - cos crosswind gust of 3 m/s along +y that builds up while the vehicle is between
# the walls (MIL-F-8785C discrete gust: 1.5 m at 5 m/s, 0.3 s, from t = 2.0 s) and ends
# the same way from t = 3.3 s. It still passes, pushed 0.30 m sideways, with 0.10 m to
# spare where the calm flight has 0.3 m.
name: gap_gust
duration_s: 8
initial:
  p_W_m: [-2, 0, 1]
world:
  obstacles:
    - {name: wall_left, shape: box, half_extents_m: [0.25, 1.0, 1.0], p_W_m: [0, 1.65, 1]}
    - {name: wall_right, shape: box, half_extents_m: [0.25, 1.0, 1.0], p_W_m: [0, -1.65, 1]}
  wind:
    gusts:
      - {amplitude_m_s: [0, 3, 0], length_m: [1.5, 1.5, 1.5], start_s: [2.0, 2.0, 2.0], speed_m_s: 5}
      - {amplitude_m_s: [0, -3, 0], length_m: [1.5, 1.5, 1.5], start_s: [3.3, 3.3, 3.3], speed_m_s: 5}
controller:
  type: pd
reference:
  type: waypoints
  travel_speed_m_s: 1.0
  waypoints:
    - {p_W_m: [-2, 0, 1], dwell_s: 0.5}
    - {p_W_m: [2, 0, 1], dwell_s: 0}
expectations:
  - no_collision: true
  - min_clearance: {obstacles: [wall_left, wall_right], min_m: 0.08}
  - metric: {signal: y, name: max_error, max: 0.35}
  - final_position: {p_W_m: [2, 0, 1], tolerance_m: 0.1}
