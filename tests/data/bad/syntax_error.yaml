name: syntax_error
duration_s: 5
initial:
  p_W_m: [0, 0, 1
controller: {type: pd}
