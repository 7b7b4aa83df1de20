# A steel column (3 m tall, 0.3 m square) beside the path, magnetised by the Earth's field
# along its length: a vertical dipole of 100 A m^2 at its middle (a long steel rod takes
# up about H / N of the field, tens to a hundred A m^2 for a column; docs/sensors.md).
# SE(3) flies past it at 0.9 m on the EKF's estimate; at the closest point the dipole
# adds 14 uT upward to the Earth's 48 uT. The filter's Mahalanobis gate (gate_sigma 5,
# docs/estimation.md) keeps the disturbed readings out: the roll estimate stays within
# 0.0046 rad of the truth and the path within 3.5 cm in y. With the gate open
# (--set sensors.estimator.gate_sigma=1e6) the readings tilt the estimate by 0.017 rad
# and the vehicle swerves 0.22 m.
name: steel_column_magnetometer
duration_s: 14
seed: 3
initial:
  p_W_m: [-3, 0, 1.5]
world:
  obstacles:
    - {name: steel_column, shape: box, half_extents_m: [0.15, 0.15, 1.5], p_W_m: [0, 0.9, 1.5]}
  site:
    magnetic_anomalies:
      - {p_W_m: [0, 0.9, 1.5], moment_W_A_m2: [0, 0, -100]}
sensors:
  noise: true
  measurement: estimate
controller:
  type: se3
reference:
  type: waypoints
  travel_speed_m_s: 1.0
  waypoints:
    - {p_W_m: [-3, 0, 1.5], dwell_s: 3}
    - {p_W_m: [3, 0, 1.5], dwell_s: 5}
expectations:
  - no_collision: true
  - min_clearance: {obstacles: [steel_column], min_m: 0.3}
  - metric: {signal: y, name: max_error, max: 0.08, after_s: 3}
  - metric: {signal: psi, name: max_error, max: 0.05}
  - final_position: {p_W_m: [3, 0, 1.5], tolerance_m: 0.3}
