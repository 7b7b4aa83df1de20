# The X500 preset (docs/airframes.md): 2 kg, "x", PX4's Gazebo x500 numbers, flown by the
# default PD (its poles adapt to the mass and inertia). Hover at 2 m, then steps of 2 m in
# x at t = 2 s, 2 m in y at t = 7 s and 1 m in z at t = 12 s.
name: x500_steps
duration_s: 17
airframe: x500
initial:
  p_W_m: [0, 0, 2]
controller:
  type: pd
reference:
  type: axes
  x: {type: step, t_s: 2.0, initial: 0.0, final: 2.0}
  y: {type: step, t_s: 7.0, initial: 0.0, final: 2.0}
  z: {type: step, t_s: 12.0, initial: 2.0, final: 3.0}
expectations:
  - no_collision: true
  - final_position: {p_W_m: [2, 2, 3], tolerance_m: 0.05}
  - max_tilt: 30
