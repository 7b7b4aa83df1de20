// Reference generators give their closed-form values, from structs and from YAML.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "quadsim/controllers/reference.hpp"
#include "quadsim/scenario/config/config_files.hpp"

namespace quadsim {
namespace {

TEST(Signals, ClosedForms) {
  EXPECT_EQ(evaluate(ScalarSignal{2.5}, 7.0), 2.5);
  const StepSignal step{1.0, 0.0, 5.0};
  EXPECT_EQ(evaluate(step, 0.999), 0.0);
  EXPECT_EQ(evaluate(step, 1.0), 5.0);
  const SineSignal sine{2.0, 3.0, 0.5, 1.0};
  EXPECT_DOUBLE_EQ(evaluate(sine, 0.7), 1.0 + 2.0 * std::sin(3.0 * 0.7 + 0.5));
  const RampSignal ramp{1.0, 3.0, -1.0, 3.0};
  EXPECT_EQ(evaluate(ramp, 0.0), -1.0);
  EXPECT_DOUBLE_EQ(evaluate(ramp, 2.5), 2.0);
  EXPECT_EQ(evaluate(ramp, 9.0), 3.0);
}

TEST(References, AxisReferenceCombinesSignals) {
  AxisReference a;
  a.z = StepSignal{1.0, 0.0, 5.0};
  a.psi = SineSignal{1.0, 1.0, 0.0, 0.0};
  const Reference r = reference_at(a, 2.0);
  EXPECT_EQ(r.p_W, Eigen::Vector3d(0.0, 0.0, 5.0));
  EXPECT_DOUBLE_EQ(r.psi_rad, std::sin(2.0));
  EXPECT_DOUBLE_EQ(r.eta_d.z(), std::sin(2.0));
  EXPECT_FALSE(r.attitude_direct);
}

TEST(References, AxisSignalsFeedTheirDerivativesForward) {
  // The sine's derivatives against central differences of its values (h^2 accurate), the
  // ramp's slope between its corners, nothing for a step.
  AxisReference a;
  a.x = SineSignal{2.0, 3.0, 0.5, 1.0};
  a.y = RampSignal{1.0, 3.0, -1.0, 3.0};
  a.z = StepSignal{1.0, 0.0, 5.0};
  const double t = 2.0, h = 1e-4;
  const Reference r = reference_at(a, t);
  const double x0 = reference_at(a, t - h).p_W.x(), x1 = reference_at(a, t + h).p_W.x();
  EXPECT_NEAR(r.v_W.x(), (x1 - x0) / (2.0 * h), 1e-7);
  EXPECT_NEAR(r.a_W.x(), (x1 - 2.0 * r.p_W.x() + x0) / (h * h), 1e-5);
  EXPECT_DOUBLE_EQ(r.v_W.x(), 2.0 * 3.0 * std::cos(3.0 * t + 0.5));
  EXPECT_EQ(r.v_W.y(), 2.0);  // 4 over 2 s
  EXPECT_EQ(r.a_W.y(), 0.0);
  EXPECT_EQ(reference_at(a, 3.5).v_W.y(), 0.0);
  EXPECT_EQ(r.v_W.z(), 0.0);
}

TEST(References, WaypointsDwellThenTravel) {
  WaypointReference w;
  w.waypoints = {{{0, 0, 1}, 0.0, 2.0}, {{3, 4, 1}, 1.0, 1.0}, {{3, 4, 5}, 0.0, 0.0}};
  w.travel_speed_m_s = 1.0;  // 5 m in 5 s, then 4 m in 4 s
  w.t_start_s = 1.0;
  EXPECT_EQ(reference_at(w, 2.9).p_W, Eigen::Vector3d(0, 0, 1));
  const Reference mid = reference_at(w, 3.0 + 2.5);
  EXPECT_TRUE(mid.p_W.isApprox(Eigen::Vector3d(1.5, 2.0, 1.0)));
  EXPECT_DOUBLE_EQ(mid.psi_rad, 0.5);
  EXPECT_EQ(reference_at(w, 8.5).p_W, Eigen::Vector3d(3, 4, 1));              // dwelling at the second
  EXPECT_TRUE(reference_at(w, 11.0).p_W.isApprox(Eigen::Vector3d(3, 4, 3)));  // halfway up, leaving at 9 s
  EXPECT_EQ(reference_at(w, 100.0).p_W, Eigen::Vector3d(3, 4, 5));
  w.travel_speed_m_s = 0.0;  // jumps
  EXPECT_EQ(reference_at(w, 3.0).p_W, Eigen::Vector3d(3, 4, 1));
}

TEST(References, HelixAndCircle) {
  HelixReference h{{1, 2, 3}, 2.0, 0.5, 0.0, 0.0, 1.0, 0.0};  // a circle: no climb
  EXPECT_EQ(reference_at(h, 0.0).p_W, Eigen::Vector3d(3, 2, 3));  // held at the start point
  const double a = 0.5 * 3.0;
  EXPECT_TRUE(reference_at(h, 4.0).p_W.isApprox(Eigen::Vector3d(1 + 2 * std::cos(a), 2 + 2 * std::sin(a), 3)));
  h.climb_rate_m_s = 0.2;
  EXPECT_DOUBLE_EQ(reference_at(h, 4.0).p_W.z(), 3.0 + 0.6);
}

TEST(References, FigureEightIsAGeronoLemniscate) {
  FigureEightReference f;
  f.center_W_m = {0, 0, 2};
  f.half_width_m = 3.0;
  f.angular_rate_rad_s = 0.5;
  const double t = 2.0, wt = 1.0;
  const Eigen::Vector3d p = reference_at(f, t).p_W;
  EXPECT_DOUBLE_EQ(p.x(), 3.0 * std::sin(wt));
  EXPECT_DOUBLE_EQ(p.y(), 1.5 * std::sin(2.0 * wt));
  // Gerono: y^2 = (x^2 / a^2)(a^2 - x^2) / ... in this parametrisation 4 y^2 a^2 = 4 x^2 (a^2 - x^2)
  EXPECT_NEAR(p.y() * p.y() * 9.0, p.x() * p.x() * (9.0 - p.x() * p.x()), 1e-12);
}

// Each derivative the reference carries (velocity, acceleration, jerk, snap; the yaw's
// rate and acceleration) is the central difference of the one below it.
void expect_derivatives_chain(const ReferenceSpec& spec, const char* name) {
  const std::array<Eigen::Vector3d Reference::*, 5> chain{&Reference::p_W, &Reference::v_W, &Reference::a_W,
                                                          &Reference::j_W, &Reference::s_W};
  constexpr double h = 1e-5;
  double largest_snap = 0.0;
  for (double t = 1.3; t < 9.0; t += 0.71) {
    const Reference r = reference_at(spec, t), ahead = reference_at(spec, t + h), behind = reference_at(spec, t - h);
    for (std::size_t n = 1; n < chain.size(); ++n) {
      const Eigen::Vector3d differenced = (ahead.*chain[n - 1] - behind.*chain[n - 1]) / (2.0 * h);
      EXPECT_NEAR((r.*chain[n] - differenced).norm(), 0.0, 1e-6 * (1.0 + (r.*chain[n]).norm())) << name << " order " << n
                                                                                                   << " t " << t;
    }
    EXPECT_NEAR(r.psi_rate_rad_s, (ahead.psi_rad - behind.psi_rad) / (2.0 * h), 1e-7) << name;
    EXPECT_NEAR(r.psi_accel_rad_s2, (ahead.psi_rate_rad_s - behind.psi_rate_rad_s) / (2.0 * h), 1e-6) << name;
    largest_snap = std::max(largest_snap, r.s_W.norm());
  }
  EXPECT_GT(largest_snap, 0.01) << name << ": a reference that moves";
}

TEST(References, SmoothReferencesCarryTheirDerivativesToTheSnap) {
  AxisReference axes;
  axes.x = SineSignal{2.0, 0.9, 0.3, 1.0};
  axes.y = RampSignal{0.0, 20.0, 0.0, 4.0};
  axes.z = SineSignal{0.5, 1.7, 0.0, 2.0};
  axes.psi = SineSignal{0.6, 0.8, 0.1, 0.0};
  expect_derivatives_chain(axes, "axes");
  expect_derivatives_chain(HelixReference{{1, 2, 3}, 2.0, 0.7, 0.4, 0.3, 1.0, 0.2}, "helix");
  expect_derivatives_chain(CircleReference{{0, 0, 2}, 1.5, -0.9, 0.0, 0.5, 0.0}, "circle");
  expect_derivatives_chain(FigureEightReference{{0, 0, 2}, 3.0, 0.6, 0.5, 0.0}, "figure_eight");
  MinSnapReference snap;
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(3, 1, 2), Eigen::Vector3d(1, -2, 1)}) {
    snap.points.push_back({p});
  }
  snap.speed_m_s = 0.5;
  snap.t_start_s = 1.0;
  expect_derivatives_chain(snap, "min_snap");
  // Before a circle's start it is held, and nothing is fed forward.
  const Reference held = reference_at(CircleReference{{0, 0, 2}, 1.5, 0.9, 0.0, 5.0, 0.0}, 4.0);
  EXPECT_EQ(held.v_W, Eigen::Vector3d::Zero());
  EXPECT_EQ(held.s_W, Eigen::Vector3d::Zero());
}

