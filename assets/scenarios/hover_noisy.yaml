# Hover at 1 m with the PD flying on noisy sensors: mocap-like pose at 100 Hz and the
# IMU gyro at 1 kHz (engine/sensors.hpp defaults), seeded, so reruns are identical.
name: hover_noisy
duration_s: 10
seed: 1
initial:
  p_W_m: [0, 0, 1]
sensors:
  noise: true
  measurement: sensors
controller:
  type: pd
reference:
  type: axes
  z: 1
expectations:
  - no_collision: true
  - final_position: {p_W_m: [0, 0, 1], tolerance_m: 0.05}
  - max_tilt: 5
  - metric: {signal: z, name: rms_error, max: 0.02, after_s: 1}
