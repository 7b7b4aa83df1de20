#include "quadsim/models/quasi_lpv.hpp"

#include <cmath>

namespace quadsim::quasi_lpv {

Matrices matrices(const AirframeParams& p, double g, const PaperStateVector& X, double h) {
  const double m = p.mass_kg;
  const double Ixx = p.inertia_kg_m2.x(), Iyy = p.inertia_kg_m2.y(), Izz = p.inertia_kg_m2.z();
  const Eigen::Vector3d& D = p.linear_drag_kg_s;
  const double phi = X[0], theta = X[2], psi = X[4];
  const double theta_dot = X[3], psi_dot = X[5];
  const double cphi = std::cos(phi), sphi = std::sin(phi);
  const double cth = std::cos(theta), sth = std::sin(theta);
  const double cpsi = std::cos(psi), spsi = std::sin(psi);

  Matrices M;
  M.A.setZero();
  M.B.setZero();
  M.c.setZero();
  for (int i = 0; i < 6; ++i) M.A(2 * i, 2 * i + 1) = 1.0;
  // Euler's equations with p ~ phi', q ~ theta', r ~ psi' and the rotor term -w x (h e_z):
  M.A(1, 3) = ((Iyy - Izz) * psi_dot - h) / Ixx;  // a1: phi''   from theta'
  M.A(3, 1) = ((Izz - Ixx) * psi_dot + h) / Iyy;  // a2: theta'' from phi'
  M.A(5, 1) = (Ixx - Iyy) * theta_dot / Izz;      // a3: psi''   from phi'
  M.A(7, 7) = -D.x() / m;                         // a4..a6 (E6)
  M.A(9, 9) = -D.y() / m;
  M.A(11, 11) = -D.z() / m;
  M.B(1, 1) = 1.0 / Ixx;  // b1..b3 (E9)
  M.B(3, 2) = 1.0 / Iyy;
  M.B(5, 3) = 1.0 / Izz;
  M.B(7, 0) = (cphi * sth * cpsi + sphi * spsi) / m;  // b4..b6, Eq. (12) (E5)
  M.B(9, 0) = (cphi * sth * spsi - sphi * cpsi) / m;
  M.B(11, 0) = cphi * cth / m;
  M.c(11) = -g;
  return M;
}

PaperStateVector derivative(const AirframeParams& p, double g, const PaperStateVector& X, const ControlInput& U,
                            double h) {
  const Matrices M = matrices(p, g, X, h);
  return M.A * X + M.B * U + M.c;
}

}  // namespace quadsim::quasi_lpv
