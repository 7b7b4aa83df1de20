controller:
  type: sitl
  stack: inav
  rc_us: [[0, 1500, 1500, 1000, 1500, 1000, 1000, 1000, 1000]]
