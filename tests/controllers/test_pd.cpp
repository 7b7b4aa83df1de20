// PD cascade: exact hover at zero error, single-axis commands of analytic size, E11/E12,
// the filtered derivative's closed form, pole placement on the hover-linear model, and
// Eq. (42) as the expanded form of the cascade.

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>
#include <string>

#include "quadsim/controllers/cascade.hpp"
#include "quadsim/controllers/pd.hpp"
#include "quadsim/models/hover_linear.hpp"
#include "quadsim/scenario/config/config_files.hpp"
#include "quadsim/world/assets.hpp"

namespace quadsim {
namespace {

constexpr double kG = 9.81;
constexpr double kDt = 0.002;

PdConfig default_config() {
  return pd_config_from_design(load_pd_design(asset_path("rules/pd.yaml")), luukkonen2011(), kG);
}

FlightMeasurement at(const Eigen::Vector3d& p_W, const EulerAngles& eta) {
  FlightMeasurement m;
  m.p_W = p_W;
  m.eta = eta;
  return m;
}

Reference position_ref(const Eigen::Vector3d& p_W, double psi) {
  Reference r;
  r.p_W = p_W;
  r.psi_rad = psi;
  return r;
}

TEST(Pd, ZeroErrorGivesExactlyHover) {
  const PdConfig c = default_config();
  PdState s;
  const FlightMeasurement m = at({1.0, -2.0, 3.0}, {0.0, 0.0, 0.4});
  for (int k = 0; k < 3; ++k) {
    const ControlInput U = pd_step(position_ref(m.p_W, 0.4), m, s, c, kDt);
    EXPECT_EQ(U, ControlInput(c.model.mass_kg * kG, 0.0, 0.0, 0.0));
  }
}

TEST(Pd, AltitudeErrorGivesThrustOnly) {
  const PdConfig c = default_config();
  PdState s;
  const ControlInput U = pd_step(position_ref({0.0, 0.0, 0.3}, 0.0), at({0.0, 0.0, 0.0}, {0, 0, 0}), s, c, kDt);
  EXPECT_DOUBLE_EQ(U[0], c.model.mass_kg * kG + c.z.kp * 0.3);  // first call: no derivative kick
  EXPECT_EQ(U.tail<3>(), Eigen::Vector3d::Zero());
}

TEST(Pd, XErrorCommandsPitchOnly) {
  const PdConfig c = default_config();
  PdState s;
  const ControlInput U = pd_step(position_ref({0.2, 0.0, 0.0}, 0.0), at({0.0, 0.0, 0.0}, {0, 0, 0}), s, c, kDt);
  EXPECT_DOUBLE_EQ(U[0], c.model.mass_kg * kG);
  EXPECT_EQ(U[1], 0.0);
  EXPECT_DOUBLE_EQ(U[2], c.theta.kp * c.x.kp * 0.2);  // theta_d = u_x: pitching nose-down along +x
  EXPECT_EQ(U[3], 0.0);
}

TEST(Pd, YErrorCommandsNegativeRoll) {  // E11: y'' = -g phi, so phi_d = -u_y
  const PdConfig c = default_config();
  PdState s;
  const ControlInput U = pd_step(position_ref({0.0, 0.2, 0.0}, 0.0), at({0.0, 0.0, 0.0}, {0, 0, 0}), s, c, kDt);
  EXPECT_DOUBLE_EQ(U[1], -c.phi.kp * c.y.kp * 0.2);
  EXPECT_EQ(U[2], 0.0);
  EXPECT_EQ(U[3], 0.0);
}

TEST(Pd, PositionCommandsAreRotatedByYaw) {
  // At psi = 90 deg, body x points along +y_W and body y along -x_W: moving along +x_W
  // takes positive roll (x'' = g phi s_psi), and no pitch.
  const PdConfig c = default_config();
  PdState s;
  const double psi = std::numbers::pi / 2.0;
  const ControlInput U = pd_step(position_ref({0.2, 0.0, 0.0}, psi), at({0.0, 0.0, 0.0}, {0, 0, psi}), s, c, kDt);
  EXPECT_NEAR(U[1], c.phi.kp * c.x.kp * 0.2, 1e-15);
  EXPECT_NEAR(U[2], 0.0, 1e-15);
}

TEST(Pd, TiltCommandIsLimited) {
  const PdConfig c = default_config();
  PdState s;
  const ControlInput U = pd_step(position_ref({300.0, 400.0, 0.0}, 0.0), at({0.0, 0.0, 0.0}, {0, 0, 0}), s, c, kDt);
  // (phi_d, theta_d) = tilt_max (-4, 3)/5: the direction is kept, the norm limited.
  EXPECT_NEAR(U[1], c.phi.kp * -0.8 * c.limits.tilt_max_rad, 1e-12);
  EXPECT_NEAR(U[2], c.theta.kp * 0.6 * c.limits.tilt_max_rad, 1e-12);
}

TEST(Pd, AttitudeDirectTracksEtaAndHoldsAltitude) {
  const PdConfig c = default_config();
  PdState s;
  Reference r = position_ref({50.0, 50.0, 0.0}, 0.0);  // x, y ignored in attitude-direct mode
  r.attitude_direct = true;
  r.eta_d = {0.0, 0.0, 0.1};
  const ControlInput U = pd_step(r, at({0.0, 0.0, 0.0}, {0, 0, 0}), s, c, kDt);
  EXPECT_EQ(U.head<3>(), Eigen::Vector3d(c.model.mass_kg * kG, 0.0, 0.0));
  EXPECT_DOUBLE_EQ(U[3], c.psi.kp * 0.1);
}

TEST(Pd, ThrustIsTiltCompensatedWithClamp) {  // E12: vertical thrust m g needs m g / (C_phi C_theta)
  const PdConfig c = default_config();
  for (const EulerAngles& eta : {EulerAngles(0.2, 0.1, 0.0), EulerAngles(1.4, 0.0, 0.0)}) {
    PdState s;
    Reference r;
    r.attitude_direct = true;
    r.eta_d = eta;
    const ControlInput U = pd_step(r, at({0.0, 0.0, 0.0}, eta), s, c, kDt);
    const double cos_tilt = std::max(std::cos(eta.x()) * std::cos(eta.y()), c.limits.min_tilt_cos);
    EXPECT_DOUBLE_EQ(U[0], c.model.mass_kg * kG / cos_tilt);
  }
}

TEST(Pd, YawErrorIsWrapped) {
  const PdConfig c = default_config();
  PdState s;
  Reference r;
  r.attitude_direct = true;
  r.eta_d = {0.0, 0.0, 3.0};
  const ControlInput U = pd_step(r, at({0.0, 0.0, 0.0}, {0.0, 0.0, -3.0}), s, c, kDt);
  EXPECT_NEAR(U[3], c.psi.kp * (6.0 - 2.0 * std::numbers::pi), 1e-12);  // the short way round
}

TEST(WrapAngle, MapsToHalfOpenIntervalAndKeepsInRangeValuesExact) {
  constexpr double pi = std::numbers::pi;
  EXPECT_EQ(wrap_angle(pi), pi);
  EXPECT_EQ(wrap_angle(-pi), pi);  // (-pi, pi]: -pi is the same angle as pi
  EXPECT_EQ(wrap_angle(0.25), 0.25);
  EXPECT_EQ(wrap_angle(-3.0), -3.0);
  EXPECT_NEAR(wrap_angle(3.0 * pi + 0.5), -pi + 0.5, 1e-15);
  EXPECT_NEAR(wrap_angle(-2.0 * pi - 0.5), -0.5, 1e-15);
  EXPECT_NEAR(wrap_angle(100.0), 100.0 - 32.0 * pi, 1e-13);
}

TEST(FilteredDerivative, RampResponseIsBackwardEulerClosedForm) {
  // For x = v t: d_k = v (1 - a^k), a = 1/(1 + N dt), with d_0 = 0 (no kick at start).
  const double N = 100.0, v = 2.5, a = 1.0 / (1.0 + N * kDt);
  FilteredDerivative f;
  for (int k = 0; k < 50; ++k)
    EXPECT_NEAR(filtered_derivative(f, v * k * kDt, N, kDt), v * (1.0 - std::pow(a, k)), 1e-12);
}

TEST(Pd, DerivativeActsOnTheError) {
  const PdConfig c = default_config();
  PdState s;
  Reference r;
  r.p_W.z() = 1.0;
  pd_step(r, at({0.0, 0.0, 0.0}, {0, 0, 0}), s, c, kDt);
  const ControlInput U = pd_step(r, at({0.0, 0.0, 0.01}, {0, 0, 0}), s, c, kDt);
  const double N = c.z.derivative_filter_rad_s;
  const double edot = N * (0.99 - 1.0) / (1.0 + N * kDt);
  EXPECT_NEAR(U[0], c.model.mass_kg * kG + c.z.kp * 0.99 + c.z.kd * edot, 1e-12);
}

// Closed-loop eigenvalues of one loop of the hover-linear model equal the placed poles.
void expect_poles(const Eigen::Matrix2d& A_cl, const LoopDesign& p) {
  Eigen::Vector2cd ev = Eigen::EigenSolver<Eigen::Matrix2d>(A_cl).eigenvalues();
  if (ev[0].real() < ev[1].real()) std::swap(ev[0], ev[1]);
  EXPECT_NEAR(ev[0].real(), -p.slow_rad_s(), 1e-9);
  EXPECT_NEAR(ev[1].real(), -p.fast_rad_s(), 1e-9);
  EXPECT_NEAR(ev[0].imag(), 0.0, 1e-9);
}

TEST(Pd, PolePlacementOnTheHoverLinearModel) {
  const AirframeParams af = luukkonen2011();
  const PdDesign d = load_pd_design(asset_path("rules/pd.yaml"));
  const PdConfig c = pd_config_from_design(d, af, kG);
  const hover_linear::Model lin = hover_linear::linearize(af, kG);
  // State pairs (position, rate) of Eq. (33) and the input that drives each loop.
  // Attitude: U2 = -kp phi - kd phi'. Altitude: U1 - m g = -kp z - kd z'.
  const auto loop = [&](int i, int input, const PdGains& k) {
    Eigen::Matrix2d A = lin.A.block<2, 2>(i, i);
    A.row(1) -= lin.B(i + 1, input) * Eigen::RowVector2d(k.kp, k.kd);
    return A;
  };
  expect_poles(loop(0, 1, c.phi), d.loops.phi);
  expect_poles(loop(2, 2, c.theta), d.loops.theta);
  expect_poles(loop(4, 3, c.psi), d.loops.psi);
  expect_poles(loop(10, 0, c.z), d.loops.z);
  // Position, inner loop ideal (theta = theta_d = u_x): x'' = g u_x - (D/m) x'.
  Eigen::Matrix2d Ax = lin.A.block<2, 2>(6, 6);
  Ax.row(1) -= lin.A(7, 2) * Eigen::RowVector2d(c.x.kp, c.x.kd);
  expect_poles(Ax, d.loops.x);
}

TEST(Pd, Eq42IsTheExpandedCascade) {
  // U3 = kdx kdt e_x'' + (kdx kpt + kpx kdt) e_x' + kpx kpt e_x - (kdt theta' + kpt theta)
  // at psi = 0 with the tilt limit inactive. The N-filters are linear, so the cascade
  // expands exactly in discrete time too, once each derivative is taken through the
  // filter of the loop that takes it: D_t for the theta loop, D_x for the x loop, so
  // e_x'' = D_t D_x e_x and the e_x' of the two cross terms are D_x e_x and D_t e_x.
  const PdConfig c = default_config();
  PdState s;
  FilteredDerivative dx_ex, dt_ex, dt_dx_ex, dt_theta;
  const double Nx = c.x.derivative_filter_rad_s, Nt = c.theta.derivative_filter_rad_s;
  Reference r;
  r.p_W.x() = 0.3;
  for (int k = 0; k < 20; ++k) {
    const double t = k * kDt;
    const FlightMeasurement m = at({0.1 * std::sin(5.0 * t), 0.0, 0.0}, {0.0, 0.05 * std::cos(7.0 * t), 0.0});
    const ControlInput U = pd_step(r, m, s, c, kDt);
    const double e_x = r.p_W.x() - m.p_W.x(), theta = m.eta.y();
    const double dx_e = filtered_derivative(dx_ex, e_x, Nx, kDt);
    const double dt_e = filtered_derivative(dt_ex, e_x, Nt, kDt);
    const double dtdx_e = filtered_derivative(dt_dx_ex, dx_e, Nt, kDt);
    const double dtheta = filtered_derivative(dt_theta, theta, Nt, kDt);
    const PdGains &x = c.x, &th = c.theta;
    const double U3 = x.kd * th.kd * dtdx_e + x.kd * th.kp * dx_e + x.kp * th.kd * dt_e + x.kp * th.kp * e_x -
                      (th.kd * dtheta + th.kp * theta);
    EXPECT_NEAR(U[2], U3, 1e-12) << "k = " << k;
  }
}

}  // namespace
}  // namespace quadsim
