# The gap of collision/gap.yaml (1.3 m between two walls) flown by the "x" airframe
# (meshes/quadcopter_x.glb). Across y the X is 0.56 m wide (its rotors' centres
# l / sqrt 2 = 0.159 m either side, their radius 0.12 m) against the "+"'s 0.69 m;
# min_clearance subtracts the radius of the vehicle's bounding sphere, 0.345 m for both.
name: x_layout_gap
duration_s: 8
airframe:
  layout: x
initial:
  p_W_m: [-2, 0, 1]
world:
  obstacles:
    - {name: wall_left, shape: box, half_extents_m: [0.25, 1.0, 1.0], p_W_m: [0, 1.65, 1]}
    - {name: wall_right, shape: box, half_extents_m: [0.25, 1.0, 1.0], p_W_m: [0, -1.65, 1]}
controller:
  type: pd
reference:
  type: waypoints
  travel_speed_m_s: 1.0
  waypoints:
    - {p_W_m: [-2, 0, 1], dwell_s: 0.5}
    - {p_W_m: [2, 0, 1], dwell_s: 0}
expectations:
  - no_collision: true
  - min_clearance: {obstacles: [wall_left, wall_right], min_m: 0.2}
  - final_position: {p_W_m: [2, 0, 1], tolerance_m: 0.1}
