// quadsim fit's estimators against logs flown here from known airframes: exact recovery
// from a noise-free log, recovery within 3 standard errors from a noisy one, the motor
// lag's time constants, the prediction error's closed form, and the refusals' messages.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "quadsim/estimation/identification.hpp"
#include "quadsim/models/mixer.hpp"
#include "quadsim/models/motor.hpp"
#include "quadsim/models/newton_euler.hpp"

namespace quadsim::identification {
namespace {

constexpr double kG = 9.81;
constexpr double kDt = 0.001;

struct Noise {
  double position_m = 0.0, velocity_m_s = 0.0, attitude_rad = 0.0, rate_rad_s = 0.0, rotor_rad_s = 0.0;
};

// The airframe the logs are flown with: the paper's, moved away from it in every
// parameter the fit estimates.
AirframeParams truth() {
  AirframeParams a = luukkonen2011();
  a.thrust_coeff_N_s2 *= 1.06;
  a.drag_torque_coeff_Nm_s2 *= 0.9;
  a.inertia_kg_m2 = {5.3e-3, 4.6e-3, 9.5e-3};
  a.linear_drag_kg_s = {0.3, 0.2, 0.35};
  a.motor.time_constant_s = 0.03;
  a.motor.time_constant_down_s = 0.045;
  return a;
}

// A flight of duration_s at 1 kHz: an attitude PD on the mixer follows roll, pitch and
// yaw sinusoids while an altitude PD holds 2 m with a thrust sinusoid on top; the
// motors lag their commands; Newton-Euler integrates. Each row is logged with Gaussian
// noise on every column. tilt_rad: the roll and pitch sinusoids' amplitude.
std::vector<LogSample> fly(const AirframeParams& a, double duration_s, const Noise& noise, unsigned seed,
                           double tilt_rad = 0.2) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  const auto noisy = [&](const Eigen::Vector3d& v, double s) { return (v + s * Eigen::Vector3d(n01(rng), n01(rng), n01(rng))).eval(); };
  const Eigen::Vector3d g_W(0.0, 0.0, -kG);
  RigidBodyState x;
  x.p_W = {0.0, 0.0, 2.0};
  RotorVector w = RotorVector::Constant(hover_rotor_speed_rad_s(a, kG));
  const MotorDecay decay = motor_decay(a.motor, kDt);
  const auto logged = [&](double t, const RotorVector& cmd) {
    LogSample s;
    s.t_s = t;
    s.state.p_W = noisy(x.p_W, noise.position_m);
    s.state.v_W = noisy(x.v_W, noise.velocity_m_s);
    const Eigen::Vector3d tilt = noisy(Eigen::Vector3d::Zero(), noise.attitude_rad);
    s.state.q_WB = (x.q_WB * Eigen::Quaterniond(Eigen::AngleAxisd(tilt.norm(), tilt.normalized()))).normalized();
    if (tilt.norm() == 0.0) s.state.q_WB = x.q_WB;
    s.state.w_B = noisy(x.w_B, noise.rate_rad_s);
    s.w_rad_s = w + noise.rotor_rad_s * RotorVector(n01(rng), n01(rng), n01(rng), n01(rng));
    s.w_cmd_rad_s = cmd;
    return s;
  };
  std::vector<LogSample> log{logged(0.0, RotorVector::Constant(std::nan("")))};
  const auto steps = static_cast<int>(std::lround(duration_s / kDt));
  for (int k = 1; k <= steps; ++k) {
    const double t = (k - 1) * kDt, two_pi = 2.0 * std::numbers::pi;
    const Eigen::Vector3d eta_ref(tilt_rad * std::sin(two_pi * 0.7 * t), tilt_rad * std::sin(two_pi * 0.5 * t + 1.0),
                                  0.5 * std::sin(two_pi * 0.3 * t));
    const EulerAngles eta = euler_from_rotation(x.q_WB.toRotationMatrix());
    ControlInput U;
    U[0] = a.mass_kg * (kG + 1.5 * std::sin(two_pi * 1.1 * t) + 4.0 * (2.0 - x.p_W.z()) - 3.0 * x.v_W.z()) /
           (std::cos(eta.x()) * std::cos(eta.y()));
    U.tail<3>() = a.inertia_kg_m2.cwiseProduct(80.0 * (eta_ref - eta) - 15.0 * x.w_B);
    const RotorVector cmd = mix(a, U).w_cmd_rad_s;
    RotorVector next;
    for (int i = 0; i < 4; ++i) next[i] = cmd[i] + (w[i] - cmd[i]) * (cmd[i] >= w[i] ? decay.up : decay.down);
    x = newton_euler::step(a, g_W, x, {w, (next - w) / kDt}, kDt, AirOverStep{});
    w = next;
    log.push_back(logged(k * kDt, cmd));
  }
  return log;
}

const std::vector<FitParameter> kRigidBody{FitParameter::k_thrust, FitParameter::k_torque, FitParameter::inertia,
                                           FitParameter::drag};

// The fitted keys of kRigidBody, in order, with their values in `a`.
std::vector<std::pair<std::string, double>> rigid_body_values(const AirframeParams& a) {
  return {{"thrust_coeff_N_s2", a.thrust_coeff_N_s2},     {"drag_torque_coeff_Nm_s2", a.drag_torque_coeff_Nm_s2},
          {"inertia_kg_m2[0]", a.inertia_kg_m2[0]},       {"inertia_kg_m2[1]", a.inertia_kg_m2[1]},
          {"inertia_kg_m2[2]", a.inertia_kg_m2[2]},       {"linear_drag_kg_s[0]", a.linear_drag_kg_s[0]},
          {"linear_drag_kg_s[1]", a.linear_drag_kg_s[1]}, {"linear_drag_kg_s[2]", a.linear_drag_kg_s[2]}};
}

double value_of(const FitResult& r, const std::string& key) {
  for (const FittedValue& v : r.values) {
    if (v.key == key) return v.fitted;
  }
  ADD_FAILURE() << "no " << key;
  return 0.0;
}

TEST(Identification, RecoversEveryRigidBodyParameterFromANoiseFreeLog) {
  const AirframeParams a = truth();
  const std::vector<LogSample> log = fly(a, 10.0, {}, 1);
  const FitResult r = fit(luukkonen2011(), log, {kRigidBody});
  ASSERT_EQ(r.values.size(), 8u);
  // The trapezoid rule over 1 ms intervals is the only error: second order in h.
  EXPECT_NEAR(value_of(r, "thrust_coeff_N_s2") / a.thrust_coeff_N_s2, 1.0, 1e-5);
  EXPECT_NEAR(value_of(r, "drag_torque_coeff_Nm_s2") / a.drag_torque_coeff_Nm_s2, 1.0, 1e-4);
  for (int i = 0; i < 3; ++i) {
    const std::string n = std::to_string(i);
    EXPECT_NEAR(value_of(r, "inertia_kg_m2[" + n + "]") / a.inertia_kg_m2[i], 1.0, 1e-4) << i;
    EXPECT_NEAR(value_of(r, "linear_drag_kg_s[" + n + "]") / a.linear_drag_kg_s[i], 1.0, 1e-3) << i;
  }
  EXPECT_EQ(r.equation_error.windows, 99u);  // 10 s of 101-sample windows
  EXPECT_EQ(r.refinement.windows, 0u);
  EXPECT_LT(r.equation_error.residual_rms[2], 1e-4);  // m/s^2
  EXPECT_EQ(r.fitted.thrust_coeff_N_s2, value_of(r, "thrust_coeff_N_s2"));
}

TEST(Identification, ANoisyLogGivesEachParameterWithinThreeStandardErrorsAndTheIssuesBands) {
  const AirframeParams a = truth();
  const Noise noise{0.001, 0.01, 0.1 * kDegToRad, 0.005, 0.5};
  const std::vector<LogSample> log = fly(a, 20.0, noise, 2);
  const FitResult r = fit(luukkonen2011(), log, {kRigidBody});
  const std::vector<std::pair<std::string, double>> expected = rigid_body_values(a);
  for (std::size_t j = 0; j < expected.size(); ++j) {
    const FittedValue& v = r.values[j];
    ASSERT_EQ(v.key, expected[j].first);
    EXPECT_LT(std::abs(v.fitted - expected[j].second), 3.0 * v.std_error) << v.key << " " << v.fitted << " +- " << v.std_error;
    const double band = j < 2 ? 0.02 : j < 5 ? 0.05 : 1.0;
    EXPECT_LT(std::abs(v.fitted / expected[j].second - 1.0), band) << v.key;
    EXPECT_GT(v.std_error, 0.0) << v.key;
  }
  // The same log gives the same bytes.
  const FitResult again = fit(luukkonen2011(), log, {kRigidBody});
  for (std::size_t j = 0; j < r.values.size(); ++j) EXPECT_EQ(again.values[j].fitted, r.values[j].fitted);
}

TEST(Identification, TheRefinementRemovesTheTrapezoidsErrorAndKeepsWithinItsStandardErrors) {
  const AirframeParams a = truth();
  const std::vector<std::pair<std::string, double>> expected = rigid_body_values(a);
  FitSettings settings{kRigidBody};
  settings.refine_window_s = 0.25;
  // The log is RK4 at its own rows with the rotor speeds linear over each, as the
  // refinement predicts it: its estimate is the truth to rounding, where the equation
  // error's trapezoid rule leaves parts in 1e5.
  const FitResult exact = fit(luukkonen2011(), fly(a, 20.0, {}, 1), settings);
  EXPECT_EQ(exact.refinement.windows, 79u);
  EXPECT_LT(exact.refinement.residual_rms[2], 1e-9);  // m
  double worst_first = 0.0;
  for (std::size_t j = 0; j < expected.size(); ++j) {
    const FittedValue& v = exact.values[j];
    EXPECT_NEAR(v.fitted / expected[j].second, 1.0, 1e-7) << v.key;
    worst_first = std::max(worst_first, std::abs(v.equation_error / expected[j].second - 1.0));
  }
  EXPECT_GT(worst_first, 1e-6);
  const Noise noise{0.001, 0.01, 0.1 * kDegToRad, 0.005, 0.5};
  const FitResult noisy = fit(luukkonen2011(), fly(a, 20.0, noise, 2), settings);
  for (std::size_t j = 0; j < expected.size(); ++j) {
    const FittedValue& v = noisy.values[j];
    EXPECT_LT(std::abs(v.fitted - expected[j].second), 3.0 * v.std_error) << v.key << " " << v.fitted << " +- " << v.std_error;
  }
}

TEST(Identification, TheMotorLagsTimeConstantsUpAndDown) {
  const AirframeParams a = truth();
  const FitResult exact = fit(luukkonen2011(), fly(a, 10.0, {}, 3), {{FitParameter::motor_time_constant}});
  ASSERT_EQ(exact.values.size(), 2u);
  EXPECT_EQ(exact.values[0].key, "motor.time_constant_s");
  EXPECT_EQ(exact.values[1].key, "motor.time_constant_down_s");
  EXPECT_NEAR(exact.values[0].fitted / 0.03, 1.0, 1e-8);
  EXPECT_NEAR(exact.values[1].fitted / 0.045, 1.0, 1e-8);
  EXPECT_EQ(*exact.fitted.motor.time_constant_down_s, exact.values[1].fitted);

  const FitResult noisy = fit(luukkonen2011(), fly(a, 20.0, {0.0, 0.0, 0.0, 0.0, 0.5}, 4), {{FitParameter::motor_time_constant}});
  EXPECT_LT(std::abs(noisy.values[0].fitted - 0.03), 3.0 * noisy.values[0].std_error) << noisy.values[0].fitted;
  EXPECT_LT(std::abs(noisy.values[1].fitted - 0.045), 3.0 * noisy.values[1].std_error) << noisy.values[1].fitted;
  EXPECT_LT(noisy.values[0].std_error / 0.03, 0.05);
}

TEST(Identification, RotorSpeedsFromThrottlesAndVoltagesInvertTheElectricMotorModel) {
  // The Crazyflie's DC machine on a sagging, rippling supply; commands that saturate it
  // (3000 rad/s > what 3.4 V holds), cut it (below idle) and track it. quadsim's ESC
  // applies the voltage of the row before.
  const AirframeParams a = crazyflie2();
  std::vector<LogSample> log;
  RotorVector w = RotorVector::Constant(1700.0);
  double supply_V = 4.0;
  const MotorDecay decay = motor_decay(a.motor, kDt);
  for (int k = 0; k <= 2000; ++k) {
    const double t = k * kDt;
    // From the initial speed: the first row is taken as steady at the first command.
    const double t0 = t - kDt;
    const RotorVector cmd(1700 + 600 * std::sin(9 * t0), k > 1000 ? 3000.0 : 1700.0, 1700 + 400 * std::sin(23 * t0),
                          k > 500 ? 50.0 : 1700.0);
    LogSample s;
    s.t_s = t;
    if (k > 0) {
      const MotorStep step = step_motors(a, w, cmd, kDt, decay, supply_V);
      w = step.w_rad_s;
      s.throttle = step.throttle;
    } else {
      s.throttle = step_motors(a, w, w, kDt, decay, supply_V).throttle;  // steady at the start
    }
    supply_V = 4.0 - 0.3 * t + 0.05 * std::sin(40 * t);
    s.supply_V = supply_V;
    s.w_rad_s = w;
    log.push_back(s);
  }
  std::vector<LogSample> throttles = log;
  for (LogSample& s : throttles) s.w_rad_s.setConstant(std::nan(""));
  ASSERT_TRUE(logs_throttle(throttles));
  EXPECT_FALSE(logs_throttle(log));  // rotor speeds logged: they are used
  const std::vector<LogSample> flown = with_rotor_speeds(a, throttles);
  double worst = 0.0;
  for (std::size_t k = 0; k < log.size(); ++k) worst = std::max(worst, (flown[k].w_rad_s - log[k].w_rad_s).cwiseAbs().maxCoeff());
  EXPECT_LT(worst, 1e-9);
  // Below the idle throttle the ESC cuts: the rotor coasts down by the lag alone.
  EXPECT_EQ(throttles[1500].throttle[3], 0.0);
  const double coasting = 1700.0 * std::exp(-1.0 / a.motor.time_constant_down_s.value_or(a.motor.time_constant_s));
  EXPECT_NEAR(flown[1500].w_rad_s[3], coasting, 1e-9 * 1700.0);
}

TEST(Identification, ThePredictionErrorOfAWrongThrustCoefficientIsTheClosedForm) {
  // A hover of the truth: every row the same state. A model with k (1 + eps) climbs at
  // eps g against the linear drag D_z: z(T) = (eps g m / D)(T - (m / D)(1 - exp(-D T / m))).
  const AirframeParams a = truth();
  std::vector<LogSample> log;
  for (int k = 0; k <= 3000; ++k) {
    LogSample s;
    s.t_s = k * kDt;
    s.state.p_W = {0.0, 0.0, 2.0};
    s.w_rad_s = RotorVector::Constant(hover_rotor_speed_rad_s(a, kG));
    log.push_back(s);
  }
  EXPECT_LT(prediction_error(a, log, 0.0, 1.0, kG).position_max_m, 1e-12);
  const double eps = 0.01;
  AirframeParams wrong = a;
  wrong.thrust_coeff_N_s2 *= 1.0 + eps;
  const PredictionError e = prediction_error(wrong, log, 0.0, 1.0, kG);
  ASSERT_EQ(e.windows.size(), 2u);  // [0, 1] and [1.001, 2.001] s; the rest is shorter than 1 s
  const double m = a.mass_kg, D = a.linear_drag_kg_s.z(), T = 1.0;
  const double z = eps * kG * m / D * (T - m / D * (1.0 - std::exp(-D * T / m)));
  EXPECT_NEAR(e.windows[0].position_m, z, 1e-10 * z);
  EXPECT_NEAR(e.position_rms_m, z, 1e-10 * z);
  EXPECT_LT(e.attitude_max_deg, 1e-9);
}

TEST(Identification, RefusesWhatTheLogCannotTell) {
  AirframeParams a = truth();
  a.rotor_inertia_kg_m2 = 0.0;
  a.inertia_kg_m2 = {5e-3, 5e-3, 9e-3};
  AirframeParams base = a;
  base.drag_torque_coeff_Nm_s2 *= 1.1;
  // Yaw alone excites no roll or pitch.
  const std::vector<LogSample> log = fly(a, 5.0, {}, 5, 0.0);
  try {
    fit(base, log, {{FitParameter::k_torque, FitParameter::inertia}});
    FAIL() << "no error";
  } catch (const FitError& e) {
    EXPECT_STREQ(e.what(), "the log does not excite inertia_kg_m2[0]");
  }
  // With roll and pitch, the coupling (Izz - Iyy) q r tells b from Izz although I_m = 0.
  const FitResult tilted = fit(base, fly(a, 5.0, {}, 5), {{FitParameter::k_torque, FitParameter::inertia}});
  EXPECT_NEAR(tilted.values[0].fitted / a.drag_torque_coeff_Nm_s2, 1.0, 1e-4);
  // A steady climb at full speed: the thrust and the vertical drag are both constant.
  std::vector<LogSample> climb;
  for (int k = 0; k <= 5000; ++k) {
    LogSample s;
    s.t_s = k * kDt;
    s.state.v_W = {1.0, 0.5, 0.3};
    s.state.p_W = s.state.v_W * s.t_s;
    s.w_rad_s = RotorVector::Constant(hover_rotor_speed_rad_s(a, kG));
    climb.push_back(s);
  }
  try {
    fit(base, climb, {{FitParameter::k_thrust, FitParameter::drag}});
    FAIL() << "no error";
  } catch (const FitError& e) {
    EXPECT_STREQ(e.what(),
                 "the log cannot tell thrust_coeff_N_s2 and linear_drag_kg_s[2] apart: only a combination of them "
                 "changes the model; fit fewer of them");
  }
  const std::vector<LogSample> short_log(log.begin(), log.begin() + 300);
  try {
    fit(base, short_log, {kRigidBody});
    FAIL() << "no error";
  } catch (const FitError& e) {
    EXPECT_STREQ(e.what(), "the log has 2 windows of 0.1 s in free flight; fitting 8 values needs 40");
  }
  std::vector<LogSample> no_commands = log;
  for (LogSample& s : no_commands) s.w_cmd_rad_s.setConstant(std::nan(""));
  try {
    fit(base, no_commands, {{FitParameter::motor_time_constant}});
    FAIL() << "no error";
  } catch (const FitError& e) {
    EXPECT_STREQ(e.what(), "motor_time_constant needs the commands the motors followed (w1_cmd .. w4_cmd)");
  }
  FitSettings stopped{kRigidBody};
  int polls = 0;
  stopped.stopped = [&polls] { return ++polls == 3; };  // a signal after two evaluations
  EXPECT_THROW(fit(base, log, stopped), FitStopped);
  EXPECT_EQ(polls, 3);
  try {
    fit(base, log, {{FitParameter::drag, FitParameter::drag}});
    FAIL() << "no error";
  } catch (const FitError& e) {
    EXPECT_STREQ(e.what(), "drag is listed twice");
  }
}

}  // namespace
}  // namespace quadsim::identification
