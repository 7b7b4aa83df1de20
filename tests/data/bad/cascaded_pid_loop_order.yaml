# The cascaded PID: a velocity loop not faster than the position loop it serves.
duration_s: 1
controller:
  type: cascaded_pid
  gains: {velocity_xy_kp_1_s: 1.5}
