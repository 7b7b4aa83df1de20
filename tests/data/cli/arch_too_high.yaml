# An expected failure: the arch of assets/scenarios/collision/arch.yaml, flown 0.35 m
# higher, where the opening is narrower than the vehicle. Expect exit code 1.
name: arch_too_high
duration_s: 8
initial:
  p_W_m: [0, -2, 0.75]
world:
  obstacles:
    - {name: arch, shape: mesh, file: meshes/arch.stl, p_W_m: [0, 0, 0]}
controller:
  type: pd
reference:
  type: waypoints
  travel_speed_m_s: 0.8
  waypoints:
    - {p_W_m: [0, -2, 0.75], dwell_s: 0.5}
    - {p_W_m: [0, 2, 0.75], dwell_s: 0}
expectations:
  - no_collision: true
  - collides_with: {name: arch, after_s: 2.0, before_s: 4.0}
