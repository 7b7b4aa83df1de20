# The default airframe with its rotors in the "x" layout (docs/conventions.md): rotor 1
# front right, the mesh meshes/quadcopter_x.glb. The PD commands U, which the X mixer
# turns into rotor speeds, so the flight equals the "+" airframe's wherever neither
# saturates (tests/python/test_airframes.py). Hover at 2 m, then steps of 2 m in x at
# t = 2 s, 2 m in y at t = 7 s and 1 m in z at t = 12 s.
name: x_layout_steps
duration_s: 17
airframe:
  layout: x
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
