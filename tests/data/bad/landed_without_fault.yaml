duration_s: 1
expectations:
  - landed: {within_m: 2}
