#include "quadsim/controllers/cascade.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <Eigen/Geometry>

namespace quadsim {

void describe(Binder& b, CascadeLimits& l) {
  b(l.tilt_max_rad, {"tilt_max_rad", "rad", {0.0, std::numbers::pi / 2.0, true},
                     "bound on |(phi_d, theta_d)| from the position loops"});
  b(l.min_tilt_cos, {"min_tilt_cos", "-", {0.0, 1.0, true}, "clamp on cos(phi) cos(theta) in the thrust compensation"});
}

double wrap_angle(double a) {
  // The common case first: std::remainder would return a unchanged, at many times the cost.
  if (a > -std::numbers::pi && a <= std::numbers::pi) return a;
  const double w = std::remainder(a, 2.0 * std::numbers::pi);  // in [-pi, pi]
  return w == -std::numbers::pi ? std::numbers::pi : w;
}

Eigen::Vector2d tilt_setpoint(double u_x, double u_y, double psi, double tilt_max) {
  const double c = std::cos(psi), s = std::sin(psi);
  const Eigen::Vector2d phi_theta(u_x * s - u_y * c, u_x * c + u_y * s);
  const double norm = phi_theta.norm();
  return norm > tilt_max ? Eigen::Vector2d(phi_theta * (tilt_max / norm)) : phi_theta;
}

double compensated_thrust_N(double u_z, const EulerAngles& eta, const VehicleModel& model,
                            const CascadeLimits& limits) {
  const double cos_tilt = std::max(std::cos(eta.x()) * std::cos(eta.y()), limits.min_tilt_cos);
  return (model.mass_kg * model.gravity_m_s2 + u_z) / cos_tilt;
}

Eigen::Vector3d rate_loop_torque_Nm(const Eigen::Vector3d& I, const Eigen::Vector3d& w, const Eigen::Vector3d& w_des,
                                    double T_s) {
  return I.cwiseProduct(w_des - w) / T_s + w.cross(I.cwiseProduct(w));
}

Eigen::Vector3d attitude_error_B_rad(const Eigen::Matrix3d& R_WB, const Eigen::Matrix3d& R_WB_d) {
  const Eigen::Quaterniond q_e(R_WB.transpose() * R_WB_d);
  return (q_e.w() < 0.0 ? -2.0 : 2.0) * q_e.vec();
}

Eigen::Vector3d euler_rates_rad_s(const FlightMeasurement& meas) {
  return body_rates_to_euler_rates(meas.eta) * meas.w_B;
}

}  // namespace quadsim
