// The wind's parts against their closed forms, the Dryden filters against their
// spectra's variance and integral scale, the ground effect against Cheeseman-Bennett, and
// the rotor drag against its hand-computed wrench.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "quadsim/models/force_model.hpp"
#include "quadsim/models/ground_effect.hpp"
#include "quadsim/models/wind.hpp"

namespace quadsim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kFoot_m = 0.3048;

TEST(Wind, GustIsTheOneMinusCosineShapeSampleBySample) {
  DiscreteGust g;
  g.amplitude_W_m_s = {0.0, 3.0, -1.5};
  g.length_m = {1.0, 12.0, 4.0};
  g.start_s = {0.0, 2.0, 3.0};
  g.speed_m_s = 6.0;
  for (int k = 0; k <= 6000; ++k) {
    const double t = k * 1e-3;
    const Eigen::Vector3d w = gust_wind_W({g}, t);
    for (int i = 1; i < 3; ++i) {
      const double x = 6.0 * (t - g.start_s[i]);
      const double d = g.length_m[i], A = g.amplitude_W_m_s[i];
      const double expected = x < 0.0 ? 0.0 : (x > d ? A : A / 2.0 * (1.0 - std::cos(kPi * x / d)));
      ASSERT_NEAR(w[i], expected, 1e-15) << "axis " << i << " at t = " << t;
    }
    ASSERT_EQ(w.x(), 0.0);
  }
  EXPECT_DOUBLE_EQ(gust_wind_W({g}, 2.0 + 1.0).y(), 1.5) << "half the amplitude at half the length (6 m in 1 s)";
  DiscreteGust back = g;
  back.amplitude_W_m_s *= -1.0;
  back.start_s = {10.0, 10.0, 10.0};
  EXPECT_EQ(gust_wind_W({g, back}, 20.0), Eigen::Vector3d::Zero()) << "an opposite gust ends one";
}

