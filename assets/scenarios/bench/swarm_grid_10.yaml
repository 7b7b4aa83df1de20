# bench/bench_swarm's grid of 10 vehicles, 2 m apart at 10 m: each the full tick of
# full_tick.yaml (the PD every tick on noisy sensors at their default rates, a 100 Hz
# log), holding its position. Side by side, no vehicle is in another's wake, but the
# downwash is still evaluated for every pair. Also a test: every vehicle holds.
name: bench_swarm_grid_10
duration_s: 2
control_rate_hz: 1000
outputs:
  telemetry_decimation: 10
vehicles:
  - {name: v00, initial: {p_W_m: [-4, -1, 10]}, sensors: {noise: true, measurement: sensors}}
  - {name: v01, initial: {p_W_m: [-2, -1, 10]}, sensors: {noise: true, measurement: sensors}}
  - {name: v02, initial: {p_W_m: [0, -1, 10]}, sensors: {noise: true, measurement: sensors}}
  - {name: v03, initial: {p_W_m: [2, -1, 10]}, sensors: {noise: true, measurement: sensors}}
  - {name: v04, initial: {p_W_m: [4, -1, 10]}, sensors: {noise: true, measurement: sensors}}
  - {name: v05, initial: {p_W_m: [-4, 1, 10]}, sensors: {noise: true, measurement: sensors}}
  - {name: v06, initial: {p_W_m: [-2, 1, 10]}, sensors: {noise: true, measurement: sensors}}
  - {name: v07, initial: {p_W_m: [0, 1, 10]}, sensors: {noise: true, measurement: sensors}}
  - {name: v08, initial: {p_W_m: [2, 1, 10]}, sensors: {noise: true, measurement: sensors}}
  - {name: v09, initial: {p_W_m: [4, 1, 10]}, sensors: {noise: true, measurement: sensors}}
expectations:
  - no_collision: true
  - max_tilt: 5
  - min_separation: {min_m: 1.9}
