#include "quadsim/models/force_model.hpp"

#include <cmath>
#include <numbers>

#include "quadsim/models/propeller.hpp"

namespace quadsim {

namespace {
// Spin signs of both layouts, rotor 1..4: CCW, CW, CCW, CW.
const RotorVector kSpinCcw(1.0, -1.0, 1.0, -1.0);

struct BodyFrameWrench {
  Eigen::Vector3d f_B_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d tau_B_Nm = Eigen::Vector3d::Zero();
};

// The rotors' in-plane forces, from the air-relative velocity in the body frame: the
// rotor drag -k_d w_i v_perp and the blade flapping's tilt of the thrust T_i,
// -A_flap T_i v_perp (to first order in the tilt).
BodyFrameWrench rotor_drag_B(const AirframeParams& p, const Eigen::Vector3d& v_air_B, const Eigen::Vector3d& w_B,
                             const RotorVector& w_rad_s, const RotorVector& thrust_N) {
  BodyFrameWrench out;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d r_B = rotor_position_B_m(p, i + 1);
    Eigen::Vector3d v_hub_B = v_air_B + w_B.cross(r_B);
    v_hub_B.z() = 0.0;  // the in-plane part
    const double per_m_s = p.rotor_drag_coeff_kg_rad * w_rad_s[i] + p.blade_flapping_rad_s_m * thrust_N[i];
    const Eigen::Vector3d f_B = -per_m_s * v_hub_B;
    out.f_B_N += f_B;
    out.tau_B_Nm += r_B.cross(f_B);
  }
  return out;
}

// The inflow's factors, from each hub's air-relative velocity along z_B: the body's
// v_air_B plus w_B x r_i (climb positive).
RotorVector inflow_factors(const AirframeParams& p, const Eigen::Vector3d& v_air_B, const Eigen::Vector3d& w_B,
                           const RotorVector& w_rad_s) {
  const double c = inflow_coefficient_rad_m(p);
  RotorVector out;
  for (int i = 0; i < 4; ++i) {
    const double axial_m_s = (v_air_B + w_B.cross(rotor_position_B_m(p, i + 1))).z();
    out[i] = inflow_factor(c, w_rad_s[i], axial_m_s);
  }
  return out;
}

// The roll and pitch torques of thrusts k t2_i along z_B at the rotors: tau = sum r_i x
// (0, 0, k t2_i), so tau_phi = k sum y_i t2_i, tau_theta = -k sum x_i t2_i [N m]. "+":
// l k (t2_4 - t2_2), l k (t2_3 - t2_1) (Eq. 9, E7); "x": l k / sqrt 2 times the left
// rotors' less the right's, and the rear's less the front's.
Eigen::Vector2d thrust_torque_B_Nm(const AirframeParams& p, const RotorVector& t2) {
  const double k = p.thrust_coeff_N_s2;
  if (p.layout == RotorLayout::x) {
    const double ak = k * (p.arm_length_m / std::numbers::sqrt2);
    return {ak * ((t2[2] + t2[3]) - (t2[0] + t2[1])), ak * ((t2[1] + t2[2]) - (t2[0] + t2[3]))};
  }
  const double kl = k * p.arm_length_m;
  return {kl * (t2[3] - t2[1]), kl * (t2[2] - t2[0])};
}

// The third column of the rotation by angle_rad about the unit axis n (Rodrigues), with
// Eigen's AngleAxis::toRotationMatrix arithmetic, so that it is that column bit for bit.
Eigen::Vector3d rotated_unit_z(double angle_rad, const Eigen::Vector3d& n) {
  const double s = std::sin(angle_rad), c = std::cos(angle_rad);
  const Eigen::Vector3d cos1_n = (1.0 - c) * n;
  return {cos1_n.x() * n.z() + s * n.y(), cos1_n.y() * n.z() - s * n.x(), cos1_n.z() * n.z() + c};
}

}  // namespace

