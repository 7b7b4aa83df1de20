# A transit at 2 m/s along x at 3 m, SE(3) on the EKF's estimate (docs/estimation.md)
# from the default sensors with their noise on. At 5 s the GPS receiver's position jumps
# 15 m to the side (a multipath or a spoofer's step, docs/faults.md) for 3 s. The jump is
# 7 sigma of the filter's position innovation: every fix of it fails the gate, the filter
# dead-reckons on the IMU, the barometer and the magnetometer, and the vehicle keeps its
# track; the fixes after the jump pass the gate again.
name: gps_jump_transit
duration_s: 14
seed: 3
initial:
  p_W_m: [0, 0, 3]
sensors:
  noise: true
  measurement: estimate
controller:
  type: se3
reference:
  type: axes
  x: {type: ramp, t_start_s: 1, t_end_s: 11, initial: 0, final: 20}
  y: 0
  z: 3
faults:
  - kind: gps_jump
    offset_W_m: [0, 15, 0]
    at_s: 5
    end_s: 8
expectations:
  - no_collision: true
  - metric: {signal: y, name: max_error, max: 0.5}
  - final_position: {p_W_m: [20, 0, 3], tolerance_m: 0.5}
