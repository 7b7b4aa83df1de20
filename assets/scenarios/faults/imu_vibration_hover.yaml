# A hover at 2 m, SE(3) on the EKF's estimate from the default sensors with their noise
# on. At 3 s the IMU starts to feel an 80 Hz vibration (a loose mount or a damaged
# propeller, docs/faults.md): 4 m/s^2 along z_B and 0.05 rad/s about x_B and y_B, sampled
# at the IMU's 1 kHz. Zero mean and fast, it averages out in the filter's integration:
# after 3 s the largest errors are 0.267 m in z and 0.223 m in x, against 0.245 m and
# 0.223 m without the vibration (the receiver's own drift is most of both). The same
# amplitude at a frequency the flight has, 3 Hz and 20 m/s^2
# (--set faults[0].frequency_hz=3 --set faults[0].accel_amplitude_B_m_s2=[0,0,20]), is
# taken for motion: the vehicle hits the ground at 4.86 s.
name: imu_vibration_hover
duration_s: 10
seed: 6
initial:
  p_W_m: [0, 0, 2]
sensors:
  noise: true
  measurement: estimate
controller:
  type: se3
reference:
  type: axes
  z: 2
faults:
  - kind: imu_vibration
    frequency_hz: 80
    accel_amplitude_B_m_s2: [0, 0, 4]
    gyro_amplitude_B_rad_s: [0.05, 0.05, 0]
    at_s: 3
expectations:
  - no_collision: true
  - max_tilt: {max_deg: 5, after_s: 3}
  - metric: {signal: z, name: max_error, max: 0.35, after_s: 3}
  - metric: {signal: x, name: max_error, max: 0.35, after_s: 3}
