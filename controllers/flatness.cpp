#include "quadsim/controllers/flatness.hpp"

#include <cmath>
#include <Eigen/Geometry>

namespace quadsim {

namespace {

// The flat outputs that set the body rates: acceleration, jerk, yaw and yaw rate.
struct FlatPoint {
  Eigen::Vector3d a_W, j_W;
  double psi_rad, psi_rate_rad_s;
};

// Returns false where |a + g e_z| is below 1e-6 g.
bool body_rates(const FlatPoint& f, double g, Eigen::Vector3d& w_B) {
  const Eigen::Vector3d F = f.a_W + Eigen::Vector3d(0.0, 0.0, g);  // thrust per unit mass [m/s^2]
  const double F_norm = F.norm();
  if (F_norm < 1e-6 * g) return false;
  const Eigen::Vector3d b3 = F / F_norm;
  const Eigen::Vector3d b3_dot = (f.j_W - b3.dot(f.j_W) * b3) / F_norm;
  const Eigen::Vector3d b1c(std::cos(f.psi_rad), std::sin(f.psi_rad), 0.0);
  const Eigen::Vector3d b1c_dot = f.psi_rate_rad_s * Eigen::Vector3d(-std::sin(f.psi_rad), std::cos(f.psi_rad), 0.0);
  const Eigen::Vector3d n = b3.cross(b1c);
  const Eigen::Vector3d n_dot = b3_dot.cross(b1c) + b3.cross(b1c_dot);
  const Eigen::Vector3d b2 = n.normalized();
  const Eigen::Vector3d b1 = b2.cross(b3);
  w_B = Eigen::Vector3d(-b2.dot(b3_dot), b1.dot(b3_dot), -b1.dot(n_dot) / n.norm());
  return true;
}

// The flat point h seconds on, by the reference's Taylor expansion to its snap.
FlatPoint ahead(const Reference& r, double h) {
  return {r.a_W + h * r.j_W + 0.5 * h * h * r.s_W, r.j_W + h * r.s_W,
          r.psi_rad + h * r.psi_rate_rad_s + 0.5 * h * h * r.psi_accel_rad_s2, r.psi_rate_rad_s + h * r.psi_accel_rad_s2};
}

}  // namespace

FlatRates flat_rates(const Reference& ref, double gravity_m_s2) {
  constexpr double kStep_s = 1e-3;
  FlatRates out;
  Eigen::Vector3d before, after;
  if (!body_rates(ahead(ref, 0.0), gravity_m_s2, out.w_B_rad_s) || !body_rates(ahead(ref, kStep_s), gravity_m_s2, after) ||
      !body_rates(ahead(ref, -kStep_s), gravity_m_s2, before)) {
    return {};
  }
  out.dw_B_rad_s2 = (after - before) / (2.0 * kStep_s);
  return out;
}

}  // namespace quadsim
