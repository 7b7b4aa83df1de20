// The cascaded PID (controllers/cascaded_pid.hpp): its pieces against closed forms, and
// the closed loop on the analytical model against the linear prediction of its gains.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "closed_loop.hpp"
#include "quadsim/controllers/cascaded_pid.hpp"
#include "quadsim/controllers/metrics.hpp"
#include "quadsim/models/rigid_body.hpp"

namespace quadsim::testing {
namespace {

CascadedPidConfig default_config() { return cascaded_pid_config({}, luukkonen2011(), kGravity_m_s2); }

TEST(CascadedPid, AttitudeForThrustPointsBodyZAlongTheThrustAtTheSetYaw) {
  const Eigen::Vector3d F(1.0, -2.0, 8.0);
  const Eigen::Matrix3d R = attitude_for_thrust(F, 0.7);
  EXPECT_NEAR((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12) << "a rotation";
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
  EXPECT_NEAR((R.col(2) - F.normalized()).norm(), 0.0, 1e-12);
  // The body x axis lies in the plane of z_B and the heading x_C = (cos 0.7, sin 0.7, 0)
  // (Mellinger and Kumar's construction): y_B is normal to x_C, and x_B points ahead.
  const Eigen::Vector3d x_C(std::cos(0.7), std::sin(0.7), 0.0);
  EXPECT_NEAR(R.col(1).dot(x_C), 0.0, 1e-12);
  EXPECT_GT(R.col(0).dot(x_C), 0.9);
  // Vertical thrust: the yaw rotation itself.
  const Eigen::Matrix3d level = attitude_for_thrust(Eigen::Vector3d(0, 0, 4.6), 0.7);
  EXPECT_NEAR((level - Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix()).norm(), 0.0, 1e-12);
}

TEST(CascadedPid, AttitudeErrorGivesKpTimesTheAngleAndTakesTheShorterWay) {
  const CascadedPidConfig c = default_config();
  const Eigen::Matrix3d R = rotation_from_euler(EulerAngles(0.1, -0.2, 0.3));
  const Eigen::Matrix3d small = R * Eigen::AngleAxisd(1e-3, Eigen::Vector3d::UnitX()).toRotationMatrix();
  // 2 sin(a/2) = a (1 - a^2/24): exact to 1e-7 relative at a = 1e-3 rad.
  const Eigen::Vector3d w = attitude_rate_setpoint_rad_s(R, small, c);
  EXPECT_NEAR(w.x(), c.gains.attitude_roll_pitch_kp_1_s * 1e-3, 1e-9);
  EXPECT_NEAR(w.y(), 0.0, 1e-12);
  EXPECT_NEAR(w.z(), 0.0, 1e-12);
  const Eigen::Matrix3d yawed = R * Eigen::AngleAxisd(-1e-3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_NEAR(attitude_rate_setpoint_rad_s(R, yawed, c).z(), -c.gains.attitude_yaw_kp_1_s * 1e-3, 1e-9);
  // 3.5 rad about z one way is 2.78 rad the other: the set point turns the short way,
  // bounded at the yaw rate limit.
  const Eigen::Matrix3d far = R * Eigen::AngleAxisd(3.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_DOUBLE_EQ(attitude_rate_setpoint_rad_s(R, far, c).z(), -c.limits.rate_yaw_max_rad_s);
}

TEST(CascadedPid, ThrustIsBoundedInTiltAndMagnitudeVerticalFirst) {
  const CascadedPidConfig c = default_config();
  // Hover: m g straight up.
  EXPECT_NEAR((bounded_thrust_W_N(Eigen::Vector3d::Zero(), c) - Eigen::Vector3d(0, 0, c.mass_kg * 9.81)).norm(), 0.0,
              1e-12);
  // A horizontal demand beyond the tilt: cut to exactly tilt_max, the vertical kept.
  const Eigen::Vector3d F = bounded_thrust_W_N(Eigen::Vector3d(30.0, 40.0, 0.0), c);
  EXPECT_NEAR(F.z(), c.mass_kg * 9.81, 1e-12);
  EXPECT_NEAR(std::atan2(F.head<2>().norm(), F.z()), c.thrust.tilt_max_rad, 1e-12);
  EXPECT_NEAR(F.y() / F.x(), 40.0 / 30.0, 1e-12) << "the direction kept";
  // A climb beyond the thrust band: the vertical at its top, nothing left to tilt with.
  const Eigen::Vector3d up = bounded_thrust_W_N(Eigen::Vector3d(5.0, 0.0, 1e3), c);
  EXPECT_DOUBLE_EQ(up.z(), c.thrust.max_N);
  EXPECT_DOUBLE_EQ(up.x(), 0.0);
}

TEST(CascadedPid, TheVelocityIntegralDoesNotWindUpWhileSaturated) {
  CascadedPidConfig c = default_config();
  c.limits.velocity_integral_max_m_s2 = 50.0;  // a clamp far away: the back-calculation alone bounds it
  CascadedPidState s;
  // 10 s of a horizontal velocity error far beyond the tilt's reach (kp e = 80 m/s^2).
  constexpr int kSteps = 5000;
  constexpr double kDt_s = 2e-3;
  for (int i = 0; i < kSteps; ++i) velocity_loop_m_s2(Eigen::Vector3d(20.0, 0.0, 0.0), Eigen::Vector3d::Zero(), s, c, kDt_s);
  // dI/dt = ki (e - (a_unbounded - a_bounded) / kp) = ki (a_bounded - I) / kp: the
  // integral approaches the bound's acceleration, g tan(tilt_max), with time constant
  // kp / ki, not the clamp; by Euler's steps I_n = reach (1 - (1 - ki dt / kp)^n).
  const double reach = 9.81 * std::tan(c.thrust.tilt_max_rad);
  const double decay = std::pow(1.0 - c.gains.velocity_xy_ki_1_s2 * kDt_s / c.gains.velocity_xy_kp_1_s, kSteps);
  EXPECT_NEAR(s.velocity_integral_m_s2.x(), reach * (1.0 - decay), 1e-9);
  for (int i = 0; i < 10 * kSteps; ++i) velocity_loop_m_s2(Eigen::Vector3d(20.0, 0.0, 0.0), Eigen::Vector3d::Zero(), s, c, kDt_s);
  EXPECT_NEAR(s.velocity_integral_m_s2.x(), reach, 1e-9);
  // So when the error reverses the command leaves the bound at once (kp e below it);
  // wound up to the clamp it would have stayed saturated.
  const Eigen::Vector3d a = velocity_loop_m_s2(Eigen::Vector3d(-0.5, 0.0, 0.0), Eigen::Vector3d::Zero(), s, c, 2e-3);
  EXPECT_NEAR(a.x(), reach - c.gains.velocity_xy_kp_1_s * 0.5, 1e-9);
}

// The x loop, linearised about hover: v_sp = kp_p (r - x), a_sp = kp_v (v_sp - v) + I,
// I' = ki (v_sp - v), x'' = a - (D/m) x', and the tilt (so a = g theta) following a_sp
// through the attitude and rate loops as a first-order lag of time constant
// 1/kp_att + 1/kp_rate (each a P loop around an integrator): a fourth-order system. Its
// step response, integrated by RK4, is what the gains predict.
std::vector<double> linear_x_step(const CascadedPidGains& g, double drag_1_s, double step_m, double t_step_s,
                                  const std::vector<double>& t_s) {
  using State = Eigen::Vector4d;  // x, v, I, a
  const double lag_s = 1.0 / g.attitude_roll_pitch_kp_1_s + 1.0 / g.rate_roll_pitch_kp_1_s;
  return predicted_first_state<State>(
      [&](double t, const State& y) {
        const double r = t >= t_step_s ? step_m : 0.0;
        const double e_v = g.position_xy_kp_1_s * (r - y[0]) - y[1];
        const double a_sp = g.velocity_xy_kp_1_s * e_v + y[2];
        return State(y[1], y[3] - drag_1_s * y[1], g.velocity_xy_ki_1_s2 * e_v, (a_sp - y[3]) / lag_s);
      },
      t_s);
}

TEST(CascadedPid, ASmallStepFollowsTheLinearPredictionOfItsGains) {
  const AirframeParams airframe = luukkonen2011();
  const CascadedPidConfig config = cascaded_pid_config({}, airframe, kGravity_m_s2);
  AxisReference ref;
  ref.z = 5.0;
  constexpr double kStep_m = 0.2;  // small: v_sp 0.2 m/s, tilt below 0.1 rad
  ref.x = StepSignal{1.0, 0.0, kStep_m};
  RigidBodyState start;
  start.p_W.z() = 5.0;
  const Controller pid = [config, state = CascadedPidState{}](const Reference& r, const FlightMeasurement& m,
                                                               double dt) mutable {
    return cascaded_pid_step(r, m, state, config, dt);
  };
  const FlightLog log = fly(airframe, start, ref, pid, {1e-3, 2, 10.0});
  const std::vector<double> x = position_column(log, 0);
  const std::vector<double> predicted =
      linear_x_step(config.gains, airframe.linear_drag_kg_s.x() / airframe.mass_kg, kStep_m, 1.0, log.t_s);
  double worst = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) worst = std::max(worst, std::abs(x[i] - predicted[i]));
  // What the model leaves out (the motor lag, 50 rad/s, and the attitude loop's second
  // order) stays within 3 % of the step: 2.4 % measured (5.3 % without the inner loops' lag).
  EXPECT_LT(worst, 0.03 * kStep_m) << "max |x - x_linear| = " << worst << " m";
  const StepMetrics m = step_metrics(log.t_s, reference_position_column(log, 0), x);
  std::cout << "cascaded PID, 0.2 m x step: max deviation from the linear prediction " << worst << " m; rise "
            << m.rise_time_s << " s, settling " << m.settling_time_s << " s, overshoot " << m.overshoot_percent
            << " %\n";
  EXPECT_LT(m.overshoot_percent, 5.0);
  EXPECT_LT(m.settling_time_s, 4.0);
  EXPECT_LT(m.steady_state_error, 1e-3);
}

}  // namespace
}  // namespace quadsim::testing
