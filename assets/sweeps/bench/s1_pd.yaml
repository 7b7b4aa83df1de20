# bench/bench_sweep: 1000 samples of the paper's S1 with PD (15 s of flight each) under
# the robustness sweep's variations (../s1_robustness.yaml), for the throughput figure.
name: bench_s1_pd
scenario: ../../scenarios/paper/s1_altitude_pd.yaml
samples: 1000
seed: 2026
set: [sensors.noise=true, sensors.measurement=sensors]
vary:
  - {key: controller.mass_error, uniform: {low: -0.2, high: 0.2}}
  - {key: airframe.inertia_kg_m2, mode: scale, uniform: {low: 0.8, high: 1.2}}
  - {key: airframe.motor.time_constant_s, uniform: {low: 0.01, high: 0.05}}
