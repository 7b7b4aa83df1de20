// The geometric SE(3) controller (controllers/se3.hpp) and the flat feed-forward it reads
// (controllers/flatness.hpp): the attitude error and the reference's body rates against
// closed forms and finite differences, the integrator against the steady force it must
// hold, and the closed loop on the analytical model against the linear prediction of its
// gains.

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <complex>

#include "closed_loop.hpp"
#include "quadsim/controllers/flatness.hpp"
#include "quadsim/controllers/metrics.hpp"
#include "quadsim/controllers/se3.hpp"
#include "quadsim/models/rigid_body.hpp"

namespace quadsim::testing {
namespace {

Se3Config default_config() { return se3_config({}, luukkonen2011(), kGravity_m_s2); }

TEST(Se3, TheAttitudeErrorIsTheSineOfTheAngleAboutTheAxis) {
  const Eigen::Matrix3d R_d = rotation_from_euler(EulerAngles(0.2, -0.1, 1.3));
  const Eigen::Vector3d u = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  for (const double theta : {1e-3, 0.4, 1.2, 2.5}) {
    const Eigen::Matrix3d R = R_d * Eigen::AngleAxisd(theta, u).toRotationMatrix();
    EXPECT_NEAR((attitude_error(R, R_d) - std::sin(theta) * u).norm(), 0.0, 1e-14) << theta;
    EXPECT_NEAR((attitude_error(R_d, R) + std::sin(theta) * u).norm(), 0.0, 1e-14) << "odd in the error " << theta;
  }
}

TEST(Se3, AtHoverItAsksForTheWeightAndNoMoment) {
  const Se3Config c = default_config();
  Reference ref;
  ref.p_W = Eigen::Vector3d(1, 2, 3);
  ref.psi_rad = 0.4;
  ref.eta_d.z() = 0.4;
  FlightMeasurement meas;
  meas.p_W = ref.p_W;
  meas.eta = EulerAngles(0, 0, 0.4);
  Se3State s;
  const ControlInput U = se3_step(ref, meas, s, c, 2e-3);
  EXPECT_NEAR(U[0], c.mass_kg * kGravity_m_s2, 1e-12);
  EXPECT_NEAR(U.tail<3>().norm(), 0.0, 1e-12);
}

// R(t) = attitude_for_thrust(a(t) + g e_z, psi(t)) differenced in time: w = vee(R^T R').
Eigen::Vector3d differenced_rates(const std::function<Reference(double)>& reference, double t, double h) {
  const auto R = [&](double at) {
    const Reference r = reference(at);
    return attitude_for_thrust(r.a_W + Eigen::Vector3d(0, 0, kGravity_m_s2), r.psi_rad);
  };
  const Eigen::Matrix3d S = R(t).transpose() * (R(t + h) - R(t - h)) / (2.0 * h);
  return {S(2, 1), S(0, 2), S(1, 0)};
}

void expect_flat_rates_match_the_attitude_s_derivative(const ReferenceSpec& spec, double t0, double t1) {
  const auto reference = reference_function(spec);
  double worst_w = 0.0, worst_dw = 0.0, largest_w = 0.0;
  for (double t = t0; t < t1; t += 0.37) {
    const FlatRates f = flat_rates(reference(t), kGravity_m_s2);
    worst_w = std::max(worst_w, (f.w_B_rad_s - differenced_rates(reference, t, 1e-5)).norm());
    constexpr double h = 1e-4;
    const Eigen::Vector3d dw = (flat_rates(reference(t + h), kGravity_m_s2).w_B_rad_s -
                                flat_rates(reference(t - h), kGravity_m_s2).w_B_rad_s) /
                               (2.0 * h);
    worst_dw = std::max(worst_dw, (f.dw_B_rad_s2 - dw).norm());
    largest_w = std::max(largest_w, f.w_B_rad_s.norm());
  }
  std::cout << "flat rates up to " << largest_w << " rad/s: |w - differenced| <= " << worst_w
            << " rad/s, |dw - differenced| <= " << worst_dw << " rad/s^2\n";
  EXPECT_GT(largest_w, 0.2) << "a reference that turns";
  EXPECT_LT(worst_w, 1e-7);
  EXPECT_LT(worst_dw, 1e-5);
}

TEST(Se3, TheFlatRatesAreTheDerivativesOfTheAttitudeTheReferenceAsksFor) {
  AxisReference turning;  // a figure-eight that climbs and yaws: every term of the rates
  turning.x = SineSignal{3.0, 0.5, 0.0, 0.0};
  turning.y = SineSignal{1.5, 1.0, 0.3, 0.0};
  turning.z = SineSignal{0.5, 0.7, 0.0, 3.0};
  turning.psi = SineSignal{0.8, 0.4, 0.2, 0.1};
  expect_flat_rates_match_the_attitude_s_derivative(turning, 0.1, 12.0);
  MinSnapReference snap;
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(2, 1, 2), Eigen::Vector3d(3, -1, 1.5),
                                   Eigen::Vector3d(0, -2, 1)}) {
    snap.points.push_back({p});
  }
  snap.speed_m_s = 1.5;
  snap.psi_rad = 0.6;
  expect_flat_rates_match_the_attitude_s_derivative(snap, 0.05, 6.0);
}

