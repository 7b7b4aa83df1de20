#include "quadsim/models/propeller.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace quadsim {

ThrustUnits thrust_units(const AirframeParams& a) {
  return {a.thrust_linear_coeff_N_s / a.thrust_coeff_N_s2, a.thrust_offset_N / a.thrust_coeff_N_s2};
}

double units_at(const ThrustUnits& u, double w) {
  if (u.quadratic()) return w * w;
  return std::max(w * w + u.p_rad_s * w + u.q_rad2_s2, 0.0);
}

Eigen::Vector4d static_thrust_units(const AirframeParams& a, const Eigen::Vector4d& w) {
  if (quadratic_propeller(a)) return w.cwiseProduct(w);
  const ThrustUnits u = thrust_units(a);
  return w.unaryExpr([&u](double w_i) { return units_at(u, w_i); });
}

double speed_for_units(const ThrustUnits& u, double s) {
  if (u.quadratic()) return std::sqrt(std::max(s, 0.0));
  // w^2 + p w + (q - s) = 0, its larger root.
  const double p = u.p_rad_s, q = u.q_rad2_s2 - std::max(s, 0.0);
  return std::max(0.5 * (-p + std::sqrt(std::max(p * p - 4.0 * q, 0.0))), 0.0);
}

double static_thrust_N(const AirframeParams& a, double w) { return a.thrust_coeff_N_s2 * units_at(thrust_units(a), w); }

double static_torque_Nm(const AirframeParams& a, double w) {
  return a.drag_torque_coeff_Nm_s2 * units_at(thrust_units(a), w);
}

double rotor_speed_for_thrust(const AirframeParams& a, double thrust_N) {
  return speed_for_units(thrust_units(a), thrust_N / a.thrust_coeff_N_s2);
}

double inflow_coefficient_rad_m(const AirframeParams& a) {
  return a.zero_thrust_advance_ratio ? std::numbers::pi / (a.rotor_radius_m * *a.zero_thrust_advance_ratio) : 0.0;
}

double inflow_factor(double c, double w, double V) {
  if (c == 0.0 || V == 0.0) return 1.0;
  if (!(w > 0.0)) return V > 0.0 ? 0.0 : 1.0;
  return std::max(1.0 - c * V / w, 0.0);
}

}  // namespace quadsim
