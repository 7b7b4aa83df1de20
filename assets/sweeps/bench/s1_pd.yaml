# bench/bench_sweep: 1000 samples of the paper's S1 with PD (15 s of flight each), the
# plant varied as in ../s1_robustness.yaml (the mass the controller believes, the inertia,
# the motor time constant) but on truth measurements, so that every sample flies: the
# throughput of the sweep's flights. (With the robustness sweep's sensor noise, samples
# with slow motors crash and lie on the ground in contact; docs/sweeps.md gives that
# figure too.)
name: bench_s1_pd
scenario: ../../scenarios/paper/s1_altitude_pd.yaml
samples: 1000
seed: 2026
vary:
  - {key: controller.mass_error, uniform: {low: -0.2, high: 0.2}}
  - {key: airframe.inertia_kg_m2, mode: scale, uniform: {low: 0.8, high: 1.2}}
  - {key: airframe.motor.time_constant_s, uniform: {low: 0.01, high: 0.05}}
