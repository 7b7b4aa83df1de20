initial:
  p_W_m: [0, 1]
