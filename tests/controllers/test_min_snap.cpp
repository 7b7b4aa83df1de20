// Minimum-snap trajectories (controllers/min_snap.hpp): the closed form of one segment
// between rest states, the waypoints met exactly, continuity to the sixth derivative at
// the knots, and the reference that feeds their velocity and acceleration forward.

#include <gtest/gtest.h>

#include <cmath>

#include "quadsim/controllers/min_snap.hpp"
#include "quadsim/controllers/reference.hpp"

namespace quadsim {
namespace {

TEST(MinSnap, OneSegmentBetweenRestStatesIsTheClosedForm) {
  // Rest to rest in T: x(s) = x0 + d (35 s^4 - 84 s^5 + 70 s^6 - 20 s^7), s = t / T, the
  // degree-7 polynomial with velocity, acceleration and jerk zero at both ends.
  const Eigen::Vector3d a(1.0, -2.0, 3.0), b(4.0, 2.0, 3.5);
  constexpr double T = 2.5, t0 = 1.0;
  const MinSnapTrajectory m({a, b}, {T}, t0);
  for (double s = 0.0; s <= 1.0; s += 0.05) {
    const double f = 35 * std::pow(s, 4) - 84 * std::pow(s, 5) + 70 * std::pow(s, 6) - 20 * std::pow(s, 7);
    const double df = (140 * std::pow(s, 3) - 420 * std::pow(s, 4) + 420 * std::pow(s, 5) - 140 * std::pow(s, 6)) / T;
    EXPECT_NEAR((m.derivative(t0 + s * T, 0) - (a + f * (b - a))).norm(), 0.0, 1e-12) << s;
    EXPECT_NEAR((m.derivative(t0 + s * T, 1) - df * (b - a)).norm(), 0.0, 1e-11) << s;
  }
  EXPECT_EQ(m.derivative(0.0, 0), a) << "held at the first point before the start";
  EXPECT_EQ(m.derivative(10.0, 1), Eigen::Vector3d::Zero()) << "at rest after the end";
}

TEST(MinSnap, MeetsEveryPointAndIsContinuousToTheSixthDerivative) {
  const std::vector<Eigen::Vector3d> points{{0, 0, 1}, {2, 1, 1.5}, {3, -1, 2}, {1, -2, 1}, {0, 0, 1}};
  const std::vector<double> T = segment_times_s(points, 1.5, 0.5);
  const MinSnapTrajectory m(points, T, 2.0);
  ASSERT_EQ(m.segments(), 4u);
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_NEAR((m.derivative(m.knots_s()[i], 0) - points[i]).norm(), 0.0, 1e-12) << "point " << i;
  }
  for (std::size_t i = 0; i + 1 < m.segments(); ++i) {
    for (int k = 1; k <= 6; ++k) {
      const Eigen::Vector3d left = m.segment_derivative(i, 1.0, k), right = m.segment_derivative(i + 1, 0.0, k);
      EXPECT_NEAR((left - right).norm(), 0.0, 1e-9 * (1.0 + right.norm())) << "knot " << i + 1 << ", derivative " << k;
    }
  }
  // The snap's seventh derivative jumps at the knots (the optimum is not one polynomial).
  EXPECT_GT((m.segment_derivative(0, 1.0, 7) - m.segment_derivative(1, 0.0, 7)).norm(), 1e-3);
  for (int k = 1; k <= 3; ++k) {
    EXPECT_NEAR(m.segment_derivative(0, 0.0, k).norm(), 0.0, 1e-9) << "at rest at the start, derivative " << k;
    EXPECT_NEAR(m.segment_derivative(3, 1.0, k).norm(), 0.0, 1e-9) << "at rest at the end, derivative " << k;
  }
}

TEST(MinSnap, TimesAreTheStraightDistanceAtTheSpeedWithAFloor) {
  const std::vector<double> T = segment_times_s({{0, 0, 0}, {3, 4, 0}, {3, 4, 0.1}}, 2.0, 0.5);
  EXPECT_EQ(T, (std::vector<double>{2.5, 0.5}));
  EXPECT_THROW(MinSnapTrajectory({{0, 0, 0}}, {}, 0.0), std::invalid_argument);
  EXPECT_THROW(MinSnapTrajectory({{0, 0, 0}, {1, 0, 0}}, {0.0}, 0.0), std::invalid_argument);
}

TEST(MinSnap, TheReferenceFeedsItsVelocityAndAccelerationForward) {
  MinSnapReference spec;
  spec.points = {{Eigen::Vector3d(0, 0, 1)}, {Eigen::Vector3d(2, 0, 1)}, {Eigen::Vector3d(2, 2, 2)}};
  spec.speed_m_s = 1.0;
  spec.t_start_s = 1.0;
  spec.psi_rad = 0.3;
  const auto follow = reference_function(spec);
  const double t = 2.2, h = 1e-5;
  const Reference r = follow(t);
  EXPECT_EQ(r.p_W, reference_at(spec, t).p_W) << "computed once or per call, the same numbers";
  EXPECT_NEAR((r.v_W - (follow(t + h).p_W - follow(t - h).p_W) / (2 * h)).norm(), 0.0, 1e-6);
  EXPECT_NEAR((r.a_W - (follow(t + h).v_W - follow(t - h).v_W) / (2 * h)).norm(), 0.0, 1e-5);
  EXPECT_DOUBLE_EQ(r.psi_rad, 0.3);
  try {
    validate(ReferenceSpec(MinSnapReference{{{Eigen::Vector3d::Zero()}}, 1.0, 0.5, 0.0, 0.0}));
    FAIL() << "one point";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("must list at least two points"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace quadsim
