// What a run measures as it goes: the streaming metrics against their definitions written
// out over whole series, the thinned trace, and the expectations judged during a run.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "quadsim/controllers/metrics.hpp"
#include "quadsim/scenario/run/monitors.hpp"
#include "quadsim/scenario/run/run.hpp"
#include "quadsim/scenario/run/thinned.hpp"

namespace quadsim {
namespace {


struct Series {
  std::vector<double> t, r, y;
};

// A step of height h at t_step, answered by f(t - t_step), with seeded noise on top.
template <class F>
Series step_series(double t_step, double h, double t_end, double dt, double noise, F&& f) {
  Series s;
  std::uint64_t state = 12345;
  for (long i = 0; i <= std::lround(t_end / dt); ++i) {
    const double t = static_cast<double>(i) * dt;
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    const double u = static_cast<double>(state >> 11) / 9007199254740992.0 - 0.5;
    s.t.push_back(t);
    s.r.push_back(t < t_step ? 0.0 : h);
    s.y.push_back((t < t_step ? 0.0 : h * f(t - t_step)) + noise * u);
  }
  return s;
}

// The step metrics' definitions (docs/controllers.md) over a whole series, written out
// independently of the streaming accumulator.
StepMetrics step_by_definition(const Series& s, double band) {
  const std::vector<double>& t = s.t;
  const std::vector<double>& y = s.y;
  const double r0 = s.r.front(), r1 = s.r.back(), span = r1 - r0;
  const std::size_t k =
      static_cast<std::size_t>(std::find_if(s.r.begin(), s.r.end(), [&](double v) { return v != r0; }) - s.r.begin());
  const auto crossing = [&](double fraction) {
    const double level = r0 + fraction * span, sign = span >= 0 ? 1.0 : -1.0;
    for (std::size_t i = std::max<std::size_t>(k, 1); i < t.size(); ++i) {
      if (sign * (y[i] - level) < 0.0) continue;
      if (sign * (y[i - 1] - level) >= 0.0) return t[i];
      return t[i - 1] + (t[i] - t[i - 1]) * (level - y[i - 1]) / (y[i] - y[i - 1]);
    }
    return kInf;
  };
  StepMetrics m{};
  m.t_step_s = t[k];
  m.rise_time_s = crossing(0.9) - crossing(0.1);
  if (std::isnan(m.rise_time_s)) m.rise_time_s = kInf;
  double peak = 0.0;
  std::size_t last_outside = 0;
  bool outside = false;
  for (std::size_t i = k; i < t.size(); ++i) {
    const double e = (y[i] - r1) / span;
    peak = std::max(peak, e);
    if (std::abs(e) > band) last_outside = i, outside = true;
  }
  m.overshoot_percent = 100.0 * peak;
  m.settling_time_s = !outside ? 0.0 : last_outside + 1 == t.size() ? kInf : t[last_outside + 1] - m.t_step_s;
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] >= t.back() - 1.0) sum += std::abs(s.r[i] - y[i]), ++n;
  }
  m.steady_state_error = sum / static_cast<double>(n);
  return m;
}

void expect_same_bits(const StepMetrics& a, const StepMetrics& b) {
  EXPECT_EQ(a.t_step_s, b.t_step_s);
  EXPECT_EQ(a.rise_time_s, b.rise_time_s);
  EXPECT_EQ(a.settling_time_s, b.settling_time_s);
  EXPECT_EQ(a.overshoot_percent, b.overshoot_percent);
  EXPECT_EQ(a.steady_state_error, b.steady_state_error);
}

TEST(StreamingMetrics, StepMetricsAreTheDefinitionsBitForBit) {
  const double zeta = 0.3, wn = 4.0, wd = wn * std::sqrt(1.0 - zeta * zeta);
  const auto second_order = [&](double t) {
    return 1.0 - std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta / std::sqrt(1.0 - zeta * zeta) * std::sin(wd * t));
  };
  const auto first_order = [](double t) { return 1.0 - std::exp(-t / 0.5); };
  const auto never = [](double t) { return t / 20.0; };
  for (const Series& s :
       {step_series(0.5, 2.0, 10.0, 1e-3, 0.0, second_order), step_series(1.0, -3.0, 8.0, 2e-3, 0.02, first_order),
        step_series(1.0, 1.0, 5.0, 1e-3, 0.0, never)}) {
    StepAccumulator online(s.r.back(), 0.02);
    for (std::size_t i = 0; i < s.t.size(); ++i) online.add(s.t[i], s.r[i], s.y[i]);
    expect_same_bits(online.result(), step_by_definition(s, 0.02));
    expect_same_bits(step_metrics(s.t, s.r, s.y), step_by_definition(s, 0.02));
  }
}

TEST(StreamingMetrics, AStepNeverReachedIsAnError) {
  StepAccumulator a(5.0);
  for (int i = 0; i < 10; ++i) a.add(0.1 * i, 0.0, 0.0);
  EXPECT_THROW(a.result(), std::invalid_argument);
  EXPECT_FALSE(a.step_time_s());
}

TEST(Thinned, StaysBoundedAndSpansTheWholeStreamEvenly) {
  Thinned<int> t(10, 64);
  for (int i = 0; i < 1000000; ++i) t.add(i);
  const auto items = t.items();
  EXPECT_LE(items.size(), 64u);
  EXPECT_GE(items.size(), 32u);
  EXPECT_EQ(items.front(), 0);
  const int stride = items[1] - items[0];
  for (std::size_t i = 1; i < items.size(); ++i) EXPECT_EQ(items[i] - items[i - 1], stride);
  EXPECT_GT(items.back(), 1000000 - stride) << "the last kept item is within a stride of the end";
  EXPECT_EQ(stride % 10, 0);
}

TEST(Thinned, KeepsEveryNthWhileItFits) {
  Thinned<int> t(10, 64);
  for (int i = 0; i < 300; ++i) t.add(i);
  ASSERT_EQ(t.items().size(), 30u);
  EXPECT_EQ(t.items()[29], 290);
}

TEST(Expectations, AreJudgedDuringTheRun) {
  const Scenario s = load_scenario(asset_path("scenarios/collision/gap.yaml"));
  const RunReport r = run_scenario(s, {});
  ASSERT_EQ(r.expectations.size(), 3u);
  for (const ExpectationResult& e : r.expectations) EXPECT_TRUE(e.passed) << e.label << ": " << e.detail;
  EXPECT_EQ(r.expectations[0].label, "no_collision");
  // min_clearance: the walls' inner faces are 0.65 m either side of the flight line, so
  // both are closest at once; the first one listed is named.
  EXPECT_NE(r.expectations[1].detail.find("to wall_left"), std::string::npos) << r.expectations[1].detail;
  EXPECT_NEAR(r.expectations[1].measured, 0.65 - r.vehicles[0].radius_m, 0.01);
}

}  // namespace
}  // namespace quadsim
