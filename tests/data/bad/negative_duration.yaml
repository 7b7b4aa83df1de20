duration_s: -2
