duration_s: 1
control_rate_hz: 1000
controller:
  type: sitl
  stack: ardupilot
  rc_us:
    - [0.0, 1500, 1500, 1000, 1500, 1000, 1000, 1000, 1000]
faults:
  - {kind: gps_jump, offset_W_m: [10, 0, 0], at_s: 0.5}
