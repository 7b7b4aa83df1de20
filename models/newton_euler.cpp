#include "quadsim/models/newton_euler.hpp"

#include "quadsim/models/rk4.hpp"

namespace quadsim::newton_euler {

StateVector pack(const RigidBodyState& s) {
  StateVector x;
  x << s.p_W, s.v_W, s.q_WB.w(), s.q_WB.x(), s.q_WB.y(), s.q_WB.z(), s.w_B;
  return x;
}

RigidBodyState unpack(const StateVector& x) {
  RigidBodyState s;
  s.p_W = x.segment<3>(0);
  s.v_W = x.segment<3>(3);
  s.q_WB = Eigen::Quaterniond(x[6], x[7], x[8], x[9]);
  s.w_B = x.segment<3>(10);
  return s;
}

StateVector derivative(const AirframeParams& p, const Eigen::Vector3d& g_W, const StateVector& x,
                       const RotorState& rotors, const AirAtBody& air) {
  const Eigen::Vector3d v_W = x.segment<3>(3);
  // The quaternion is not renormalised inside a step; toRotationMatrix assumes unit norm,
  // and the drift within one step is O(dt^5).
  const Eigen::Quaterniond q_WB(x[6], x[7], x[8], x[9]);
  const Eigen::Vector3d w_B = x.segment<3>(10);
  const BodyWrench wrench = body_wrench(p, q_WB.toRotationMatrix(), v_W, w_B, rotors, air);

  const Eigen::Vector3d& I = p.inertia_kg_m2;
  const Eigen::Vector3d Iw = I.cwiseProduct(w_B);
  // q_dot = 1/2 q (0, w): written out for (w, x, y, z).
  const double qw = x[6], qx = x[7], qy = x[8], qz = x[9];
  const double wx = w_B.x(), wy = w_B.y(), wz = w_B.z();

  StateVector dx;
  dx.segment<3>(0) = v_W;
  dx.segment<3>(3) = g_W + wrench.f_W_N / p.mass_kg;
  dx[6] = 0.5 * (-qx * wx - qy * wy - qz * wz);
  dx[7] = 0.5 * (qw * wx + qy * wz - qz * wy);
  dx[8] = 0.5 * (qw * wy + qz * wx - qx * wz);
  dx[9] = 0.5 * (qw * wz + qx * wy - qy * wx);
  dx.segment<3>(10) = (wrench.tau_B_Nm - w_B.cross(Iw)).cwiseQuotient(I);
  return dx;
}

RigidBodyState step(const AirframeParams& p, const Eigen::Vector3d& g_W, const RigidBodyState& s,
                    const RotorState& rotors, double dt, const AirOverStep& air) {
  const auto f = [&](double offset_s, const StateVector& x) {
    return derivative(p, g_W, x, rotors_at(rotors, offset_s), air.at(x.segment<3>(0), offset_s));
  };
  RigidBodyState next = unpack(rk4_step(f, pack(s), dt));
  next.q_WB.normalize();
  return next;
}

}  // namespace quadsim::newton_euler