TEST(References, ParsedFromYaml) {
  const ReferenceSpec s1 = parse_reference(
      "type: axes\nz: {type: step, t_s: 1.0, final: 5.0}\npsi: {type: ramp, t_start_s: 0, t_end_s: 2, final: 1}\n",
      "s1");
  EXPECT_EQ(reference_at(s1, 1.5).p_W.z(), 5.0);
  EXPECT_DOUBLE_EQ(reference_at(s1, 1.5).psi_rad, 0.75);
  const ReferenceSpec s4 = parse_reference(
      "type: axes\nattitude_direct: true\nz: 5\ntheta: {type: sine, amplitude: 1, frequency_rad_s: 1}\n", "s4");
  EXPECT_TRUE(reference_at(s4, 0.3).attitude_direct);
  EXPECT_DOUBLE_EQ(reference_at(s4, 0.3).eta_d.y(), std::sin(0.3));
  const ReferenceSpec h = parse_reference(
      "type: helix\ncenter_W_m: [0, 0, 1]\nradius_m: 2\nangular_rate_rad_s: 1\nclimb_rate_m_s: 0.5\n", "h");
  EXPECT_TRUE(reference_at(h, 0.0).p_W.isApprox(Eigen::Vector3d(2, 0, 1)));
  const ReferenceSpec w = parse_reference(
      "type: waypoints\nwaypoints:\n  - {p_W_m: [0, 0, 1], dwell_s: 1}\n  - {p_W_m: [1, 0, 1], dwell_s: 1}\n", "w");
  EXPECT_EQ(reference_at(w, 1.5).p_W, Eigen::Vector3d(1, 0, 1));
  const ReferenceSpec f =
      parse_reference("type: figure_eight\ncenter_W_m: [0, 0, 1]\nhalf_width_m: 2\nangular_rate_rad_s: 1\n", "f");
  EXPECT_DOUBLE_EQ(reference_at(f, 1.0).p_W.x(), 2.0 * std::sin(1.0));
}

}  // namespace
}  // namespace quadsim