TEST(Se3, FreeFallFeedsNothingForward) {
  Reference falling;
  falling.a_W = Eigen::Vector3d(0, 0, -kGravity_m_s2);
  falling.j_W = Eigen::Vector3d(1, 2, 3);
  const FlatRates f = flat_rates(falling, kGravity_m_s2);
  EXPECT_EQ(f.w_B_rad_s, Eigen::Vector3d::Zero());
  EXPECT_EQ(f.dw_B_rad_s2, Eigen::Vector3d::Zero());
}

TEST(Se3, TheIntegralHoldsAWrongMassAtItsClosedForm) {
  // The controller believes the mass is 1.2 m: at rest its thrust m_b (g - I_z) must be
  // the weight m g, so I_z = g (1 - 1 / 1.2), and the vehicle ends on its set point.
  Se3Params p;
  p.mass_error = 0.2;
  const AirframeParams airframe = luukkonen2011();
  const Se3Config config = se3_config(p, airframe, kGravity_m_s2);
  AxisReference ref;
  ref.z = 2.0;
  RigidBodyState start;
  start.p_W.z() = 2.0;
  Se3State state;
  const Controller se3 = [&config, &state](const Reference& r, const FlightMeasurement& m, double dt) {
    return se3_step(r, m, state, config, dt);
  };
  const FlightLog log = fly(airframe, start, ref, se3, {1e-3, 2, 12.0});
  const double expected = kGravity_m_s2 * (1.0 - 1.0 / 1.2);
  std::cout << "integral " << state.position_integral_m_s2.z() << " m/s^2 against " << expected << "; z error "
            << log.p_W.back().z() - 2.0 << " m\n";
  EXPECT_NEAR(state.position_integral_m_s2.z(), expected, 1e-4 * expected);
  EXPECT_NEAR(log.p_W.back().z(), 2.0, 1e-4);
}

TEST(Se3, TheIntegralWaitsWhileTheErrorIsCutOrTheThrustSaturated) {
  const Se3Config c = default_config();
  FlightMeasurement meas;
  Reference far;
  far.p_W = Eigen::Vector3d(0, 0, 1.5 * c.limits.position_error_max_m);  // beyond the cut
  Se3State s;
  se3_force_W_N(far, meas, s, c, 0.01);
  EXPECT_EQ(s.position_integral_m_s2, Eigen::Vector3d::Zero());
  Reference sideways;  // inside the cut, but the tilt bound clips the force
  sideways.p_W = Eigen::Vector3d(0.9 * c.limits.position_error_max_m, 0, 0);
  const Eigen::Vector3d F = se3_force_W_N(sideways, meas, s, c, 0.01);
  EXPECT_NEAR(std::atan2(F.head<2>().norm(), F.z()), c.thrust.tilt_max_rad, 1e-12);
  EXPECT_EQ(s.position_integral_m_s2, Eigen::Vector3d::Zero());
  Reference near;
  near.p_W = Eigen::Vector3d(0.1, 0, 0);  // inside both: I += ki e_x dt
  se3_force_W_N(near, meas, s, c, 0.01);
  EXPECT_NEAR(s.position_integral_m_s2.x(), c.gains.position_ki_1_s3 * -0.1 * 0.01, 1e-15);
}

// The x loop linearised about hover: x'' = g theta - (D/m) x', the attitude a second-order
// loop theta'' = kR (theta_d - theta) - kw theta' on theta_d = a_x / g, and
// a_x = -kx (x - r) - kv x' - I with I' = ki_v x' + ki_x (x - r): a fifth-order system.
Eigen::Matrix<double, 5, 5> linear_x_loop(const Se3Gains& g, double drag_1_s) {
  Eigen::Matrix<double, 5, 5> A = Eigen::Matrix<double, 5, 5>::Zero();  // x, v, I, theta, theta'
  const double kR = g.attitude_roll_pitch_kp_1_s2;
  A(0, 1) = 1.0;
  A(1, 1) = -drag_1_s;
  A(1, 3) = kGravity_m_s2;
  A(2, 0) = g.position_ki_1_s3;
  A(2, 1) = g.velocity_ki_1_s2;
  A(3, 4) = 1.0;
  A.row(4) << -kR * g.position_kp_1_s2 / kGravity_m_s2, -kR * g.velocity_kd_1_s / kGravity_m_s2, -kR / kGravity_m_s2,
      -kR, -g.rate_roll_pitch_kd_1_s;
  return A;
}

