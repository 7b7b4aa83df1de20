# The paper's S1 (a 5 m altitude step, assets/scenarios/paper/) with PD and with fuzzy,
# 1000 samples each, every sample judged by its file's specification (docs/controllers.md):
#   - the mass the controller believes off by up to +-20 % (uniform; the airframe keeps its
#     mass, so this is a model error, as in the paper's robustness runs);
#   - the airframe's principal inertia scaled by one factor in [0.8, 1.2] (the controller
#     is designed for the airframe it flies, so this varies the plant and the design);
#   - the motor time constant from 0.01 to 0.05 s (the controller does not model it);
#   - sensor noise on, the controller on the pose sensor and the gyro, seeded per sample.
# report.md compares the two controllers' pass rates with their 95 % intervals.
name: s1_robustness
scenarios:
  - ../scenarios/paper/s1_altitude_pd.yaml
  - ../scenarios/paper/s1_altitude_fuzzy.yaml
samples: 1000
seed: 2026
set: [sensors.noise=true, sensors.measurement=sensors]
vary:
  - {key: controller.mass_error, uniform: {low: -0.2, high: 0.2}}
  - {key: airframe.inertia_kg_m2, mode: scale, uniform: {low: 0.8, high: 1.2}}
  - {key: airframe.motor.time_constant_s, uniform: {low: 0.01, high: 0.05}}
