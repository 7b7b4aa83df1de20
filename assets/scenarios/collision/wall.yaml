# Fly into a wall: the set point lies behind it. The run stops at the first contact.
name: wall
duration_s: 6
stop_on_first_contact: true
initial:
  p_W_m: [0, 0, 1]
world:
  obstacles:
    - {name: wall, shape: box, half_extents_m: [0.1, 2.0, 1.5], p_W_m: [2, 0, 1.5]}
controller:
  type: pd
reference:
  type: waypoints
  travel_speed_m_s: 1.0
  waypoints:
    - {p_W_m: [0, 0, 1], dwell_s: 0.5}
    - {p_W_m: [4, 0, 1], dwell_s: 0}
expectations:
  - collides_with: {name: wall, after_s: 2.0, before_s: 2.6}
