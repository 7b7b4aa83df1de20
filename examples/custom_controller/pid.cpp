#include "pid.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace example {

using namespace quadsim;

void describe(Binder& b, PidParams& p) {
  b(p.position_kp_1_s2, {"position_kp_1_s2", "1/s^2", kPositive, "position error to acceleration"});
  b(p.position_ki_1_s3, {"position_ki_1_s3", "1/s^3", kNonNegative, "integrated error to acceleration (0: a PD)"});
  b(p.position_kd_1_s, {"position_kd_1_s", "1/s", kNonNegative, "velocity error to acceleration"});
  b(p.max_feed_forward_m_s, {"max_feed_forward_m_s", "m/s", kNonNegative,
                             "the set point's velocity fed forward, at most (a step is not followed at once)"});
  b(p.integral_limit_m_s2, {"integral_limit_m_s2", "m/s^2", kNonNegative, "anti-windup: the integral term's bound"});
  b(p.tilt_max_rad, {"tilt_max_rad", "rad", {0.0, 1.2, true}, "bound on the commanded tilt"});
  b(p.attitude_kp_1_s2, {"attitude_kp_1_s2", "1/s^2", kPositive, "attitude error to angular acceleration"});
  b(p.attitude_kd_1_s, {"attitude_kd_1_s", "1/s", kPositive, "body rate to angular acceleration"});
}

void validate(const PidParams& p) {
  // The attitude loop must be faster than the position loop it serves.
  if (p.attitude_kp_1_s2 < 4.0 * p.position_kp_1_s2) {
    throw ConfigError(FieldPath() / "attitude_kp_1_s2", "must be at least 4 position_kp_1_s2 (the inner loop is the faster)");
  }
}

Pid::Pid(const PidParams& params, const ControllerContext& context)
    : p_(params), airframe_(context.airframe), g_m_s2_(context.gravity_m_s2) {}

Command Pid::update(const ControllerInput& in) {
  const FlightMeasurement& m = in.measurement;
  const Reference& r = in.reference;
  const Eigen::Vector3d e_W = r.p_W - m.p_W;
  // Integral with anti-windup: the integral term is clamped, so the state stops growing.
  const double limit = p_.position_ki_1_s3 > 0.0 ? p_.integral_limit_m_s2 / p_.position_ki_1_s3 : 0.0;
  integral_W_ = (integral_W_ + e_W * in.dt_s).cwiseMax(-limit).cwiseMin(limit);
  // The set point's velocity, by its change since the last control tick: fed forward, so
  // that a ramp is followed without lag for the integral to wind up on.
  Eigen::Vector3d v_ref_W = last_reference_W_ ? Eigen::Vector3d((r.p_W - *last_reference_W_) / in.dt_s) : Eigen::Vector3d::Zero();
  if (v_ref_W.norm() > p_.max_feed_forward_m_s) v_ref_W = Eigen::Vector3d::Zero();  // a step: nothing to follow
  last_reference_W_ = r.p_W;
  const Eigen::Vector3d a_W =
      p_.position_kp_1_s2 * e_W + p_.position_ki_1_s3 * integral_W_ + p_.position_kd_1_s * (v_ref_W - m.v_W);
  // Tilt for the horizontal acceleration, rotated by yaw (x'' = g (theta c + phi s), y'' =
  // g (theta s - phi c) at small angles), bounded.
  const double psi = m.eta.z(), c = std::cos(psi), s = std::sin(psi);
  Eigen::Vector2d tilt((a_W.x() * s - a_W.y() * c) / g_m_s2_, (a_W.x() * c + a_W.y() * s) / g_m_s2_);
  if (tilt.norm() > p_.tilt_max_rad) tilt *= p_.tilt_max_rad / tilt.norm();
  const EulerAngles eta_d(tilt.x(), tilt.y(), r.attitude_direct ? r.eta_d.z() : r.psi_rad);
  const double cos_tilt = std::max(std::cos(m.eta.x()) * std::cos(m.eta.y()), 0.5);
  const double thrust_N = airframe_.mass_kg * (g_m_s2_ + a_W.z()) / cos_tilt;
  // Attitude PD on the wrapped error, as angular accelerations times the inertia.
  Eigen::Vector3d e_eta = eta_d - m.eta;
  for (int i = 0; i < 3; ++i) e_eta[i] = std::remainder(e_eta[i], 2.0 * M_PI);
  const Eigen::Vector3d tau_B =
      airframe_.inertia_kg_m2.cwiseProduct(p_.attitude_kp_1_s2 * e_eta - p_.attitude_kd_1_s * m.w_B);
  Command cmd = Command::control(ControlInput(thrust_N, tau_B.x(), tau_B.y(), tau_B.z()));
  cmd.commanded.eta_rad = eta_d;  // logged as phi_cmd, theta_cmd, psi_cmd
  return cmd;
}

}  // namespace example
