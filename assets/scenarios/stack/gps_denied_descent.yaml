# A descent from 8 m to 0.5 m without GPS (a dropout for the whole flight), SE(3) on the
# EKF's estimate from the IMU, the barometer, the magnetometer and the rangefinder, which
# the filter fuses as the height above the flat ground (estimator.fuse_rangefinder,
# docs/estimation.md). Measured: held 8.4 mm from 0.5 m after 22 s, RMS height error
# 1.2 cm over the flight; horizontally it dead-reckons, 0.63 m off at the end (the
# filter's own 3-sigma bound there: 7.8 m). Without the rangefinder
# (--set sensors.estimator.fuse_rangefinder=false) the barometer's drift leaves it 0.39 m
# high, and the initial tilt error (0.054 rad, 2.7 sigma of the alignment) that the range
# would have pinned down drives it 27 m away.
name: gps_denied_descent
duration_s: 30
seed: 2
initial:
  p_W_m: [0, 0, 8]
sensors:
  noise: true
  measurement: estimate
  gps: {dropouts: [{start_s: 0, end_s: 1000}]}
  estimator: {fuse_rangefinder: true}
controller:
  type: se3
reference:
  type: axes
  z: {type: ramp, t_start_s: 5, t_end_s: 20, initial: 8, final: 0.5}
expectations:
  - no_collision: true
  - final_position: {p_W_m: [0, 0, 0.5], tolerance_m: 1.0}
  - metric: {signal: z, name: max_error, max: 0.03, after_s: 22}
  - metric: {signal: z, name: rms_error, max: 0.03}
