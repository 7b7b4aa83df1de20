#include "quadsim/models/hover_linear.hpp"

namespace quadsim {

PaperStateVector paper_state_from_rigid_body(const RigidBodyState& s) {
  const EulerAngles eta = euler_from_rotation(s.q_WB.toRotationMatrix());
  const Eigen::Vector3d eta_dot = body_rates_to_euler_rates(eta) * s.w_B;
  PaperStateVector X;
  X << eta[0], eta_dot[0], eta[1], eta_dot[1], eta[2], eta_dot[2],  //
      s.p_W.x(), s.v_W.x(), s.p_W.y(), s.v_W.y(), s.p_W.z(), s.v_W.z();
  return X;
}

namespace hover_linear {

Model linearize(const AirframeParams& p, double g) {
  const double m = p.mass_kg;
  const Eigen::Vector3d& I = p.inertia_kg_m2;
  const Eigen::Vector3d& D = p.linear_drag_kg_s;
  Model model;
  model.A.setZero();
  model.B.setZero();
  model.c.setZero();
  for (int i = 0; i < 6; ++i) model.A(2 * i, 2 * i + 1) = 1.0;  // each position's rate
  model.A(7, 2) = g;                                            // x'' = g theta
  model.A(9, 0) = -g;                                           // y'' = -g phi
  model.A(7, 7) = -D.x() / m;
  model.A(9, 9) = -D.y() / m;
  model.A(11, 11) = -D.z() / m;
  model.B(1, 1) = 1.0 / I.x();
  model.B(3, 2) = 1.0 / I.y();
  model.B(5, 3) = 1.0 / I.z();
  model.B(11, 0) = 1.0 / m;
  model.c(11) = -g;
  return model;
}

PaperStateVector derivative(const Model& model, const PaperStateVector& X, const ControlInput& U) {
  return model.A * X + model.B * U + model.c;
}

}  // namespace hover_linear
}  // namespace quadsim
