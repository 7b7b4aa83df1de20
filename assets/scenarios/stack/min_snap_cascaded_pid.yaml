# A minimum-snap trajectory (docs/controllers.md, "Minimum-snap references") through five
# points at a mean 1 m/s, flown by the cascaded PID with the trajectory's velocity and
# acceleration fed forward, in a 3 m/s wind: from rest at the first point (leaving at 3 s,
# once the integral holds the wind) to rest back at it. Measured: RMS error x 8.4 cm,
# y 5.6 cm, z 1.3 cm (4.9, 5.6, 1.4 cm in still air: the drag's change with the airspeed
# is what the integral follows late), tilt at most 18.8 deg, 3 mm off at the end.
name: min_snap_cascaded_pid
duration_s: 22
initial:
  p_W_m: [0, 0, 1]
world:
  wind: {mean_W_m_s: [3, 0, 0]}
controller:
  type: cascaded_pid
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
  - final_position: {p_W_m: [0, 0, 1], tolerance_m: 0.02}
  - metric: {signal: x, name: rms_error, max: 0.12}
  - metric: {signal: y, name: rms_error, max: 0.08}
  - metric: {signal: z, name: rms_error, max: 0.02}
  - max_tilt: 25
