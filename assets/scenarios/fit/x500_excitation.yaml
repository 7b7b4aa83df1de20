# A flight to fit an airframe to (quadsim fit, docs/fit.md): an X500 moved away from its
# preset in every parameter the fit estimates, flown by the default PD on noisy sensors
# through sines in x, y, z and yaw at unrelated frequencies, so that each is excited. A fit
# of its telemetry from the x500 preset should find this airframe. On the analytical
# backend, the fit's own model: what the fit recovers tests the estimator, not Bullet's
# integrator.
name: x500_excitation
duration_s: 30
backend: analytical
seed: 7
airframe:
  preset: x500
  thrust_coeff_N_s2: 9.1e-6        # the preset's 8.54858e-6
  drag_torque_coeff_Nm_s2: 1.25e-7  # 1.368e-7
  inertia_kg_m2: [0.024, 0.020, 0.043]  # 0.02167, 0.02167, 0.04
  linear_drag_kg_s: [0.3, 0.25, 0.4]    # 0
  motor:
    time_constant_s: 0.015      # 0.0125
    time_constant_down_s: 0.03  # 0.025
initial:
  p_W_m: [0, 0, 3]
sensors:
  noise: true
  measurement: sensors
controller:
  type: pd
reference:
  type: axes
  x: {type: sine, amplitude: 1.5, frequency_rad_s: 1.3}
  y: {type: sine, amplitude: 1.5, frequency_rad_s: 0.9, phase_rad: 1}
  z: {type: sine, amplitude: 0.5, frequency_rad_s: 1.7, offset: 3}
  psi: {type: sine, amplitude: 0.8, frequency_rad_s: 1.1}
expectations:
  - no_collision: true
  - max_tilt: 35