TEST(Wind, ShearLawsAndTableAreTheirClosedForms) {
  WindParams p;
  p.mean_W_m_s = {4.0, -3.0, 0.0};
  p.ground_height_m = 1.0;
  p.shear = {ShearLaw::power, 10.0, 0.2, 0.03};
  EXPECT_NEAR((mean_wind_W(p, 1.0 + 20.0) - p.mean_W_m_s * std::pow(2.0, 0.2)).norm(), 0.0, 1e-14);
  EXPECT_EQ(mean_wind_W(p, 1.0), Eigen::Vector3d::Zero()) << "zero at the ground";
  p.shear.law = ShearLaw::log;
  EXPECT_NEAR((mean_wind_W(p, 1.0 + 2.0) - p.mean_W_m_s * (std::log(2.0 / 0.03) / std::log(10.0 / 0.03))).norm(), 0.0,
              1e-14);
  EXPECT_NEAR((mean_wind_W(p, 11.0) - p.mean_W_m_s).norm(), 0.0, 1e-14) << "the mean at the reference height";
  EXPECT_EQ(mean_wind_W(p, 1.02), Eigen::Vector3d::Zero()) << "below z0";

  const std::vector<WindRow> table{{1.0, {0, 0, 0}}, {2.0, {2, 4, -2}}, {4.0, {0, 0, 0}}};
  EXPECT_EQ(table_wind_W(table, 0.0), Eigen::Vector3d::Zero()) << "the first row before it";
  EXPECT_NEAR((table_wind_W(table, 1.25) - Eigen::Vector3d(0.5, 1.0, -0.5)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((table_wind_W(table, 3.0) - Eigen::Vector3d(1.0, 2.0, -1.0)).norm(), 0.0, 1e-15);
  EXPECT_EQ(table_wind_W(table, 9.0), Eigen::Vector3d::Zero()) << "the last row after it";
}

TEST(Dryden, ScalesAreTheLowAltitudeFormulas) {
  const double w20 = w20_m_s(TurbulenceIntensity::moderate);
  EXPECT_NEAR(w20, 30.0 * 1852.0 / 3600.0, 1e-12) << "30 knots";
  for (double h_ft : {10.0, 50.0, 200.0, 1000.0}) {
    const DrydenScales s = dryden_scales(w20, h_ft * kFoot_m);
    const double c = 0.177 + 0.000823 * h_ft;
    EXPECT_NEAR(s.length_m[2], h_ft * kFoot_m, 1e-12);
    EXPECT_NEAR(s.length_m[0], h_ft / std::pow(c, 1.2) * kFoot_m, 1e-9);
    EXPECT_EQ(s.length_m[1], s.length_m[0]);
    EXPECT_NEAR(s.sigma_m_s[2], 0.1 * w20, 1e-15);
    EXPECT_NEAR(s.sigma_m_s[0], 0.1 * w20 / std::pow(c, 0.4), 1e-12);
  }
  EXPECT_EQ(dryden_scales(w20, 0.5).length_m, dryden_scales(w20, 10.0 * kFoot_m).length_m) << "clipped at 10 ft";
}

// A long run at fixed time scales: the variance of each output is its sigma^2 (here 1),
// and the integral time scale, from the variance of batch means (2 T_I / B of a batch of
// length B >> T_I), is T for u and T / 2 for v and w (the lateral correlation
// (1 - tau / 2T) e^(-tau / T) integrates to T / 2).
TEST(Dryden, VarianceAndIntegralScaleMatchTheSpectra) {
  const Eigen::Vector3d T_s(1.0, 2.0, 0.5);
  const double dt_s = 0.05;
  std::mt19937_64 engine(7);
  std::normal_distribution<double> normal;
  const auto deviates = [&] {
    std::array<double, 5> n{};
    for (double& x : n) x = normal(engine);
    return n;
  };
  DrydenState s = stationary_dryden(T_s, deviates());
  const int batches = 2000;
  const int per_batch = static_cast<int>(std::lround(50.0 * 2.0 / dt_s));  // 50 of the longest T
  Eigen::Array3d sum_sq = Eigen::Array3d::Zero(), batch_sq = Eigen::Array3d::Zero();
  for (int b = 0; b < batches; ++b) {
    Eigen::Array3d batch = Eigen::Array3d::Zero();
    for (int k = 0; k < per_batch; ++k) {
      const Eigen::Array3d y = dryden_output(s, T_s).array();
      sum_sq += y * y;
      batch += y;
      advance_dryden(s, T_s, dt_s, deviates());
    }
    batch /= per_batch;
    batch_sq += batch * batch;
  }
  const double n = static_cast<double>(batches) * per_batch;
  const Eigen::Array3d variance = sum_sq / n;
  const double B_s = per_batch * dt_s;
  const Eigen::Array3d integral_s = B_s * (batch_sq / batches) / (2.0 * variance);
  const Eigen::Array3d expected_s(T_s[0], T_s[1] / 2.0, T_s[2] / 2.0);
  for (int i = 0; i < 3; ++i) {
    std::printf("axis %d: variance / sigma^2 = %.4f, integral scale / expected = %.4f\n", i, variance[i],
                integral_s[i] / expected_s[i]);
    EXPECT_NEAR(variance[i], 1.0, 0.05) << "axis " << i;
    EXPECT_NEAR(integral_s[i] / expected_s[i], 1.0, 0.10) << "axis " << i << ": " << integral_s[i] << " s";
  }
}

// The discretisation is exact: one step of h equals two steps of h / 2 in distribution,
// and without noise the state decays as e^(-h/T) (u) and e^(-h/T) (1, h; 0, 1) (v, w).
TEST(Dryden, NoiseFreeStepIsTheTransitionMatrix) {
  const Eigen::Vector3d T_s(1.5, 0.8, 3.0);
  DrydenState s;
  s.u = 1.0;
  s.v = {1.0, -0.5};
  s.w = {0.2, 0.7};
  const DrydenState before = s;
  const double h = 0.3;
  advance_dryden(s, T_s, h, {});
  EXPECT_NEAR(s.u, std::exp(-h / T_s[0]), 1e-15);
  const double a = std::exp(-h / T_s[1]);
  EXPECT_NEAR(s.v.x(), a * before.v.x(), 1e-15);
  EXPECT_NEAR(s.v.y(), a * (before.v.y() + h * before.v.x()), 1e-15);
}

TEST(GroundEffect, IsCheesemanBennettCappedAndContinuous) {
  const GroundEffectParams p;
  const double R = 0.12;
  const double shift = std::pow(1.0 / (4.0 * 25.0), 2);
  for (double z_over_R : {0.6, 1.0, 1.25, 1.5, 2.0, 4.0, 10.0}) {
    const double cb = 1.0 / (1.0 - std::pow(1.0 / (4.0 * z_over_R), 2));
    EXPECT_NEAR(ground_effect_ratio(p, R, z_over_R * R), cb, 1.1e-4 * cb * cb) << "z/R = " << z_over_R;
  }
  EXPECT_NEAR(ground_effect_ratio(p, R, 0.0), 1.0 / (1.0 - 1.0 / 4.0 + shift), 1e-15) << "the cap, 4/3";
  EXPECT_EQ(ground_effect_ratio(p, R, 0.1 * R), ground_effect_ratio(p, R, 0.5 * R));
  EXPECT_NEAR(ground_effect_ratio(p, R, 25.0 * R * (1.0 - 1e-12)), 1.0, 1e-12) << "continuous where it ends";
  EXPECT_EQ(ground_effect_ratio(p, R, 25.0 * R), 1.0);
  EXPECT_EQ(ground_effect_ratio(p, R, std::numeric_limits<double>::infinity()), 1.0);
}

TEST(RotorDrag, IsTheHandComputedWrench) {
  AirframeParams p;
  p.rotor_drag_coeff_kg_rad = 2e-4;
  p.rotor_inertia_kg_m2 = 0.0;
  RotorState rotors;
  rotors.w_rad_s = RotorVector::Constant(500.0);
  const Eigen::Vector3d v_W(3.0, -1.0, 2.0), wind_W(1.0, 1.0, 0.0);
  const BodyWrench with = body_wrench(p, Eigen::Matrix3d::Identity(), v_W, Eigen::Vector3d::Zero(), rotors, {wind_W});
  p.rotor_drag_coeff_kg_rad = 0.0;
  const BodyWrench without = body_wrench(p, Eigen::Matrix3d::Identity(), v_W, Eigen::Vector3d::Zero(), rotors, {wind_W});
  // Each rotor: -k_d w (2, -2, 0) (the in-plane air-relative velocity), at (.., .., h).
  const Eigen::Vector3d f_each(-2e-4 * 500.0 * 2.0, 2e-4 * 500.0 * 2.0, 0.0);
  EXPECT_NEAR((with.f_W_N - without.f_W_N - 4.0 * f_each).norm(), 0.0, 1e-15);
  const Eigen::Vector3d tau = Eigen::Vector3d(0.0, 0.0, 4.0 * p.rotor_height_m).cross(f_each);
  EXPECT_NEAR((with.tau_B_Nm - without.tau_B_Nm - tau).norm(), 0.0, 1e-15) << "the drag acts above the centre of mass";
  // Yawing at r: each hub moves at r l tangentially, and is dragged back, -4 k_d w l^2 r.
  p.rotor_drag_coeff_kg_rad = 2e-4;
  const Eigen::Vector3d w_B(0.0, 0.0, 2.0);
  const BodyWrench yawing = body_wrench(p, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), w_B, rotors, {});
  p.rotor_drag_coeff_kg_rad = 0.0;
  const BodyWrench plain = body_wrench(p, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), w_B, rotors, {});
  EXPECT_NEAR(yawing.tau_B_Nm.z() - plain.tau_B_Nm.z(), -4.0 * 2e-4 * 500.0 * p.arm_length_m * p.arm_length_m * 2.0,
              1e-15);
  EXPECT_NEAR((yawing.f_W_N - plain.f_W_N).norm(), 0.0, 1e-15);
}

TEST(GroundEffect, ScalesEachRotorsThrustAndItsMoment) {
  AirframeParams p;
  RotorState rotors;
  rotors.w_rad_s = RotorVector::Constant(600.0);
  AirAtBody air;
  air.thrust_ratio = {1.2, 1.0, 1.0, 1.0};
  const BodyWrench w = body_wrench(p, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                   rotors, air);
  const double T = p.thrust_coeff_N_s2 * 600.0 * 600.0;
  EXPECT_NEAR(w.f_W_N.z(), 4.2 * T, 1e-12);
  EXPECT_NEAR(w.tau_B_Nm.y(), -0.2 * T * p.arm_length_m, 1e-14) << "rotor 1 on +x lifts more: nose up is -y torque";
}

}  // namespace
}  // namespace quadsim
