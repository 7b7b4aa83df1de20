#include "quadsim/models/euler_lagrange.hpp"

#include <cmath>

#include "quadsim/models/rk4.hpp"

namespace quadsim::euler_lagrange {

StateVector from_rigid_body(const RigidBodyState& s) {
  const EulerAngles eta = euler_from_rotation(s.q_WB.toRotationMatrix());
  StateVector x;
  x << s.p_W, s.v_W, eta, body_rates_to_euler_rates(eta) * s.w_B;
  return x;
}

RigidBodyState to_rigid_body(const StateVector& x) {
  const EulerAngles eta = x.segment<3>(6);
  RigidBodyState s;
  s.p_W = x.segment<3>(0);
  s.v_W = x.segment<3>(3);
  s.q_WB = quaternion_from_euler(eta);
  s.w_B = euler_rates_to_body_rates(eta) * x.segment<3>(9);
  return s;
}

Eigen::Matrix3d inertia_matrix(const AirframeParams& p, const EulerAngles& eta) {
  const double Ixx = p.inertia_kg_m2.x(), Iyy = p.inertia_kg_m2.y(), Izz = p.inertia_kg_m2.z();
  const double sp = std::sin(eta[0]), cp = std::cos(eta[0]);
  const double st = std::sin(eta[1]), ct = std::cos(eta[1]);
  Eigen::Matrix3d J;
  J(0, 0) = Ixx;
  J(0, 1) = 0.0;
  J(0, 2) = -Ixx * st;
  J(1, 1) = Iyy * cp * cp + Izz * sp * sp;
  J(1, 2) = (Iyy - Izz) * cp * sp * ct;
  J(2, 2) = Ixx * st * st + Iyy * sp * sp * ct * ct + Izz * cp * cp * ct * ct;
  J(1, 0) = J(0, 1);
  J(2, 0) = J(0, 2);
  J(2, 1) = J(1, 2);
  return J;
}

Eigen::Vector3d coriolis_vector(const AirframeParams& p, const EulerAngles& eta, const Eigen::Vector3d& eta_dot) {
  const double Ixx = p.inertia_kg_m2.x(), Iyy = p.inertia_kg_m2.y(), Izz = p.inertia_kg_m2.z();
  const double sp = std::sin(eta[0]), cp = std::cos(eta[0]);
  const double st = std::sin(eta[1]), ct = std::cos(eta[1]);
  // dJ/dphi and dJ/dtheta of Eq. (23); J does not depend on psi.
  Eigen::Matrix3d J_phi = Eigen::Matrix3d::Zero();
  J_phi(1, 1) = 2.0 * (Izz - Iyy) * sp * cp;
  J_phi(1, 2) = J_phi(2, 1) = (Iyy - Izz) * (cp * cp - sp * sp) * ct;
  J_phi(2, 2) = 2.0 * (Iyy - Izz) * sp * cp * ct * ct;
  Eigen::Matrix3d J_theta = Eigen::Matrix3d::Zero();
  J_theta(0, 2) = J_theta(2, 0) = -Ixx * ct;
  J_theta(1, 2) = J_theta(2, 1) = -(Iyy - Izz) * cp * sp * st;
  J_theta(2, 2) = 2.0 * st * ct * (Ixx - Iyy * sp * sp - Izz * cp * cp);

  const Eigen::Matrix3d J_dot = J_phi * eta_dot[0] + J_theta * eta_dot[1];
  const Eigen::Vector3d dE_deta(eta_dot.dot(J_phi * eta_dot), eta_dot.dot(J_theta * eta_dot), 0.0);
  return J_dot * eta_dot - 0.5 * dE_deta;
}

StateVector derivative(const AirframeParams& p, const Eigen::Vector3d& g_W, const StateVector& x,
                       const RotorState& rotors) {
  const EulerAngles eta = x.segment<3>(6);
  const Eigen::Vector3d eta_dot = x.segment<3>(9);
  const Eigen::Matrix3d W = euler_rates_to_body_rates(eta);
  // The paper's model: still air.
  const BodyWrench wrench =
      body_wrench(p, rotation_from_euler(eta), x.segment<3>(3), W * eta_dot, rotors, AirAtBody{});

  const Eigen::Vector3d generalized_torque = W.transpose() * wrench.tau_B_Nm;
  StateVector dx;
  dx.segment<3>(0) = x.segment<3>(3);
  dx.segment<3>(3) = g_W + wrench.f_W_N / p.mass_kg;
  dx.segment<3>(6) = eta_dot;
  dx.segment<3>(9) = inertia_matrix(p, eta).ldlt().solve(generalized_torque - coriolis_vector(p, eta, eta_dot));
  return dx;
}

StateVector step(const AirframeParams& p, const Eigen::Vector3d& g_W, const StateVector& x, const RotorState& rotors,
                 double dt) {
  const auto f = [&](double offset_s, const StateVector& xs) {
    return derivative(p, g_W, xs, rotors_at(rotors, offset_s));
  };
  return rk4_step(f, x, dt);
}

}  // namespace quadsim::euler_lagrange