double rotor_angular_momentum(const AirframeParams& p, const RotorVector& w) {
  return p.rotor_inertia_kg_m2 * kSpinCcw.dot(w);
}

BodyWrench body_wrench(const AirframeParams& p, const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& v_W,
                       const Eigen::Vector3d& w_B, const RotorState& rotors, const AirAtBody& air) {
  const double k = p.thrust_coeff_N_s2;
  const Eigen::Vector3d v_air_W = v_W - air.wind_W_m_s;
  // T_s,i d_i / k: w_i^2 for the paper's propeller, intact
  const RotorVector s = static_thrust_units(p, rotors.w_rad_s).cwiseProduct(rotors.thrust_factor);
  RotorVector t2 = s.cwiseProduct(air.thrust_ratio);      // T_i / k
  if (p.zero_thrust_advance_ratio) t2 = t2.cwiseProduct(inflow_factors(p, R_WB.transpose() * v_air_W, w_B, rotors.w_rad_s));
  const double thrust_N = k * t2.sum();
  const double h = rotor_angular_momentum(p, rotors.w_rad_s);
  const double hdot = rotor_angular_momentum(p, rotors.wdot_rad_s2);

  BodyWrench out;
  out.f_W_N = R_WB.col(2) * thrust_N - p.linear_drag_kg_s.cwiseProduct(v_air_W);
  out.tau_B_Nm.head<2>() = thrust_torque_B_Nm(p, t2);
  out.tau_B_Nm.z() = -p.drag_torque_coeff_Nm_s2 * kSpinCcw.dot(s) - hdot;
  // -w_B x (h e_z) = (-q h, p h, 0).
  out.tau_B_Nm.x() -= w_B.y() * h;
  out.tau_B_Nm.y() += w_B.x() * h;
  if (p.rotor_drag_coeff_kg_rad > 0.0 || p.blade_flapping_rad_s_m > 0.0) {
    const BodyFrameWrench drag = rotor_drag_B(p, R_WB.transpose() * v_air_W, w_B, rotors.w_rad_s, k * t2);
    out.f_W_N += R_WB * drag.f_B_N;
    out.tau_B_Nm += drag.tau_B_Nm;
  }
  return out;
}

Eigen::Vector3d rotor_momentum_torque_W(const AirframeParams& p, const Eigen::Matrix3d& R_WB,
                                        const Eigen::Vector3d& w_B, const Eigen::Vector3d& tau_B_Nm,
                                        const RotorState& rotors, double dt_s) {
  const double h0 = rotor_angular_momentum(p, rotors.w_rad_s);
  const double h1 = rotor_angular_momentum(p, rotors.w_rad_s + rotors.wdot_rad_s2 * dt_s);
  const Eigen::Vector3d& I = p.inertia_kg_m2;
  const Eigen::Vector3d e_z = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d tau_B = tau_B_Nm - w_B.cross(h0 * e_z) - (h1 - h0) / dt_s * e_z;
  const Eigen::Vector3d w1_B = w_B + dt_s * (tau_B - w_B.cross(I.cwiseProduct(w_B))).cwiseQuotient(I);
  const double w1_rad_s = w1_B.norm();
  const double angle_rad = w1_rad_s * dt_s;
  // Only z_B(t+dt) = R_WB exp(w1_B dt) e_z is needed, not the whole rotation.
  const Eigen::Vector3d dR_z = angle_rad > 0.0 ? rotated_unit_z(angle_rad, w1_B / w1_rad_s) : Eigen::Vector3d::UnitZ();
  // Named rather than inlined: Eigen would fold h1 into the product, (h1 R_WB) dR_z,
  // which rounds differently from the whole-rotation form, (R_WB dR).col(2).
  const Eigen::Vector3d z1_W = R_WB * dR_z;
  return -(h1 * z1_W - h0 * R_WB.col(2)) / dt_s;
}

}  // namespace quadsim
