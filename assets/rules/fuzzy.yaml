# Takagi-Sugeno fuzzy controller (controllers/fuzzy_controller.hpp), Section 2.3.
# Per channel:
#   rules   a CSV rule table, relative to this file (its format: docs/controllers.md);
#   error   the first input, e = set point - measurement;
#   rate    the second input, the feedback signal's measured rate (v_W, or eta');
#           each input is a seven-term triangular partition NB..PB with shoulders on the
#           normalised universe input/scale: at the given peaks, or uniform at
#           -1, -2/3, ..., 1 if `peaks` is omitted (explicit `terms:` lists with
#           triangular / trapezoidal / gaussian shapes are accepted too);
#   output  command = gain (y - neutral), y on the rule table's scale.
# docs/controllers.md ("Fuzzy controller") derives every number below.
t_norm: product
limits:
  tilt_max_rad: 0.5   # bound on |(phi_d, theta_d)| from the x, y channels
  min_tilt_cos: 0.5   # clamp on cos(phi) cos(theta) in the thrust compensation (E12)
channels:
  z:
    # Table 1, verbatim. U1 = (m g + gain (y - 60)) / (C_phi C_theta): (Z, Z) = 60 is hover,
    # and gain = m g / 60 [N/unit] makes U1 proportional to y, a throttle-like scale.
    # PS = 5 cm keeps the +-20 % mass-error offset under 5 cm (0.6 PS); PM, PB far out
    # so Table 1's all-80 rows only act far from the target; rate PS = 1.5 m/s so the
    # approach stays below the non-monotone PM column (40 > 15).
    rules: z.csv
    error: {scale: 1.0, peaks: [-5.0, -3.0, -0.05, 0.0, 0.05, 3.0, 5.0]}  # [m]
    rate: {scale: 1.0, peaks: [-8.0, -4.0, -1.5, 0.0, 1.5, 4.0, 8.0]}     # [m/s]
    output: {neutral: 60.0, gain: 0.076518}                                # [N/unit]
  # The other channels use diagonal tables (y = clamp(i_e - i_r, -3, 3)) on uniform
  # partitions: inside the band, command = gain 3 (e/scale_e - rate/scale_r), a PD with
  # rate feedback, kp = 3 gain/scale_e and kd = 3 gain/scale_r. Poles placed on the
  # hover-linear model as for the PD; scale_r covers the expected rates; then
  # gain = kd scale_r / 3 and scale_e = 3 gain / kp.
  x:  # poles 1.2, 2.5 rad/s: kp 0.3058 rad/m, kd 0.3227 rad s/m; u_x [rad]
    rules: x.csv
    error: {scale: 5.276}  # [m]
    rate: {scale: 5.0}     # [m/s]
    output: {neutral: 0.0, gain: 0.5379}  # [rad/unit]
  y:
    rules: y.csv
    error: {scale: 5.276}
    rate: {scale: 5.0}
    output: {neutral: 0.0, gain: 0.5379}
  phi:  # poles 20, 30 rad/s: kp 2.914 N m/rad, kd 0.2428 N m s/rad; torque [N m]
    rules: phi.csv
    error: {scale: 0.25}  # [rad]
    rate: {scale: 3.0}    # [rad/s]
    output: {neutral: 0.0, gain: 0.2428}  # [N m/unit]
  theta:
    rules: theta.csv
    error: {scale: 0.25}
    rate: {scale: 3.0}
    output: {neutral: 0.0, gain: 0.2428}
  psi:  # poles 15, 30 rad/s: kp 3.960 N m/rad, kd 0.3960 N m s/rad; torque [N m]
    rules: psi.csv
    error: {scale: 0.3}
    rate: {scale: 3.0}
    output: {neutral: 0.0, gain: 0.396}
