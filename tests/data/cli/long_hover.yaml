# Long enough (10 min of sim time) to be interrupted with SIGINT part way.
name: long_hover
duration_s: 600
initial:
  p_W_m: [0, 0, 1]
