# The minimum-snap trajectory of min_snap_cascaded_pid.yaml (five points at a mean 1 m/s,
# in a 3 m/s wind) flown by the geometric SE(3) controller with the trajectory's velocity,
# acceleration, jerk and snap fed forward (docs/controllers.md, "Geometric SE(3)"): the
# jerk and snap give the body rates and angular accelerations the turns need, so the
# attitude no longer lags the changing acceleration. Measured: RMS error x 2.3 cm,
# y 2.0 cm, z 0.4 cm (1.4, 2.0, 0.4 cm in still air; the cascaded PID: 8.4, 5.6, 1.3 cm),
# 4e-8 m off at the end.
name: min_snap_se3
duration_s: 22
initial:
  p_W_m: [0, 0, 1]
world:
  wind: {mean_W_m_s: [3, 0, 0]}
controller:
  type: se3
reference:
  type: min_snap
  speed_m_s: 1.0
  t_start_s: 3.0
  points:
    - {p_W_m: [0, 0, 1]}
    - {p_W_m: [3, 1, 1.5]}
    - {p_W_m: [4, -1, 2]}
    - {p_W_m: [1, -2, 1.5]}
    - {p_W_m: [0, 0, 1]}
expectations:
  - no_collision: true
  - final_position: {p_W_m: [0, 0, 1], tolerance_m: 0.005}
  - metric: {signal: x, name: rms_error, max: 0.035}
  - metric: {signal: y, name: rms_error, max: 0.03}
  - metric: {signal: z, name: rms_error, max: 0.008}
  - max_tilt: 25
