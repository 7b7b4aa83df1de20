# The Crazyflie 2.x preset (docs/airframes.md): 27 g, "x", its motors' 72 ms lag. The PD's
# attitude poles sit below the motors' 14 rad/s and its position poles below those (the
# default design's 25 rad/s attitude pole, faster than the motors, flips it). Hover at
# 1 m, then steps of 0.5 m in x at t = 2 s, in y at t = 5 s and in z at t = 8 s.
name: crazyflie2_steps
duration_s: 13
airframe: crazyflie2
initial:
  p_W_m: [0, 0, 1]
controller:
  type: pd
  config:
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
  x: {type: step, t_s: 2.0, initial: 0.0, final: 0.5}
  y: {type: step, t_s: 5.0, initial: 0.0, final: 0.5}
  z: {type: step, t_s: 8.0, initial: 1.0, final: 1.5}
expectations:
  - no_collision: true
  - final_position: {p_W_m: [0.5, 0.5, 1.5], tolerance_m: 0.02}
  - max_tilt: 30
