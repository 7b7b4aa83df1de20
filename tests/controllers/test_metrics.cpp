// Metrics on synthetic signals with closed forms: first-order rise and settling,
// second-order overshoot, RMS of a sine, steady-state error of an offset, control effort.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "quadsim/controllers/metrics.hpp"

namespace quadsim {
namespace {

constexpr double kDt = 1e-4;

struct Series {
  std::vector<double> t, r, y;
};

// Unit step at t_step of height h, response f(t - t_step) (f(0) = 0).
template <class F>
Series step_response(double t_step, double h, double t_end, F&& f) {
  Series s;
  for (long i = 0; i <= std::lround(t_end / kDt); ++i) {
    const double t = i * kDt;
    s.t.push_back(t);
    s.r.push_back(t < t_step ? 0.0 : h);
    s.y.push_back(t < t_step ? 0.0 : h * f(t - t_step));
  }
  return s;
}

TEST(Metrics, FirstOrderRiseAndSettling) {
  const double tau = 0.5;
  const Series s = step_response(1.0, 5.0, 10.0, [&](double t) { return 1.0 - std::exp(-t / tau); });
  const StepMetrics m = step_metrics(s.t, s.r, s.y);
  EXPECT_NEAR(m.t_step_s, 1.0, kDt);
  EXPECT_NEAR(m.rise_time_s, tau * std::log(9.0), 2 * kDt);       // t90 - t10
  EXPECT_NEAR(m.settling_time_s, tau * std::log(50.0), 2 * kDt);  // e^{-t/tau} = 0.02
  EXPECT_EQ(m.overshoot_percent, 0.0);
  EXPECT_LT(m.steady_state_error, 5.0 * std::exp(-8.0 / tau) * 1.01);
}

TEST(Metrics, SecondOrderOvershoot) {
  const double zeta = 0.3, wn = 4.0, wd = wn * std::sqrt(1.0 - zeta * zeta);
  const Series s = step_response(0.5, 2.0, 10.0, [&](double t) {
    return 1.0 - std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta / std::sqrt(1.0 - zeta * zeta) * std::sin(wd * t));
  });
  const StepMetrics m = step_metrics(s.t, s.r, s.y);
  EXPECT_NEAR(m.overshoot_percent, 100.0 * std::exp(-zeta * std::numbers::pi / std::sqrt(1.0 - zeta * zeta)), 1e-4);
  // Settling lies between the envelope bound's roots: ln(0.02 sqrt(1 - zeta^2)) ... ln(0.02).
  EXPECT_LE(m.settling_time_s, -std::log(0.02 * std::sqrt(1.0 - zeta * zeta)) / (zeta * wn));
}

TEST(Metrics, NeverSettlingIsInfinite) {
  const Series s = step_response(1.0, 1.0, 5.0, [](double t) { return 0.5 * t / 4.0; });
  const StepMetrics m = step_metrics(s.t, s.r, s.y);
  EXPECT_EQ(m.rise_time_s, std::numeric_limits<double>::infinity());
  EXPECT_EQ(m.settling_time_s, std::numeric_limits<double>::infinity());
}

TEST(Metrics, SteadyStateErrorIsMeanOverTheLastSecond) {
  Series s;
  for (int i = 0; i <= 300; ++i) {
    const double t = 0.01 * i;
    s.t.push_back(t);
    s.r.push_back(1.0);
    s.y.push_back(t < 2.0 ? 0.0 : 0.97);
  }
  EXPECT_NEAR(steady_state_error(s.t, s.r, s.y), 0.03, 1e-12);
}

TEST(Metrics, TrackingRmsOfASineError) {
  Series s;
  for (int i = 0; i <= 120000; ++i) {
    const double t = i * kDt;
    s.t.push_back(t);
    s.r.push_back(std::sin(t));
    s.y.push_back(std::sin(t) - 0.2 * std::sin(std::numbers::pi * t));  // error 0.2 sin(pi t)
  }
  const TrackingMetrics m = tracking_metrics(s.t, s.r, s.y, 2.0, 10.0);  // four whole periods
  EXPECT_NEAR(m.rms_error, 0.2 / std::sqrt(2.0), 1e-6);
  EXPECT_NEAR(m.max_error, 0.2, 1e-6);
}

TEST(Metrics, ControlEffortIsRmsDeviationFromHover) {
  std::vector<double> t;
  std::vector<ControlInput> U;
  const double hover = 4.59;
  for (int i = 0; i <= 40000; ++i) {
    const double ti = i * kDt;
    t.push_back(ti);
    U.emplace_back(hover + 0.5 * std::sin(2.0 * std::numbers::pi * ti), 0.03, -0.04, 0.0);
  }
  const ControlEffort e = control_effort(t, U, hover, 0.0, 4.0);
  EXPECT_NEAR(e.thrust_rms_N, 0.5 / std::sqrt(2.0), 1e-6);
  EXPECT_NEAR(e.torque_rms_Nm, 0.05, 1e-12);
}

}  // namespace
}  // namespace quadsim
