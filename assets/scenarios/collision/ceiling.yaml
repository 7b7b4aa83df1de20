# A climb stopped by a ceiling 2 m up: the set point is 3 m, the rotors touch first.
name: ceiling
duration_s: 6
initial:
  p_W_m: [0, 0, 1]
world:
  obstacles:
    - {name: ceiling, shape: box, half_extents_m: [2, 2, 0.1], p_W_m: [0, 0, 2.1]}
controller:
  type: pd
reference:
  type: axes
  z: {type: step, t_s: 0.5, initial: 1.0, final: 3.0}
expectations:
  - collides_with: ceiling
  - final_position: {p_W_m: [0, 0, 1.962], tolerance_m: 0.03}
