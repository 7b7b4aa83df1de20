# The gap of collision/gap.yaml at the Crazyflie's scale (docs/airframes.md): 0.30 m
# between two walls, which the 27 g "x" (its rotors' tips 0.066 m from its axis) flies
# through at 0.5 m/s with the PD of crazyflie2_steps.yaml.
name: crazyflie2_gap
duration_s: 8
airframe: crazyflie2
initial:
  p_W_m: [-1, 0, 0.5]
world:
  obstacles:
    - {name: wall_left, shape: box, half_extents_m: [0.05, 0.5, 0.5], p_W_m: [0, 0.65, 0.5]}
    - {name: wall_right, shape: box, half_extents_m: [0.05, 0.5, 0.5], p_W_m: [0, -0.65, 0.5]}
controller:
  type: pd
  config:
    loops:
      x: {poles_rad_s: [0.8, 2.0], derivative_filter_rad_s: 30.0}
      y: {poles_rad_s: [0.8, 2.0], derivative_filter_rad_s: 30.0}
      z: {poles_rad_s: [2.0, 8.0], derivative_filter_rad_s: 30.0}
      phi: {poles_rad_s: [5.0, 12.0], derivative_filter_rad_s: 100.0}
      theta: {poles_rad_s: [5.0, 12.0], derivative_filter_rad_s: 100.0}
      psi: {poles_rad_s: [2.0, 8.0], derivative_filter_rad_s: 100.0}
    limits: {tilt_max_rad: 0.3, min_tilt_cos: 0.5}
reference:
  type: waypoints
  travel_speed_m_s: 0.5
  waypoints:
    - {p_W_m: [-1, 0, 0.5], dwell_s: 0.5}
    - {p_W_m: [1, 0, 0.5], dwell_s: 0}
expectations:
  - no_collision: true
  - min_clearance: {obstacles: [wall_left, wall_right], min_m: 0.05}
  - final_position: {p_W_m: [1, 0, 0.5], tolerance_m: 0.03}
