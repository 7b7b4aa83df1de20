# bench/bench_swarm's grid of 1 vehicle, 2 m apart at 10 m: each the full tick of
# full_tick.yaml (the PD every tick on noisy sensors at their default rates, a 100 Hz
# log), holding its position. Side by side, no vehicle is in another's wake, but the
# downwash is still evaluated for every pair. Also a test: every vehicle holds.
name: bench_swarm_grid_1
duration_s: 2
control_rate_hz: 1000
outputs:
  telemetry_decimation: 10
vehicles:
  - {name: v00, initial: {p_W_m: [0, 0, 10]}, sensors: {noise: true, measurement: sensors}}
expectations:
  - no_collision: true
  - max_tilt: 5
