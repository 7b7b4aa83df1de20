# A flight to fit an airframe to from its ESCs' throttles and its battery's voltage instead
# of rotor speeds (quadsim fit, docs/fit.md): a Crazyflie 2.x moved away from its preset
# in its thrust and torque coefficients, inertia and motor lag, on its DC-machine motors
# and its 250 mAh cell, flown by the PD (crazyflie2_steps' design) on noisy sensors
# through sines in x, y, z and yaw at unrelated frequencies. A fit of its telemetry and
# power.csv from the crazyflie2 preset should find this airframe. On the analytical
# backend, the fit's own model.
name: crazyflie2_excitation
duration_s: 30
backend: analytical
seed: 8
airframe:
  preset: crazyflie2
  thrust_coeff_N_s2: 2.45e-8         # the preset's 2.3e-8
  drag_torque_coeff_Nm_s2: 1.25e-10   # 1.372e-10
  inertia_kg_m2: [1.8e-5, 1.55e-5, 3.1e-5]  # 1.657e-5, 1.666e-5, 2.926e-5
  motor:
    time_constant_s: 0.06        # 0.072
    time_constant_down_s: 0.085  # 0.072
initial:
  p_W_m: [0, 0, 1]
sensors:
  noise: true
  measurement: sensors
controller:
  type: pd
  config:  # crazyflie2_steps' design: attitude poles below the motors' 14-17 rad/s
    loops:
      x: {poles_rad_s: [0.8, 2.0], derivative_filter_rad_s: 30.0}
      y: {poles_rad_s: [0.8, 2.0], derivative_filter_rad_s: 30.0}
      z: {poles_rad_s: [2.0, 8.0], derivative_filter_rad_s: 30.0}
      phi: {poles_rad_s: [5.0, 12.0], derivative_filter_rad_s: 100.0}
      theta: {poles_rad_s: [5.0, 12.0], derivative_filter_rad_s: 100.0}
      psi: {poles_rad_s: [2.0, 8.0], derivative_filter_rad_s: 100.0}
    limits: {tilt_max_rad: 0.3, min_tilt_cos: 0.5}
reference:
  type: axes
  x: {type: sine, amplitude: 0.5, frequency_rad_s: 1.3}
  y: {type: sine, amplitude: 0.5, frequency_rad_s: 0.9, phase_rad: 1}
  z: {type: sine, amplitude: 0.2, frequency_rad_s: 1.7, offset: 1}
  psi: {type: sine, amplitude: 0.8, frequency_rad_s: 1.1}
expectations:
  - no_collision: true
  - max_tilt: 35
