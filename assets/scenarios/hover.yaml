# Hover at 1 m with the PD cascade, recovering from a start 0.3 m off the set point
# and yawed 10 degrees.
name: hover
duration_s: 10
initial:
  p_W_m: [0.2, -0.2, 0.8]
  euler_deg: [0, 0, 10]
controller:
  type: pd
reference:
  type: axes
  x: 0
  y: 0
  z: 1
  psi: 0
expectations:
  - no_collision: true
  - final_position: {p_W_m: [0, 0, 1], tolerance_m: 0.02}
  - max_tilt: 10
  - metric: {signal: z, name: steady_state_error, max: 0.005}
