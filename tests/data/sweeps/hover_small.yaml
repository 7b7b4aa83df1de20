# A short hover sweep for the tests (tests/scenario/test_sweep.cpp, tests/cli/sweep.sh):
# the mass the controller believes off by up to 30 %, the start dispersed, noisy pose
# sensor and gyro, PD and fuzzy: some samples pass and some fail.
name: hover_small
scenario:
  duration_s: 1.5
  initial: {p_W_m: [0, 0, 1]}
  sensors: {noise: true, measurement: sensors}
  reference: {type: axes, z: 1.2}
  expectations:
    - metric: {signal: z, name: rms_error, max: 0.02, after_s: 1}
samples: 6
seed: 11
vary:
  - {key: controller.mass_error, uniform: {low: -0.3, high: 0.3}}
  - {key: "initial.p_W_m[0]", mode: offset, normal: {mean: 0, std: 0.1, clip: [-0.2, 0.2]}}
  - {key: controller.type, grid: [pd, fuzzy]}
