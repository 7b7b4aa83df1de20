#include "quadsim/models/force_model.hpp"

namespace quadsim {

namespace {
// Spin signs of the "+" configuration, rotor 1..4: CCW, CW, CCW, CW.
const RotorVector kSpinCcw(1.0, -1.0, 1.0, -1.0);
}  // namespace

double rotor_angular_momentum(const AirframeParams& p, const RotorVector& w) {
  return p.rotor_inertia_kg_m2 * kSpinCcw.dot(w);
}

BodyWrench body_wrench(const AirframeParams& p, const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& v_W,
                       const Eigen::Vector3d& w_B, const RotorState& rotors, const Eigen::Vector3d& wind_W) {
  const double k = p.thrust_coeff_N_s2;
  const double kl = k * p.arm_length_m;
  const RotorVector w2 = rotors.w_rad_s.cwiseProduct(rotors.w_rad_s);
  const double thrust_N = k * w2.sum();
  const double h = rotor_angular_momentum(p, rotors.w_rad_s);
  const double hdot = rotor_angular_momentum(p, rotors.wdot_rad_s2);

  BodyWrench out;
  out.f_W_N = R_WB.col(2) * thrust_N - p.linear_drag_kg_s.cwiseProduct(v_W - wind_W);
  out.tau_B_Nm.x() = kl * (w2[3] - w2[1]);
  out.tau_B_Nm.y() = kl * (w2[2] - w2[0]);
  out.tau_B_Nm.z() = -p.drag_torque_coeff_Nm_s2 * kSpinCcw.dot(w2) - hdot;
  // -w_B x (h e_z) = (-q h, p h, 0).
  out.tau_B_Nm.x() -= w_B.y() * h;
  out.tau_B_Nm.y() += w_B.x() * h;
  return out;
}

}  // namespace quadsim
