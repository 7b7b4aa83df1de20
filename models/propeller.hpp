#pragma once
// The propeller (docs/propulsion.md): static thrust as a polynomial in the rotor speed,
//   T_s(w) = k w^2 + c1 w + c0  (>= 0; the paper's k w^2 when c1 = c0 = 0),
// the drag torque in proportion to it, Q_s = (b / k) T_s (b w^2 for the paper's), and,
// optionally, the axial inflow: with the advance ratio J = V / (n D) = pi V / (w R) of the
// air's speed V into the disc along z_B (climb positive), the thrust falls linearly to
// zero at J0 (the linear C_T(J) of a fixed-pitch propeller):
//   T = T_s (1 - J / J0) = T_s - T_s pi V / (w R J0).
// The mixer and the force model work in T / k, "thrust units" s with s = w^2 for the
// paper's propeller, so the allocation matrix of Eq. (9) holds for any polynomial.

#include "quadsim/models/airframe.hpp"

namespace quadsim {

// T_s / k as w^2 + p w + q: p = c1 / k [rad/s], q = c0 / k [rad^2/s^2]; the mixer keeps one.
struct ThrustUnits {
  double p_rad_s = 0.0;
  double q_rad2_s2 = 0.0;
  bool quadratic() const { return p_rad_s == 0.0 && q_rad2_s2 == 0.0; }  // the paper's: kept exactly
};
ThrustUnits thrust_units(const AirframeParams& a);
inline bool quadratic_propeller(const AirframeParams& a) {
  return a.thrust_linear_coeff_N_s == 0.0 && a.thrust_offset_N == 0.0;
}
// T_s(w) / k, clamped at 0 (w^2 itself for the paper's propeller) [rad^2/s^2].
double units_at(const ThrustUnits& u, double w_rad_s);
// The four rotors' T_s / k, w_i^2 bit for bit for the paper's propeller [rad^2/s^2].
Eigen::Vector4d static_thrust_units(const AirframeParams& a, const Eigen::Vector4d& w_rad_s);
// The speed whose T_s / k is s: the polynomial's larger root, the zero-thrust speed for
// s <= 0 (sqrt(s) for the paper's propeller) [rad/s].
double speed_for_units(const ThrustUnits& u, double s_rad2_s2);

// One rotor's static thrust T_s(w) [N] and drag torque (b / k) T_s(w) [N m].
double static_thrust_N(const AirframeParams& a, double w_rad_s);
double static_torque_Nm(const AirframeParams& a, double w_rad_s);
// The speed whose static thrust is thrust_N [rad/s].
double rotor_speed_for_thrust(const AirframeParams& a, double thrust_N);
// The inflow's coefficient pi / (R J0), so that J / J0 = c V / w (0 without J0) [rad/m],
// and its factor on the thrust at speed w and axial air speed V, 1 - c V / w, >= 0 [-].
double inflow_coefficient_rad_m(const AirframeParams& a);
double inflow_factor(double coefficient_rad_m, double w_rad_s, double axial_air_speed_m_s);

}  // namespace quadsim
