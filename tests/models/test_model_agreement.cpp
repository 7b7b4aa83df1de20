// Models 2-4 against the Newton-Euler reference: Euler-Lagrange to 1e-9; the linear hover
// model and the quasi-LPV form to 1 % for small perturbations, with the error growing
// quadratically with the perturbation's size.
#include <gtest/gtest.h>

#include <cmath>

#include "quadsim/models/euler_lagrange.hpp"
#include "quadsim/models/hover_linear.hpp"
#include "quadsim/models/quasi_lpv.hpp"
#include "quadsim/models/rk4.hpp"
#include "test_helpers.hpp"

namespace quadsim {
namespace {

using test::kGravity_W;

AirframeParams no_rotor_inertia() {
  AirframeParams p = luukkonen2011();
  p.rotor_inertia_kg_m2 = 0.0;
  return p;
}

struct Deviation {
  double position_m = 0.0;
  double attitude_rad = 0.0;
};

// Flies Newton-Euler and Euler-Lagrange side by side for 5 s at dt = 1 ms.
Deviation newton_euler_vs_euler_lagrange(const RigidBodyState& start) {
  const AirframeParams p = no_rotor_inertia();
  const double hover = hover_rotor_speed_rad_s(p, 9.81);
  // Small differential thrust: the vehicle rolls, pitches and yaws while it climbs.
  const RotorVector w = hover * RotorVector(1.002, 0.999, 0.9985, 1.001);
  const RotorState rotors{w, RotorVector::Zero()};
  RigidBodyState ne = start;
  euler_lagrange::StateVector el = euler_lagrange::from_rigid_body(start);
  Deviation worst;
  for (int i = 0; i < 5000; ++i) {
    ne = newton_euler::step(p, kGravity_W, ne, rotors, 1e-3, AirOverStep{});
    el = euler_lagrange::step(p, kGravity_W, el, rotors, 1e-3);
    const RigidBodyState el_rb = euler_lagrange::to_rigid_body(el);
    worst.position_m = std::max(worst.position_m, (ne.p_W - el_rb.p_W).norm());
    worst.attitude_rad = std::max(worst.attitude_rad, ne.q_WB.angularDistance(el_rb.q_WB));
  }
  return worst;
}

TEST(EulerLagrange, AgreesWithNewtonEulerFromFourStates) {
  RigidBodyState at_rest;
  at_rest.p_W = Eigen::Vector3d(0.0, 0.0, 2.0);
  RigidBodyState moving = at_rest;
  moving.v_W = Eigen::Vector3d(2.0, -1.0, 0.5);
  RigidBodyState rotating = at_rest;
  rotating.w_B = Eigen::Vector3d(0.4, -0.3, 0.8);
  RigidBodyState arbitrary;
  arbitrary.p_W = Eigen::Vector3d(1.0, -2.0, 7.0);
  arbitrary.v_W = Eigen::Vector3d(-0.5, 0.7, -0.2);
  arbitrary.q_WB = quaternion_from_euler(EulerAngles(0.3, -0.2, 1.0));
  arbitrary.w_B = Eigen::Vector3d(-0.2, 0.25, -0.4);
  for (const RigidBodyState& start : {at_rest, moving, rotating, arbitrary}) {
    const Deviation d = newton_euler_vs_euler_lagrange(start);
    EXPECT_LT(d.position_m, 1e-9);
    EXPECT_LT(d.attitude_rad, 1e-9);
  }
}

TEST(EulerLagrange, InertiaMatrixIsWTransposeIW) {
  const AirframeParams p = test::asymmetric();
  const EulerAngles eta(0.4, -0.7, 2.0);
  const Eigen::Matrix3d W = euler_rates_to_body_rates(eta);
  const Eigen::Matrix3d expected = W.transpose() * p.inertia_kg_m2.asDiagonal() * W;
  EXPECT_LT((euler_lagrange::inertia_matrix(p, eta) - expected).cwiseAbs().maxCoeff(), 1e-18);
}

TEST(EulerLagrange, PaperUngeneralizedTorqueDisagrees) {
  // E13: Eq. (28) with tau_B in place of W^T tau_B differs from Newton-Euler as soon as
  // the vehicle is tilted.
  const AirframeParams p = no_rotor_inertia();
  const EulerAngles eta(0.3, 0.4, 0.0);
  const Eigen::Vector3d tau_B(0.0, 0.0, 0.01);
  const Eigen::Matrix3d W = euler_rates_to_body_rates(eta);
  const Eigen::Matrix3d J = euler_lagrange::inertia_matrix(p, eta);
  const Eigen::Vector3d eta_ddot_paper = J.ldlt().solve(tau_B);
  const Eigen::Vector3d eta_ddot_ok = J.ldlt().solve(W.transpose() * tau_B);
  // Newton-Euler at rest: w_B' = I^{-1} tau_B, and eta'' = W^{-1} w_B' (since eta' = 0).
  const Eigen::Vector3d eta_ddot_ne = W.inverse() * tau_B.cwiseQuotient(p.inertia_kg_m2);
  EXPECT_LT((eta_ddot_ok - eta_ddot_ne).norm(), 1e-12 * eta_ddot_ne.norm());
  EXPECT_GT((eta_ddot_paper - eta_ddot_ne).norm(), 0.1 * eta_ddot_ne.norm());
}

// A perturbation of hover: 0.1 m on each position coordinate and 0.05 rad on one Euler
// angle (axis 0, 1, 2), at scale 1, starting at rest. Tilting two axes at once adds the
// cross-coupling phi * psi, which is also second order but larger than 1 % at 0.05 rad.
RigidBodyState perturbed_hover(double scale, int axis) {
  RigidBodyState s;
  s.p_W = Eigen::Vector3d(0.0, 0.0, 5.0) + Eigen::Vector3d(0.1, -0.1, 0.1) * scale;
  EulerAngles eta = EulerAngles::Zero();
  eta[axis] = 0.05 * scale;
  s.q_WB = quaternion_from_euler(eta);
  return s;
}

// The state of Eq. (33) relative to the hover point at (0, 0, 5).
PaperStateVector relative_to_hover(const RigidBodyState& s) {
  PaperStateVector X = paper_state_from_rigid_body(s);
  X[10] -= 5.0;
  return X;
}

struct BlockError {
  double absolute = 0.0;  // max over time of |X_model - X_nonlinear|_inf over the block
  double relative = 0.0;  // absolute / max over time of |X_nonlinear|_inf over the block
};

struct ModelError {
  BlockError attitude;     // phi, phi', theta, theta', psi, psi'
  BlockError translation;  // x, x', y, y', z, z'
};

// Flies Newton-Euler (hover thrust plus a small torque) and a reduced model side by side
// for 0.5 s. `reduced` maps (X, U, h) to X'.
template <class Reduced>
ModelError compare_to_nonlinear(double scale, int axis, const Reduced& reduced) {
  const AirframeParams p = luukkonen2011();
  const ControlInput U(p.mass_kg * 9.81, 2e-5 * scale, -2e-5 * scale, 1e-5 * scale);
  const RotorState rotors{mix(p, U).w_cmd_rad_s, RotorVector::Zero()};
  const double h = rotor_angular_momentum(p, rotors.w_rad_s);
  RigidBodyState nl = perturbed_hover(scale, axis);
  PaperStateVector X = relative_to_hover(nl);
  Eigen::Vector2d worst = Eigen::Vector2d::Zero(), size = Eigen::Vector2d::Zero();
  const double dt = 1e-3;
  for (int i = 0; i < 500; ++i) {
    nl = newton_euler::step(p, kGravity_W, nl, rotors, dt, AirOverStep{});
    X = rk4_step([&](double, const PaperStateVector& x) { return PaperStateVector(reduced(x, U, h)); }, X, dt);
    const PaperStateVector X_nl = relative_to_hover(nl);
    for (int block = 0; block < 2; ++block) {
      worst[block] = std::max(worst[block], (X - X_nl).segment<6>(6 * block).cwiseAbs().maxCoeff());
      size[block] = std::max(size[block], X_nl.segment<6>(6 * block).cwiseAbs().maxCoeff());
    }
  }
  return {{worst[0], worst[0] / size[0]}, {worst[1], worst[1] / size[1]}};
}

ModelError linear_error(double scale, int axis) {
  const hover_linear::Model model = hover_linear::linearize(luukkonen2011(), 9.81);
  return compare_to_nonlinear(scale, axis, [&](const PaperStateVector& X, const ControlInput& U, double) {
    return hover_linear::derivative(model, X, U);
  });
}

ModelError lpv_error(double scale, int axis) {
  const AirframeParams p = luukkonen2011();
  return compare_to_nonlinear(scale, axis, [&](const PaperStateVector& X, const ControlInput& U, double h) {
    PaperStateVector Xabs = X;
    Xabs[10] += 5.0;  // the LPV form is in absolute coordinates (gravity is affine, E9)
    return quasi_lpv::derivative(p, 9.81, Xabs, U, h);
  });
}

// Under 1 % at the nominal perturbation, and second-order: doubling the perturbation
// quadruples the error.
void expect_small_and_quadratic(const BlockError& nominal, const BlockError& doubled, int axis) {
  EXPECT_LT(nominal.relative, 0.01) << "axis " << axis;
  EXPECT_GT(nominal.absolute, 1e-12) << "axis " << axis;
  EXPECT_GT(doubled.absolute / nominal.absolute, 3.5) << "axis " << axis;
  EXPECT_LT(doubled.absolute / nominal.absolute, 4.5) << "axis " << axis;
}

TEST(HoverLinear, AttitudeWithinOnePercentAndErrorGrowsQuadratically) {
  for (int axis = 0; axis < 3; ++axis) {
    expect_small_and_quadratic(linear_error(1.0, axis).attitude, linear_error(2.0, axis).attitude, axis);
  }
}

TEST(HoverLinear, TranslationErrorIsTheTiltThrustLoss) {
  // A tilt phi costs vertical thrust m g (1 - cos phi) ~ m g phi^2 / 2 while it pushes
  // sideways with m g phi: the linear model misses the first, so its translational error
  // is phi / 2 of the lateral motion (2.5 % at 0.05 rad), still second order.
  for (int axis = 0; axis < 2; ++axis) {
    const BlockError nominal = linear_error(1.0, axis).translation, doubled = linear_error(2.0, axis).translation;
    EXPECT_NEAR(nominal.relative, 0.05 / 2, 0.1 * 0.05 / 2);
    EXPECT_GT(doubled.absolute / nominal.absolute, 3.5);
    EXPECT_LT(doubled.absolute / nominal.absolute, 4.5);
  }
}

TEST(QuasiLpv, WithinOnePercentAndErrorGrowsQuadratically) {
  // The LPV form keeps the full thrust direction (b4..b6), so translation is accurate too.
  for (int axis = 0; axis < 3; ++axis) {
    const ModelError nominal = lpv_error(1.0, axis), doubled = lpv_error(2.0, axis);
    expect_small_and_quadratic(nominal.attitude, doubled.attitude, axis);
    EXPECT_LT(nominal.translation.relative, 0.01) << "axis " << axis;
  }
}

TEST(QuasiLpv, HasTwelveRowsAndTorqueGainsAreOneOverInertia) {
  // E9: 12 x 12, b1..b3 = 1/I (the paper has 13 rows and l/I).
  const AirframeParams p = luukkonen2011();
  const quasi_lpv::Matrices M = quasi_lpv::matrices(p, 9.81, PaperStateVector::Zero(), 0.0);
  EXPECT_EQ(M.A.rows(), 12);
  EXPECT_DOUBLE_EQ(M.B(1, 1), 1.0 / p.inertia_kg_m2.x());
  EXPECT_DOUBLE_EQ(M.B(3, 2), 1.0 / p.inertia_kg_m2.y());
  EXPECT_DOUBLE_EQ(M.B(5, 3), 1.0 / p.inertia_kg_m2.z());
  // Gravity is affine (no -g/z entry, finite at z = 0) and drag opposes velocity (E6).
  EXPECT_TRUE(M.A.allFinite());
  EXPECT_DOUBLE_EQ(M.c[11], -9.81);
  EXPECT_LT(M.A(7, 7), 0.0);
}

TEST(HoverLinear, AngularRowsDivideByInertiaNotMass) {
  // E10: phi'' = U2 / Ixx. The paper's U2 / m is off by m / Ixx = 96x.
  const AirframeParams p = luukkonen2011();
  const hover_linear::Model model = hover_linear::linearize(p, 9.81);
  const PaperStateVector Xd =
      hover_linear::derivative(model, PaperStateVector::Zero(), ControlInput(p.mass_kg * 9.81, 1e-3, 0, 0));
  EXPECT_DOUBLE_EQ(Xd[1], 1e-3 / p.inertia_kg_m2.x());
  EXPECT_NEAR(Xd[11], 0.0, 1e-15);
}

TEST(HoverLinear, SmallRollAcceleratesTowardMinusY) {
  // E11: at psi = 0, y'' = -g phi, so an outer y loop must command phi_d = -u_y.
  const AirframeParams p = luukkonen2011();
  RigidBodyState s;
  s.q_WB = quaternion_from_euler(EulerAngles(0.01, 0.0, 0.0));
  const RotorState hover{RotorVector::Constant(hover_rotor_speed_rad_s(p, 9.81)), RotorVector::Zero()};
  const newton_euler::StateVector dx = newton_euler::derivative(p, kGravity_W, newton_euler::pack(s), hover, AirAtBody{});
  EXPECT_NEAR(dx[4], -9.81 * std::sin(0.01), 1e-12);
  // E5: the y row of Eq. (30) has -S_phi C_psi, as Eq. (12); the paper's +C_psi S_phi has the wrong sign.
  EXPECT_LT(dx[4], 0.0);
}

}  // namespace
}  // namespace quadsim