TEST(Se3, TheDefaultGainsPlaceTheHoverPolesWhereTheDocsSay) {
  const Se3Gains g;
  // The position loop with the attitude ideal: s^3 + kv s^2 + (kx + ki_v) s + ki_x, its
  // step's zero -ki_x / kx on the real pole.
  Eigen::Matrix3d companion;
  companion << 0, 1, 0, 0, 0, 1, -g.position_ki_1_s3, -(g.position_kp_1_s2 + g.velocity_ki_1_s2), -g.velocity_kd_1_s;
  std::vector<std::complex<double>> poles;
  for (const auto& p : companion.eigenvalues()) poles.push_back(p);
  std::sort(poles.begin(), poles.end(), [](auto a, auto b) { return a.imag() < b.imag(); });
  EXPECT_NEAR(std::abs(poles[0] - std::complex<double>(-2.4, -1.8)), 0.0, 1e-9);
  EXPECT_NEAR(std::abs(poles[1] - std::complex<double>(-1.5, 0.0)), 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(-g.position_ki_1_s3 / g.position_kp_1_s2, -1.5);
  // The attitude loop: 14 rad/s at damping 0.8.
  EXPECT_DOUBLE_EQ(std::sqrt(g.attitude_roll_pitch_kp_1_s2), 14.0);
  EXPECT_DOUBLE_EQ(g.rate_roll_pitch_kd_1_s / (2.0 * 14.0), 0.8);
  // With the attitude loop and the drag, every pole of the fifth-order loop is stable and
  // the slowest moves by less than 15 %.
  const AirframeParams airframe = luukkonen2011();
  const auto full = linear_x_loop(g, airframe.linear_drag_kg_s.x() / airframe.mass_kg).eigenvalues();
  double slowest = -1e9;
  for (const auto& p : full) slowest = std::max(slowest, p.real());
  std::cout << "fifth-order x loop poles:";
  for (const auto& p : full) std::cout << " " << p;
  std::cout << "\n";
  EXPECT_LT(slowest, 0.0);
  EXPECT_NEAR(slowest, -1.5, 0.15 * 1.5);
}

std::vector<double> linear_x_step(const Se3Gains& g, double drag_1_s, double step_m, double t_step_s,
                                  const std::vector<double>& t_s) {
  using State = Eigen::Matrix<double, 5, 1>;
  const Eigen::Matrix<double, 5, 5> A = linear_x_loop(g, drag_1_s);
  State B;  // the reference's entry: x - r in a_x and in I'
  B << 0, 0, -g.position_ki_1_s3, 0, g.attitude_roll_pitch_kp_1_s2 * g.position_kp_1_s2 / kGravity_m_s2;
  return predicted_first_state<State>(
      [&](double t, const State& y) -> State { return A * y + B * (t >= t_step_s ? step_m : 0.0); }, t_s);
}

TEST(Se3, ASmallStepFollowsTheLinearPredictionOfItsGains) {
  const AirframeParams airframe = luukkonen2011();
  const Se3Config config = se3_config({}, airframe, kGravity_m_s2);
  AxisReference ref;
  ref.z = 5.0;
  constexpr double kStep_m = 0.2;  // inside the error's cut, tilt below 0.25 rad
  ref.x = StepSignal{1.0, 0.0, kStep_m};
  RigidBodyState start;
  start.p_W.z() = 5.0;
  const Controller se3 = [config, state = Se3State{}](const Reference& r, const FlightMeasurement& m,
                                                       double dt) mutable { return se3_step(r, m, state, config, dt); };
  const FlightLog log = fly(airframe, start, ref, se3, {1e-3, 2, 10.0});
  const std::vector<double> x = position_column(log, 0);
  const std::vector<double> predicted =
      linear_x_step(config.gains, airframe.linear_drag_kg_s.x() / airframe.mass_kg, kStep_m, 1.0, log.t_s);
  double worst = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) worst = std::max(worst, std::abs(x[i] - predicted[i]));
  const StepMetrics m = step_metrics(log.t_s, reference_position_column(log, 0), x);
  std::cout << "SE(3), 0.2 m x step: max deviation from the linear prediction " << worst << " m; rise "
            << m.rise_time_s << " s, settling " << m.settling_time_s << " s, overshoot " << m.overshoot_percent
            << " %\n";
  // What the model leaves out (the motor lag, 50 rad/s; the tilt's tangent) stays within
  // 3 % of the step.
  EXPECT_LT(worst, 0.03 * kStep_m) << "max |x - x_linear| = " << worst << " m";
  // The zero cancels the real pole: the pair alone, 3 rad/s at damping 0.8, overshoots
  // exp(-pi 0.8 / 0.6) = 1.52 % and settles to 2 % in about 4 / (0.8 3) = 1.7 s.
  EXPECT_LT(m.overshoot_percent, 3.0);
  EXPECT_LT(m.settling_time_s, 3.0);
  EXPECT_LT(m.steady_state_error, 1e-3);
}

}  // namespace
}  // namespace quadsim::testing
