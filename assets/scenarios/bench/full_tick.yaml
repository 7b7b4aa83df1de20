# The full tick that bench/bench_engine measures as (b): the PD controller at 1 kHz (a
# call every tick) on noisy sensors at their default rates (truth and IMU 1 kHz, pose
# 100 Hz, rangefinder 50 Hz, barometer 50 Hz, magnetometer 100 Hz, GPS 10 Hz), holding
# 10 m, with a 100 Hz log as the CLI writes it.
# It is also a test like every shipped scenario: it must hold its position.
name: bench_full_tick
duration_s: 5
control_rate_hz: 1000
initial:
  p_W_m: [0, 0, 10]
sensors:
  noise: true
  measurement: sensors
outputs:
  telemetry_decimation: 10
controller:
  type: pd
reference:
  type: axes
  z: 10
expectations:
  - final_position: {p_W_m: [0, 0, 10], tolerance_m: 0.05}
  - max_tilt: 5
