# Two vehicles head-on at the same altitude. Each flies toward the other's start at
# 2 m/s on a straight-line waypoint leg; neither gives way, so their rotors strike
# about half way, and the expectation names both.
name: swarm_head_on
duration_s: 5
vehicles:
  - name: red
    initial: {p_W_m: [-3, 0, 2]}
    reference:
      type: waypoints
      travel_speed_m_s: 2.0
      waypoints:
        - {p_W_m: [-3, 0, 2], dwell_s: 0.5}
        - {p_W_m: [3, 0, 2], dwell_s: 0}
  - name: blue
    initial: {p_W_m: [3, 0, 2], euler_deg: [0, 0, 180]}
    reference:
      type: waypoints
      travel_speed_m_s: 2.0
      waypoints:
        - {p_W_m: [3, 0, 2], psi_rad: 3.141592653589793, dwell_s: 0.5}
        - {p_W_m: [-3, 0, 2], psi_rad: 3.141592653589793, dwell_s: 0}
expectations:
  - collides_with: {vehicle: red, name: blue, part: rotor_1}
  - collides_with: {vehicle: blue, name: red, part: rotor_1}
  - no_collision: {before_s: 2.0}
