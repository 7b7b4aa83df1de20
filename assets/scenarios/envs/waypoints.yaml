# quadsim.envs.WaypointEnv: a square at 1.5 m, each corner 2 m from the last, at 0.8 m/s,
# the set point moving along it; the observation's position error is to the set point.
name: env_waypoints
duration_s: 14
initial:
  p_W_m: [0, 0, 1.5]
reference:
  type: waypoints
  travel_speed_m_s: 0.8
  waypoints:
    - {p_W_m: [0, 0, 1.5], dwell_s: 0.5}
    - {p_W_m: [2, 0, 1.5], dwell_s: 0.5}
    - {p_W_m: [2, 2, 1.5], dwell_s: 0.5}
    - {p_W_m: [0, 2, 1.5], dwell_s: 0.5}
    - {p_W_m: [0, 0, 1.5], dwell_s: 0}
expectations:
  - no_collision: true
  - final_position: {p_W_m: [0, 0, 1.5], tolerance_m: 0.05}
