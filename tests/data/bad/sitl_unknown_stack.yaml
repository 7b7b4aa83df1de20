controller:
  type: sitl
  stack: px4
  rc_us: [[0, 1500, 1500, 1000, 1500, 1000, 1000, 1000, 1000]]
