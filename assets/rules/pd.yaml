# Cascaded PD controller (controllers/pd.hpp), Section 2.2 of the paper.
# Each loop's gains come from placing the closed-loop poles -slow, -fast [rad/s] of the
# corrected hover-linear model (models/hover_linear.hpp) for the airframe at load time:
#   attitude  I s^2 + kd s + kp,           position  s^2 + (D/m + g kd) s + g kp,
#   altitude  m s^2 + (D_z + kd) s + kp.
# derivative_filter_rad_s is the loop's N in D(s) = N s/(s + N) [rad/s]: low on the
# position loops (differentiating noisy positions), high on the attitude loops (phase).
# docs/controllers.md derives the poles and lists the resulting gains for luukkonen2011().
loops:
  x: {poles_rad_s: [1.2, 3.0], derivative_filter_rad_s: 30.0}
  y: {poles_rad_s: [1.2, 3.0], derivative_filter_rad_s: 30.0}
  z: {poles_rad_s: [2.5, 25.0], derivative_filter_rad_s: 30.0}
  phi: {poles_rad_s: [8.0, 25.0], derivative_filter_rad_s: 100.0}
  theta: {poles_rad_s: [8.0, 25.0], derivative_filter_rad_s: 100.0}
  psi: {poles_rad_s: [4.0, 15.0], derivative_filter_rad_s: 100.0}
limits:
  tilt_max_rad: 0.5   # bound on |(phi_d, theta_d)| from the x, y loops
  min_tilt_cos: 0.5   # clamp on cos(phi) cos(theta) in the thrust compensation (E12)
