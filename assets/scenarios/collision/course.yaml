# A waypoint course through obstacles: a slalom between three pillars, over a crate and
# round a pole, keeping at least 0.2 m between the vehicle's bounding sphere and each
# obstacle.
name: course
duration_s: 30
initial:
  p_W_m: [0, 0, 1]
world:
  obstacles:
    - {name: pillar_1, shape: cylinder, radius_m: 0.15, half_height_m: 1.5, p_W_m: [1.5, 0.6, 1.5]}
    - {name: pillar_2, shape: cylinder, radius_m: 0.15, half_height_m: 1.5, p_W_m: [3.0, -0.6, 1.5]}
    - {name: pillar_3, shape: cylinder, radius_m: 0.15, half_height_m: 1.5, p_W_m: [4.5, 0.6, 1.5]}
    - {name: crate, shape: box, half_extents_m: [0.4, 0.4, 0.4], p_W_m: [6.0, 0, 0.4]}
    - {name: pole, shape: capsule, radius_m: 0.05, half_height_m: 1.0, p_W_m: [6.0, 1.8, 1.2]}
controller:
  type: pd
reference:
  type: waypoints
  travel_speed_m_s: 0.6
  waypoints:
    - {p_W_m: [0, 0, 1], dwell_s: 0.5}
    - {p_W_m: [1.5, -0.5, 1], dwell_s: 0.5}
    - {p_W_m: [3.0, 0.5, 1], dwell_s: 0.5}
    - {p_W_m: [4.5, -0.5, 1], dwell_s: 0.5}
    - {p_W_m: [6.0, 0, 1.8], dwell_s: 0.5}
    - {p_W_m: [7.2, 0.8, 1.2], dwell_s: 0.5}
    - {p_W_m: [7.2, 3.0, 1.2], dwell_s: 0.5}
    - {p_W_m: [5.0, 3.0, 1.2], dwell_s: 2}
expectations:
  - no_collision: true
  - min_clearance: {min_m: 0.2}
  - final_position: {p_W_m: [5.0, 3.0, 1.2], tolerance_m: 0.1}
