// A session stepped tick by tick is `quadsim run`: its rows are the run's telemetry rows
// bit for bit, with noise and with contacts; a reset with a seed replays the episode;
// and open-loop commands reach the motors with their lag.

#include <gtest/gtest.h>

#include <cstring>

#include "quadsim/scenario/run/run.hpp"
#include "quadsim/scenario/run/session.hpp"
#include "quadsim/world/assets.hpp"

namespace quadsim {
namespace {

// Rows compared bit for bit: a value not commanded is NaN (the t = 0 row's commanded
// attitude), equal to itself only so.
bool same_bits(const std::vector<TelemetryValues>& a, const std::vector<TelemetryValues>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(TelemetryValues)) == 0);
}

std::vector<TelemetryValues> run_rows(const Scenario& s) {
  RowBuffer buffer;
  RunRequest request;
  request.row_sinks = {&buffer};
  run_scenario(s, request);
  std::vector<TelemetryValues> rows;
  for (const LogRow& row : buffer.rows(0)) rows.push_back(telemetry_values(row));
  return rows;
}

class SessionVsRun : public ::testing::TestWithParam<const char*> {};

TEST_P(SessionVsRun, SteppingToTheDurationLogsTheRunsRowsBitForBit) {
  const Scenario s = load_scenario(asset_path(std::string("scenarios/") + GetParam()));
  Session session(s);
  for (std::int64_t k = 0; k < ticks_in(*s.model, s.duration_s); ++k) {
    session.step();
  }
  const std::vector<TelemetryValues> expected = run_rows(s);
  ASSERT_EQ(session.rows().size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    ASSERT_TRUE(same_bits({session.rows()[i]}, {expected[i]})) << "row " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Scenarios, SessionVsRun, ::testing::Values("hover_noisy.yaml", "collision/pole.yaml"));

TEST(Session, ResetWithASeedReplaysTheEpisodeAndRunEqualsStepping) {
  Session session(load_scenario(asset_path("scenarios/hover_noisy.yaml")));
  session.reset(5);
  session.run(0.5);
  const std::vector<TelemetryValues> first = session.rows();
  session.reset(5);
  for (int k = 0; k < 500; ++k) session.step();
  EXPECT_TRUE(same_bits(session.rows(), first));
  session.reset(6);
  session.run(0.5);
  EXPECT_FALSE(same_bits(session.rows(), first));  // other noise
  EXPECT_EQ(session.rows().front()[0], 0.0);
}

TEST(Session, OpenLoopRotorSpeedsReachTheMotorsWithTheirLag) {
  Session session(parse_scenario("initial: {p_W_m: [0, 0, 5]}\n", "drop.yaml"));
  const double w0 = session.data().w_rad_s[0][0];
  const double tau_s = session.model().config.vehicles[0].airframe.motor.time_constant_s;
  const int n = 20;
  for (int k = 0; k < n; ++k) session.step_rotor_speeds(0, RotorVector::Zero());
  // First-order lag toward 0: w0 exp(-t / tau), exactly sampled by the motor's update.
  const double t_s = n * session.model().dt_s;
  EXPECT_NEAR(session.data().w_rad_s[0][0], w0 * std::exp(-t_s / tau_s), 1e-6 * w0);
  EXPECT_EQ(session.data().w_cmd_rad_s[0], RotorVector::Zero());
}

}  // namespace
}  // namespace quadsim
