// Bullet against the analytical RK4 model, open loop, and the comparison API.

#include <gtest/gtest.h>

#include <cmath>

#include "engine/compare.hpp"
#include "engine_test_util.hpp"

namespace quadsim {
namespace {

// Modest open-loop inputs: a few rad/s of differential speed around hover, changing
// every half second, so that roll, pitch, yaw and altitude all move.
RotorSpeedTable modest_input(double hover_rad_s) {
  const auto row = [&](double t, double d1, double d2, double d3, double d4) {
    return RotorSpeedRow{t, RotorVector(d1, d2, d3, d4) + RotorVector::Constant(hover_rad_s)};
  };
  return RotorSpeedTable({row(0.0, 0.6, -0.4, 0.2, -0.3), row(0.5, -0.5, 0.3, 0.4, 0.2), row(1.0, 0.8, 0.8, -0.6, -0.2),
                          row(1.5, -0.3, -0.7, 0.5, 0.9), row(2.0, 2.0, 2.0, 2.0, 2.0)});
}

struct Case {
  const char* name;
  RigidBodyState state;
};

std::vector<Case> initial_states() {
  RigidBodyState at_rest;
  at_rest.p_W = {0.0, 0.0, 10.0};
  RigidBodyState moving = at_rest;
  moving.v_W = {1.5, -0.8, 0.5};
  RigidBodyState spinning = at_rest;
  spinning.w_B = {0.4, -0.3, 0.8};
  RigidBodyState arbitrary;
  arbitrary.p_W = {-3.0, 2.0, 15.0};
  arbitrary.v_W = {-0.7, 1.1, -0.4};
  arbitrary.q_WB = quaternion_from_euler({0.2, -0.15, 1.3});
  arbitrary.w_B = {-0.3, 0.5, -0.6};
  return {{"at_rest", at_rest}, {"moving", moving}, {"spinning", spinning}, {"arbitrary", arbitrary}};
}

BackendComparison compare_at(const RigidBodyState& s0, double physics_rate_hz) {
  SimConfig c;
  c.physics_rate_hz = physics_rate_hz;
  c.initial.state = s0;
  c.initial.w_rad_s.setConstant(test::hover_speed_rad_s(c));
  // Log at the same times at both rates, every millisecond.
  c.log_decimation = static_cast<int>(std::lround(physics_rate_hz / 1000.0));
  const RotorSpeedTable input = modest_input(test::hover_speed_rad_s(c));
  return compare_backends(
      c, [&] { return InputSource(input); }, 2.0);
}

TEST(BulletVsAnalytical, OpenLoopAgreesToFirstOrderInDt) {
  for (const Case& k : initial_states()) {
    SCOPED_TRACE(k.name);
    const BackendComparison coarse = compare_at(k.state, 1000.0);
    const BackendComparison fine = compare_at(k.state, 2000.0);
    ASSERT_EQ(coarse.bullet_status.reason, StopReason::duration);
    ASSERT_EQ(coarse.analytical_status.reason, StopReason::duration);
    for (const LogRow& row : coarse.bullet_log) ASSERT_FALSE(row.in_contact);

    const TrajectoryDeviation& d = coarse.deviation;
    EXPECT_LE(d.position_m.max, 5e-3);
    EXPECT_LE(d.attitude_rad.max, 5e-3);
    EXPECT_LE(d.position_m.rms, d.position_m.max);
    const double position_ratio = d.position_m.max / fine.deviation.position_m.max;
    const double attitude_ratio = d.attitude_rad.max / fine.deviation.attitude_rad.max;
    EXPECT_GE(position_ratio, 1.6);
    EXPECT_LE(position_ratio, 2.4);
    EXPECT_GE(attitude_ratio, 1.6);
    EXPECT_LE(attitude_ratio, 2.4);
    std::printf("[%s] dt=1ms: |dp|max %.3e m, att max %.3e rad, |dv|max %.3e, |dw|max %.3e; ratio p %.3f att %.3f\n",
                k.name, d.position_m.max, d.attitude_rad.max, d.velocity_m_s.max, d.body_rate_rad_s.max, position_ratio,
                attitude_ratio);
  }
}

TEST(BulletVsAnalytical, ComparisonReturnsAlignedSeries) {
  const BackendComparison r = compare_at(initial_states()[1].state, 1000.0);
  const DeviationSeries& s = r.deviation.series;
  ASSERT_EQ(s.t_s.size(), 2001u);
  EXPECT_EQ(s.position_m.size(), s.t_s.size());
  EXPECT_EQ(s.attitude_rad.size(), s.t_s.size());
  EXPECT_DOUBLE_EQ(s.t_s.back(), 2.0);
  EXPECT_EQ(s.position_m.front(), 0.0) << "same initial state";
  double sum_sq = 0.0;
  for (double x : s.position_m) sum_sq += x * x;
  EXPECT_NEAR(r.deviation.position_m.rms, std::sqrt(sum_sq / static_cast<double>(s.t_s.size())), 1e-15);
}

TEST(BulletVsAnalytical, CompareLogsRejectsMisalignedTimes) {
  std::vector<LogRow> a(2), b(2);
  a[1].t_s = 0.001;
  b[1].t_s = 0.002;
  EXPECT_THROW(compare_logs(a, b), std::invalid_argument);
}

}  // namespace
}  // namespace quadsim
