# A rotor clips a pole: the pole stands 0.3 m to the side of the flight line, inside the
# rotor 4 disc (0.105..0.345 m out along +y) but clear of arm, motor and leg.
name: pole
duration_s: 5
initial:
  p_W_m: [0, 0, 1]
world:
  obstacles:
    - {name: pole, shape: cylinder, radius_m: 0.02, half_height_m: 1.5, p_W_m: [1.5, 0.3, 1.5]}
controller:
  type: pd
reference:
  type: waypoints
  travel_speed_m_s: 0.5
  waypoints:
    - {p_W_m: [0, 0, 1], dwell_s: 0.5}
    - {p_W_m: [3, 0, 1], dwell_s: 0}
expectations:
  - collides_with: {name: pole, part: rotor_4}
