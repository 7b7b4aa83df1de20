# The gap of collision/gap.yaml (1.3 m between two walls) flown by the X500 preset
# (docs/airframes.md): its rotors' tips 0.386 m from its axis, the default mesh scaled by
# its arm (0.246 m / 0.225 m), 0.26 m to spare on each side.
name: x500_gap
duration_s: 8
airframe: x500
initial:
  p_W_m: [-2, 0, 1]
world:
  obstacles:
    - {name: wall_left, shape: box, half_extents_m: [0.25, 1.0, 1.0], p_W_m: [0, 1.65, 1]}
    - {name: wall_right, shape: box, half_extents_m: [0.25, 1.0, 1.0], p_W_m: [0, -1.65, 1]}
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
  - min_clearance: {obstacles: [wall_left, wall_right], min_m: 0.2}
  - final_position: {p_W_m: [2, 0, 1], tolerance_m: 0.1}
