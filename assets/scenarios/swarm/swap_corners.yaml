# Four vehicles on the corners of a 4 m square swap corners diagonally. high and low
# swap first, at 3.5 m and 2.0 m: they meet over the square's centre 1.5 m apart, so
# low flies through high's wake and sags. Then east and west swap at 2.75 m on paths
# bent 0.7 m apart, after the first pair has cleared the centre. Nobody touches.
name: swarm_swap_corners
duration_s: 15
vehicles:
  - name: high
    initial: {p_W_m: [-2, -2, 3.5]}
    reference:
      type: waypoints
      travel_speed_m_s: 1.0
      waypoints:
        - {p_W_m: [-2, -2, 3.5], dwell_s: 1.0}
        - {p_W_m: [2, 2, 3.5], dwell_s: 0}
  - name: low
    initial: {p_W_m: [2, 2, 2.0]}
    reference:
      type: waypoints
      travel_speed_m_s: 1.0
      waypoints:
        - {p_W_m: [2, 2, 2.0], dwell_s: 1.0}
        - {p_W_m: [-2, -2, 2.0], dwell_s: 0}
  - name: east
    initial: {p_W_m: [2, -2, 2.75]}
    reference:
      type: waypoints
      travel_speed_m_s: 1.0
      waypoints:
        - {p_W_m: [2, -2, 2.75], dwell_s: 6.0}
        - {p_W_m: [0.5, 0.5, 2.75], dwell_s: 0}
        - {p_W_m: [-2, 2, 2.75], dwell_s: 0}
  - name: west
    initial: {p_W_m: [-2, 2, 2.75]}
    reference:
      type: waypoints
      travel_speed_m_s: 1.0
      waypoints:
        - {p_W_m: [-2, 2, 2.75], dwell_s: 6.0}
        - {p_W_m: [-0.5, -0.5, 2.75], dwell_s: 0}
        - {p_W_m: [2, -2, 2.75], dwell_s: 0}
expectations:
  - no_collision: true
  - min_separation: {min_m: 1.2}
  # The wake: low's altitude error while it passes under high, against east's at the
  # same speed with nobody above it.
  - metric: {vehicle: low, signal: z, name: max_error, min: 0.01, after_s: 3.0, before_s: 5.0}
  - metric: {vehicle: east, signal: z, name: max_error, max: 0.005, after_s: 7.0, before_s: 10.0}
  - final_position: {vehicle: high, p_W_m: [2, 2, 3.5], tolerance_m: 0.05}
  - final_position: {vehicle: low, p_W_m: [-2, -2, 2.0], tolerance_m: 0.05}
  - final_position: {vehicle: east, p_W_m: [-2, 2, 2.75], tolerance_m: 0.05}
  - final_position: {vehicle: west, p_W_m: [2, -2, 2.75], tolerance_m: 0.05}
