#include "quadsim/controllers/se3.hpp"

#include <algorithm>
#include <cmath>

#include "quadsim/controllers/flatness.hpp"
#include "quadsim/models/rigid_body.hpp"

namespace quadsim {

namespace {

Eigen::Vector3d vee(const Eigen::Matrix3d& S) { return {S(2, 1), S(0, 2), S(1, 0)}; }

Eigen::Matrix3d hat(const Eigen::Vector3d& w) {
  Eigen::Matrix3d S;
  S << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return S;
}

// Lee's Eq. 16 per unit inertia: J (-kR e_R - kw e_w) + w x J w - J (hat(w) R^T R_d w_d - R^T R_d w_d') [N m], B.
Eigen::Vector3d se3_moment_Nm(const Eigen::Matrix3d& R, const Eigen::Matrix3d& R_d, const Eigen::Vector3d& w_B,
                              const FlatRates& desired, const Se3Config& c) {
  const Se3Gains& g = c.gains;
  const Eigen::Vector3d kR(g.attitude_roll_pitch_kp_1_s2, g.attitude_roll_pitch_kp_1_s2, g.attitude_yaw_kp_1_s2);
  const Eigen::Vector3d kw(g.rate_roll_pitch_kd_1_s, g.rate_roll_pitch_kd_1_s, g.rate_yaw_kd_1_s);
  const Eigen::Matrix3d R_rel = R.transpose() * R_d;
  const Eigen::Vector3d w_d_in_B = R_rel * desired.w_B_rad_s;
  const Eigen::Vector3d e_w = w_B - w_d_in_B;
  const Eigen::Vector3d alpha =
      -kR.cwiseProduct(attitude_error(R, R_d)) - kw.cwiseProduct(e_w) - hat(w_B) * w_d_in_B + R_rel * desired.dw_B_rad_s2;
  const Eigen::Vector3d& J = c.inertia_kg_m2;
  return J.cwiseProduct(alpha) + w_B.cross(J.cwiseProduct(w_B));
}

}  // namespace

void describe(Binder& b, Se3Gains& g) {
  b(g.position_kp_1_s2, {"position_kp_1_s2", "1/s^2", kPositive, "kx / m: position error to acceleration"});
  b(g.velocity_kd_1_s, {"velocity_kd_1_s", "1/s", kPositive, "kv / m: velocity error to acceleration"});
  b(g.position_ki_1_s3, {"position_ki_1_s3", "1/s^3", kNonNegative, "ki_x / m: the position error to the integral's rate"});
  b(g.velocity_ki_1_s2, {"velocity_ki_1_s2", "1/s^2", kNonNegative, "ki_v / m: the velocity error to the integral's rate"});
  b(g.attitude_roll_pitch_kp_1_s2,
    {"attitude_roll_pitch_kp_1_s2", "1/s^2", kPositive, "kR / J: roll and pitch attitude error to angular acceleration"});
  b(g.attitude_yaw_kp_1_s2, {"attitude_yaw_kp_1_s2", "1/s^2", kPositive, "kR / J about z"});
  b(g.rate_roll_pitch_kd_1_s,
    {"rate_roll_pitch_kd_1_s", "1/s", kPositive, "kw / J: roll and pitch rate error to angular acceleration"});
  b(g.rate_yaw_kd_1_s, {"rate_yaw_kd_1_s", "1/s", kPositive, "kw / J about z"});
}

void describe(Binder& b, Se3Limits& l) {
  b(l.position_error_max_m,
    {"position_error_max_m", "m", kPositive, "the position error is cut to this length before the gains"});
  b(l.integral_max_m_s2, {"integral_max_m_s2", "m/s^2", kNonNegative, "anti-windup: the integral's bound per axis"});
  describe_thrust_limits(b, l.thrust);
}

void describe(Binder& b, Se3Params& p) {
  b(p.gains, {"gains", "-", kAny, "the gains per unit mass and inertia (docs/controllers.md, \"Geometric SE(3)\")"});
  b(p.limits, {"limits", "-", kAny, "the position error's cut, the integrator's clamp, the thrust band"});
  b(p.mass_error, {"mass_error", "-", {-1.0, kInf, true}, "the controller believes the mass is m (1 + mass_error)"});
}

void validate(const Se3Params& p) {
  validate(p.limits.thrust);
  // The attitude loop must be faster than the position loop it serves: sqrt(kR) against
  // the position loop's sqrt(kx + ki_v).
  const Se3Gains& g = p.gains;
  if (g.attitude_roll_pitch_kp_1_s2 < 4.0 * (g.position_kp_1_s2 + g.velocity_ki_1_s2)) {
    throw ConfigError(FieldPath() / "gains" / "attitude_roll_pitch_kp_1_s2",
                      "must be at least 4 (gains.position_kp_1_s2 + gains.velocity_ki_1_s2) (the attitude loop is the "
                      "faster)");
  }
}

Se3Config se3_config(const Se3Params& p, const AirframeParams& airframe, double gravity_m_s2) {
  Se3Config c;
  c.gains = p.gains;
  c.limits = p.limits;
  c.mass_kg = airframe.mass_kg * (1.0 + p.mass_error);
  c.inertia_kg_m2 = airframe.inertia_kg_m2;
  c.gravity_m_s2 = gravity_m_s2;
  c.thrust = thrust_band(p.limits.thrust, airframe);
  return c;
}

Eigen::Vector3d attitude_error(const Eigen::Matrix3d& R_WB, const Eigen::Matrix3d& R_WB_d) {
  return 0.5 * vee(R_WB_d.transpose() * R_WB - R_WB.transpose() * R_WB_d);
}

Eigen::Vector3d se3_force_W_N(const Reference& ref, const FlightMeasurement& meas, Se3State& s, const Se3Config& c,
                              double dt_s) {
  const Se3Gains& g = c.gains;
  Eigen::Vector3d e_x = meas.p_W - ref.p_W;
  const double e_norm = e_x.norm();
  const bool cut = e_norm > c.limits.position_error_max_m;
  if (cut) e_x *= c.limits.position_error_max_m / e_norm;
  const Eigen::Vector3d e_v = meas.v_W - ref.v_W;
  const Eigen::Vector3d F =
      c.mass_kg * (-g.position_kp_1_s2 * e_x - g.velocity_kd_1_s * e_v - s.position_integral_m_s2 +
                   Eigen::Vector3d(0.0, 0.0, c.gravity_m_s2) + ref.a_W);
  const Eigen::Vector3d F_bounded = clamp_thrust_W_N(F, c.thrust);
  if (!cut && F_bounded == F) {
    const double bound = c.limits.integral_max_m_s2;
    s.position_integral_m_s2 =
        (s.position_integral_m_s2 + (g.velocity_ki_1_s2 * e_v + g.position_ki_1_s3 * e_x) * dt_s).cwiseMax(-bound).cwiseMin(bound);
  }
  return F_bounded;
}

ControlInput se3_step(const Reference& ref, const FlightMeasurement& meas, Se3State& s, const Se3Config& c,
                      double dt_s, AttitudeCommand* commanded) {
  const Eigen::Vector3d F_W = se3_force_W_N(ref, meas, s, c, dt_s);
  const Eigen::Matrix3d R_WB = rotation_from_euler(meas.eta);
  const Eigen::Matrix3d R_WB_d = commanded_attitude(ref, F_W);
  const double thrust_N = collective_thrust_N(ref, F_W, R_WB, c.thrust);
  // The reference's rates, fed forward but in attitude-direct mode, whose set points are held.
  const FlatRates desired = ref.attitude_direct ? FlatRates{} : flat_rates(ref, c.gravity_m_s2);
  const Eigen::Vector3d M_B = se3_moment_Nm(R_WB, R_WB_d, meas.w_B, desired, c);
  if (commanded) commanded->eta_rad = euler_from_rotation(R_WB_d);
  return ControlInput(thrust_N, M_B.x(), M_B.y(), M_B.z());
}

}  // namespace quadsim
