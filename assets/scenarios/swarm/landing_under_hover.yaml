# One vehicle lands on a platform (top at z = 0.5 m) while another hovers 2.5 m above
# the platform's centre: the lander descends through the hoverer's wake, which pushes it
# down, and settles on its legs. The hoverer's rangefinder sees the lander below it.
name: swarm_landing_under_hover
duration_s: 14
world:
  obstacles:
    - {name: platform, shape: box, half_extents_m: [0.5, 0.5, 0.25], p_W_m: [1.5, 0, 0.25]}
vehicles:
  - name: lander
    initial: {p_W_m: [0, 0, 1.5]}
    reference:
      type: waypoints
      travel_speed_m_s: 0.5
      waypoints:
        - {p_W_m: [0, 0, 1.5], dwell_s: 0.5}
        - {p_W_m: [1.5, 0, 1.5], dwell_s: 2.0}
        - {p_W_m: [1.5, 0, 0.5], dwell_s: 0}
  - name: hover
    initial: {p_W_m: [1.5, 0, 3.0]}
expectations:
  - collides_with: {vehicle: lander, name: platform}
  - no_collision: {ignore: [platform]}
  - min_separation: {min_m: 1.2}
  - metric: {vehicle: lander, signal: z, name: max_error, min: 0.01, after_s: 4.0, before_s: 5.5}
  - final_position: {vehicle: lander, p_W_m: [1.5, 0, 0.58], tolerance_m: 0.05}
  - final_position: {vehicle: hover, p_W_m: [1.5, 0, 3.0], tolerance_m: 0.02}
