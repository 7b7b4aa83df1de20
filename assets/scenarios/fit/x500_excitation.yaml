# A flight to fit an airframe to (quadsim fit, docs/fit.md): the X500 preset flown by the
# default PD on noisy sensors through sines in x, y, z and yaw at unrelated frequencies,
# so that each parameter the fit estimates is excited. On the analytical backend, the
# fit's own model: what the fit recovers tests the estimator, not Bullet's integrator.
name: x500_excitation
duration_s: 30
backend: analytical
seed: 7
airframe: x500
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
