# Land on a raised platform (top at z = 0.5 m): fly over it, descend, and sit on the legs
# (the centre of mass rests 0.08 m above the top). The set point is a little below the
# resting height, so the vehicle presses on the platform instead of hovering over it.
name: platform
duration_s: 12
initial:
  p_W_m: [0, 0, 1.2]
world:
  obstacles:
    - {name: platform, shape: box, half_extents_m: [0.5, 0.5, 0.25], p_W_m: [1.5, 0, 0.25]}
controller:
  type: pd
reference:
  type: waypoints
  travel_speed_m_s: 0.5
  waypoints:
    - {p_W_m: [0, 0, 1.2], dwell_s: 0.5}
    - {p_W_m: [1.5, 0, 1.2], dwell_s: 2.0}
    - {p_W_m: [1.5, 0, 0.5], dwell_s: 0}
expectations:
  - collides_with: platform
  - no_collision: {ignore: [platform]}
  - max_tilt: {max_deg: 10, after_s: 7.0}
  - final_position: {p_W_m: [1.5, 0, 0.58], tolerance_m: 0.05}
