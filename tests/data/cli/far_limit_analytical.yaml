# Valid on the analytical backend, which has no ground; on Bullet the ground square must
# outlast the position limit, so `--backend bullet` makes it invalid (option_errors.sh).
name: far_limit_analytical
duration_s: 0.5
backend: analytical
limits:
  max_position_m: 2.0e5
initial:
  p_W_m: [0, 0, 1]
