// Bullet against the analytical RK4 model, open loop, and the comparison API.

#include <gtest/gtest.h>

#include <cmath>

#include "engine_test_util.hpp"
#include "quadsim/engine/compare.hpp"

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

struct Compared {
  BackendComparison result;
  std::vector<DeviationSample> samples;
};

Compared compare_at(const RigidBodyState& s0, double physics_rate_hz) {
  SimConfig c;
  c.physics_rate_hz = physics_rate_hz;
  test::vehicle(c).initial.state = s0;
  test::vehicle(c).initial.rotor_speeds_rad_s.setConstant(test::hover_speed_rad_s(c));
  const RotorSpeedTable input = modest_input(test::hover_speed_rad_s(c));
  const SimModel bullet = make_model(c);
  c.backend = Backend::analytical;
  const SimModel analytical = make_model(c);
  // Compare at the same times at both rates, every millisecond.
  Compared out;
  out.result = compare_backends(
      bullet, analytical, [&] { return std::vector<InputSource>{input}; }, 2.0,
      static_cast<int>(std::lround(physics_rate_hz / 1000.0)),
      [&](const DeviationSample& d) { out.samples.push_back(d); });
  return out;
}

TEST(BulletVsAnalytical, OpenLoopAgreesToFirstOrderInDt) {
  for (const Case& k : initial_states()) {
    SCOPED_TRACE(k.name);
    const BackendComparison coarse = compare_at(k.state, 1000.0).result;
    const BackendComparison fine = compare_at(k.state, 2000.0).result;
    ASSERT_EQ(coarse.bullet_status.reason, StopReason::duration);
    ASSERT_EQ(coarse.analytical_status.reason, StopReason::duration);

    const TrajectoryDeviation& d = coarse.deviation.front();
    EXPECT_LE(d.position_m.max, 5e-3);
    EXPECT_LE(d.attitude_rad.max, 5e-3);
    EXPECT_LE(d.position_m.rms, d.position_m.max);
    const double position_ratio = d.position_m.max / fine.deviation.front().position_m.max;
    const double attitude_ratio = d.attitude_rad.max / fine.deviation.front().attitude_rad.max;
    EXPECT_GE(position_ratio, 1.6);
    EXPECT_LE(position_ratio, 2.4);
    EXPECT_GE(attitude_ratio, 1.6);
    EXPECT_LE(attitude_ratio, 2.4);
    std::printf("[%s] dt=1ms: |dp|max %.3e m, att max %.3e rad, |dv|max %.3e, |dw|max %.3e; ratio p %.3f att %.3f\n",
                k.name, d.position_m.max, d.attitude_rad.max, d.velocity_m_s.max, d.body_rate_rad_s.max, position_ratio,
                attitude_ratio);
  }
}

TEST(BulletVsAnalytical, ComparisonStreamsAlignedSamples) {
  const Compared r = compare_at(initial_states()[1].state, 1000.0);
  ASSERT_EQ(r.samples.size(), 2001u);
  EXPECT_EQ(r.result.deviation.front().samples, r.samples.size());
  EXPECT_DOUBLE_EQ(r.samples.back().t_s, 2.0);
  EXPECT_EQ(r.samples.front().position_m, 0.0) << "same initial state";
  double sum_sq = 0.0;
  for (const DeviationSample& s : r.samples) sum_sq += s.position_m * s.position_m;
  EXPECT_NEAR(r.result.deviation.front().position_m.rms, std::sqrt(sum_sq / static_cast<double>(r.samples.size())),
              1e-15);
}

TEST(BulletVsAnalytical, ModelsOfDifferentRatesAreRejected) {
  SimConfig c;
  const SimModel a = make_model(c);
  c.physics_rate_hz = 2000.0;
  c.backend = Backend::analytical;
  const SimModel b = make_model(c);
  EXPECT_THROW(compare_backends(
                   a, b, [] { return std::vector<InputSource>{test::motors_off()}; }, 0.1, 1),
               std::invalid_argument);
}

}  // namespace
}  // namespace quadsim
