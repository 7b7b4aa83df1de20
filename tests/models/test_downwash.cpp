// The downwash model (models/downwash.hpp): its limits (nothing beside, above or beyond
// range; strongest on the axis; a smooth decay), continuity and finiteness everywhere,
// and the momentum flux it carries, which is the thrust.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "quadsim/fields/config_error.hpp"
#include "quadsim/models/downwash.hpp"

namespace quadsim {
namespace {

const DownwashParams kParams;
// A hovering default airframe at the origin: T = m g.
const WakeSource kHover{Eigen::Vector3d::Zero(), -Eigen::Vector3d::UnitZ(), 0.468 * 9.81, 0.12};

// The wake speed at axial distance s below the source and radial distance r off its axis.
double speed(double s_m, double r_m, const WakeSource& source = kHover) {
  const Eigen::Vector3d p_W = source.p_W_m + s_m * source.axis_W + r_m * Eigen::Vector3d::UnitX();
  return wake_velocity_W(kParams, source, p_W).norm();
}

TEST(Downwash, NothingBesideAboveOrBeyondTheRange) {
  for (double r : {0.0, 0.3, 1.0, 5.0}) {
    EXPECT_EQ(speed(0.0, r), 0.0) << "beside the source, r = " << r;
    EXPECT_EQ(speed(-0.5, r), 0.0) << "above";
    EXPECT_EQ(speed(kParams.range_m, r), 0.0) << "at the range";
    EXPECT_EQ(speed(kParams.range_m + 1.0, r), 0.0) << "beyond it";
  }
  // Outside the jet's edge, r_c(s) = R sqrt(10) + 0.174 s: at s = 2 m, 0.727 m.
  EXPECT_GT(speed(2.0, 0.72), 0.0);
  EXPECT_EQ(speed(2.0, 0.73), 0.0);
  EXPECT_EQ(wake_velocity_W(kParams, {kHover.p_W_m, kHover.axis_W, 0.0, 0.12}, {0, 0, -1}).norm(), 0.0)
      << "no thrust, no wake";
}

TEST(Downwash, StrongestDirectlyBelowAndDownward) {
  for (double s : {0.3, 1.0, 3.0, 8.0}) {
    double previous = speed(s, 0.0);
    for (double r = 0.01; r < 3.0; r += 0.01) {
      const double u = speed(s, r);
      EXPECT_LE(u, previous) << "s = " << s << ", r = " << r;
      previous = u;
    }
  }
  const Eigen::Vector3d u_W = wake_velocity_W(kParams, kHover, {0.05, -0.02, -1.0});
  EXPECT_LT(u_W.z(), 0.0);
  EXPECT_EQ(u_W.x(), 0.0);
  EXPECT_EQ(u_W.y(), 0.0) << "along the source's -z_B";
}

TEST(Downwash, FormsOverOneRotorRadiusThenDecaysSmoothly) {
  // Below the source on its axis: rising to a peak inside the first rotor radii, then
  // strictly decreasing to zero at the range, with no step anywhere (the largest change
  // over 1 mm is bounded, as for a Lipschitz function).
  double previous = speed(0.0, 0.0), peak_s = 0.0, peak = 0.0, largest_step = 0.0;
  for (double s = 0.001; s < kParams.range_m + 0.5; s += 0.001) {
    const double u = speed(s, 0.0);
    ASSERT_TRUE(std::isfinite(u));
    largest_step = std::max(largest_step, std::abs(u - previous));
    if (u > peak) peak = u, peak_s = s;
    if (s > 2.0 * kHover.rotor_radius_m) {
      EXPECT_LE(u, previous) << "s = " << s;
    }
    previous = u;
  }
  EXPECT_LT(peak_s, 2.0 * kHover.rotor_radius_m);
  EXPECT_LT(largest_step, 0.1) << "m/s over 1 mm";
  // Its peak is the fully developed wake of momentum theory, 2 v_h with
  // v_h = sqrt(T / (2 rho A)) over the four discs, A = 4 pi R^2 (less the spreading so far).
  const double A_m2 = 4.0 * std::numbers::pi * 0.12 * 0.12;
  const double two_v_h = 2.0 * std::sqrt(kHover.thrust_N / (2.0 * kParams.air_density_kg_m3 * A_m2));
  EXPECT_NEAR(peak, two_v_h, 0.1 * two_v_h);
  EXPECT_LT(peak, two_v_h);
}

TEST(Downwash, TheWakeCarriesTheThrustAsMomentumFlux) {
  // rho * integral of u^2 over a plane across the wake is T (times the taper^2, 1 - 2e-4
  // here): momentum theory's statement that the wake carries the rotors' thrust.
  const double s = 1.0;
  const double rc = std::sqrt(10.0) * 0.12 + kParams.spreading_rate * s;
  double flux = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double r = (i + 0.5) * rc / n;
    const double u = speed(s, r);
    flux += kParams.air_density_kg_m3 * u * u * 2.0 * std::numbers::pi * r * (rc / n);
  }
  const double x4 = std::pow(s / kParams.range_m, 4), taper = (1.0 - x4) * (1.0 - x4);
  EXPECT_NEAR(flux, kHover.thrust_N * taper * taper, 1e-6 * kHover.thrust_N);
}

TEST(Downwash, FollowsATiltedSourcesAxis) {
  const Eigen::Vector3d axis_W = Eigen::Vector3d(0.3, 0.0, -1.0).normalized();
  const WakeSource tilted{Eigen::Vector3d(1, 2, 3), axis_W, kHover.thrust_N, 0.12};
  const Eigen::Vector3d u_W = wake_velocity_W(kParams, tilted, tilted.p_W_m + 2.0 * axis_W);
  EXPECT_NEAR(u_W.norm(), speed(2.0, 0.0), 1e-12) << "the same wake, turned";
  EXPECT_NEAR(u_W.normalized().dot(axis_W), 1.0, 1e-12);
  EXPECT_EQ(speed(2.0, 0.0, tilted), speed(2.0, 0.0));
}

TEST(Downwash, RejectsNonPhysicalParameters) {
  DownwashParams p;
  p.range_m = 0.0;
  try {
    validate(p);
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "range_m must be > 0 (got 0)");
  }
}

}  // namespace
}  // namespace quadsim
