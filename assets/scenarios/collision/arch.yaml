# Fly through an arch, a static triangle mesh (assets/meshes/arch.stl): its opening is
# 1.6 m wide and 0.8 m tall, the vehicle 0.69 m across and 0.12 m tall. Ground contact
# would be a crash too, so nothing may be touched.
name: arch
duration_s: 8
initial:
  p_W_m: [0, -2, 0.4]
world:
  obstacles:
    - {name: arch, shape: mesh, file: meshes/arch.stl, p_W_m: [0, 0, 0]}
controller:
  type: pd
reference:
  type: waypoints
  travel_speed_m_s: 0.8
  waypoints:
    - {p_W_m: [0, -2, 0.4], dwell_s: 0.5}
    - {p_W_m: [0, 2, 0.4], dwell_s: 0}
expectations:
  - no_collision: true
  - final_position: {p_W_m: [0, 2, 0.4], tolerance_m: 0.1}
