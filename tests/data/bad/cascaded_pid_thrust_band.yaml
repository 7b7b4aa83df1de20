# The cascaded PID: a thrust band upside down.
duration_s: 1
controller:
  type: cascaded_pid
  limits: {thrust_min_fraction: 0.95}
