# A figure-eight at 3 m (x = 3 sin(0.5 t), y = 1.5 sin(t): 2.1 m/s at the crossing) in
# moderate Dryden turbulence (sigma 3 m/s at this height), flown by the geometric SE(3)
# controller on the EKF's estimate (docs/estimation.md) from the default sensors with
# their noise on: ADIS16448 IMU at 1 kHz, NEO-M8 class GPS at 10 Hz, MS5611 barometer,
# magnetometer. The reference's velocity, acceleration, jerk and snap are fed forward.
# RMS error x 0.158, y 0.204, z 0.115 m; the same gusts on truth
# (--set sensors.measurement=truth): 0.083, 0.036, 0.042 m; the cascaded PID on the
# estimate (--set controller.type=cascaded_pid): 0.251, 0.205, 0.159 m. Max tilt 34.8 deg,
# in a gust at 0.7 s. tests/scenario/test_estimator.cpp flies it for 100 seeds against
# the filter's chi-square bands.
name: figure_eight_ekf
duration_s: 30
seed: 1
initial:
  p_W_m: [0, 0, 3]
  v_W_m_s: [1.5, 1.5, 0]  # on the figure at t = 0
world:
  wind:
    turbulence: {intensity: moderate}
sensors:
  noise: true
  measurement: estimate
controller:
  type: se3
reference:
  type: axes
  x: {type: sine, amplitude: 3, frequency_rad_s: 0.5}
  y: {type: sine, amplitude: 1.5, frequency_rad_s: 1.0}
  z: 3
expectations:
  - no_collision: true
  - max_tilt: 40
  - metric: {signal: x, name: rms_error, max: 0.22}
  - metric: {signal: y, name: rms_error, max: 0.27}
  - metric: {signal: z, name: rms_error, max: 0.16}
