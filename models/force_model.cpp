#include "quadsim/models/force_model.hpp"

namespace quadsim {

namespace {
// Spin signs of the "+" configuration, rotor 1..4: CCW, CW, CCW, CW.
const RotorVector kSpinCcw(1.0, -1.0, 1.0, -1.0);

struct BodyFrameWrench {
  Eigen::Vector3d f_B_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d tau_B_Nm = Eigen::Vector3d::Zero();
};

// The rotors' in-plane drag, from the air-relative velocity in the body frame.
BodyFrameWrench rotor_drag_B(const AirframeParams& p, const Eigen::Vector3d& v_air_B, const Eigen::Vector3d& w_B,
                             const RotorVector& w_rad_s) {
  BodyFrameWrench out;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d r_B = rotor_position_B_m(p, i + 1);
    Eigen::Vector3d v_hub_B = v_air_B + w_B.cross(r_B);
    v_hub_B.z() = 0.0;  // the in-plane part
    const Eigen::Vector3d f_B = -p.rotor_drag_coeff_kg * w_rad_s[i] * v_hub_B;
    out.f_B_N += f_B;
    out.tau_B_Nm += r_B.cross(f_B);
  }
  return out;
}

}  // namespace

double rotor_angular_momentum(const AirframeParams& p, const RotorVector& w) {
  return p.rotor_inertia_kg_m2 * kSpinCcw.dot(w);
}

BodyWrench body_wrench(const AirframeParams& p, const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& v_W,
                       const Eigen::Vector3d& w_B, const RotorState& rotors, const AirAtBody& air) {
  const double k = p.thrust_coeff_N_s2;
  const double kl = k * p.arm_length_m;
  const RotorVector w2 = rotors.w_rad_s.cwiseProduct(rotors.w_rad_s);
  const RotorVector t2 = w2.cwiseProduct(air.thrust_ratio);  // T_i / k
  const double thrust_N = k * t2.sum();
  const double h = rotor_angular_momentum(p, rotors.w_rad_s);
  const double hdot = rotor_angular_momentum(p, rotors.wdot_rad_s2);

  BodyWrench out;
  const Eigen::Vector3d v_air_W = v_W - air.wind_W;
  out.f_W_N = R_WB.col(2) * thrust_N - p.linear_drag_kg_s.cwiseProduct(v_air_W);
  out.tau_B_Nm.x() = kl * (t2[3] - t2[1]);
  out.tau_B_Nm.y() = kl * (t2[2] - t2[0]);
  out.tau_B_Nm.z() = -p.drag_torque_coeff_Nm_s2 * kSpinCcw.dot(w2) - hdot;
  // -w_B x (h e_z) = (-q h, p h, 0).
  out.tau_B_Nm.x() -= w_B.y() * h;
  out.tau_B_Nm.y() += w_B.x() * h;
  if (p.rotor_drag_coeff_kg > 0.0) {
    const BodyFrameWrench drag = rotor_drag_B(p, R_WB.transpose() * v_air_W, w_B, rotors.w_rad_s);
    out.f_W_N += R_WB * drag.f_B_N;
    out.tau_B_Nm += drag.tau_B_Nm;
  }
  return out;
}

}  // namespace quadsim
