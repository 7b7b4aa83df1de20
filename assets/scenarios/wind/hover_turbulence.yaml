# Hover at 3 m in moderate Dryden turbulence (MIL-F-8785C low altitude, W20 = 30 knots)
# carried by a 3 m/s mean wind along x, the PD flying on noisy sensors. Seeded: reruns
# give the same bytes, another seed another gust history. At 3 m (the form's 10 ft floor)
# sigma_u = sigma_v = 3.0 m/s and sigma_w = 1.5 m/s: the vehicle wanders 0.38 m (x) and
# 0.50 m (y) RMS and tilts up to 27 degrees.
name: hover_turbulence
duration_s: 20
seed: 3
initial:
  p_W_m: [0, 0, 3]
world:
  wind:
    mean_W_m_s: [3, 0, 0]
    turbulence: {intensity: moderate}
sensors:
  noise: true
  measurement: sensors
controller:
  type: pd
reference:
  type: axes
  z: 3
expectations:
  - no_collision: true
  - max_tilt: 35
  - metric: {signal: x, name: rms_error, max: 0.5, after_s: 2}
  - metric: {signal: y, name: rms_error, max: 0.65, after_s: 2}
  - metric: {signal: z, name: rms_error, max: 0.02, after_s: 2}
