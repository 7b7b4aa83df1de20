// The allocation matrix of Eq. (34) corrected (E7), its exact inverse (E8), and the
// documented priority for infeasible commands.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "quadsim/models/airframe.hpp"
#include "quadsim/models/force_model.hpp"
#include "quadsim/models/mixer.hpp"

namespace quadsim {
namespace {

const AirframeParams kParams = luukkonen2011();

TEST(Mixer, AllocationMatchesHandComputedMatrix) {
  const double k = 2.980e-6, l = 0.225, b = 1.140e-7, lk = l * k;
  Eigen::Matrix4d expected;
  expected << k, k, k, k,  //
      0, -lk, 0, lk,       // tau_phi = lk (w4^2 - w2^2), Eq. (9)
      -lk, 0, lk, 0,       // tau_theta = lk (w3^2 - w1^2), E7 (the paper's Eq. 34 has +lk, 0, lk, 0)
      -b, b, -b, b;        // tau_psi = b (w2^2 + w4^2 - w1^2 - w3^2)
  EXPECT_LT((allocation_matrix(kParams) - expected).cwiseAbs().maxCoeff(), 1e-20);
}

TEST(Mixer, PlusInverseIsEquation43CorrectedBitForBit) {
  // The closed form of Eq. 43 with E8, as written by hand: 1/4k, 1/2lk, 1/4b.
  const double k = kParams.thrust_coeff_N_s2, l = kParams.arm_length_m, b = kParams.drag_torque_coeff_Nm_s2;
  const double t = 1.0 / (4.0 * k), a = 1.0 / (2.0 * l * k), y = 1.0 / (4.0 * b);
  Eigen::Matrix4d expected;
  expected << t, 0.0, -a, -y,  //
      t, -a, 0.0, y,           //
      t, 0.0, a, -y,           //
      t, a, 0.0, y;
  EXPECT_EQ(allocation_inverse(kParams), expected);
}

AirframeParams x_layout() {
  AirframeParams p = kParams;
  p.layout = RotorLayout::x;
  return p;
}

TEST(Mixer, XLayoutAllocationMatchesHandComputedMatrix) {
  // Rotors at l / sqrt 2 (+x -y, -x -y, -x +y, +x +y): tau_phi = k y_i, tau_theta = -k x_i.
  const double k = 2.980e-6, b = 1.140e-7, ak = 0.225 / std::sqrt(2.0) * k;
  Eigen::Matrix4d expected;
  expected << k, k, k, k,  //
      -ak, -ak, ak, ak,    //
      -ak, ak, ak, -ak,    //
      -b, b, -b, b;
  EXPECT_LT((allocation_matrix(x_layout()) - expected).cwiseAbs().maxCoeff(), 1e-20);
  for (int i = 1; i <= 4; ++i) {
    const Eigen::Vector3d r = rotor_position_B_m(x_layout(), i);
    EXPECT_NEAR(std::hypot(r.x(), r.y()), 0.225, 1e-15) << i;  // l from the centre of mass
    EXPECT_EQ(r.z(), kParams.rotor_height_m) << i;
  }
}

TEST(Mixer, XLayoutInverseIsTheGeneralInverse) {
  // The closed form against Eigen's LU inverse of the general allocation matrix.
  const Eigen::Matrix4d M = allocation_matrix(x_layout());
  const Eigen::Matrix4d general = M.inverse();
  const Eigen::Matrix4d closed = allocation_inverse(x_layout());
  EXPECT_LT(((closed - general).array() / general.array().abs().max(1e-300)).abs().maxCoeff(), 1e-12);
  EXPECT_LT((M * closed - Eigen::Matrix4d::Identity()).cwiseAbs().maxCoeff(), 1e-12);
  // The same command on both layouts: one collective thrust, a roll torque the X reaches
  // with all four rotors (front and rear left against front and rear right).
  const ControlInput U(4.6, 0.02, 0.0, 0.0);
  const RotorVector w_x = mix(x_layout(), U).w_cmd_rad_s, w_plus = mix(kParams, U).w_cmd_rad_s;
  EXPECT_NEAR(w_x[2], w_x[3], 1e-9);  // left rotors (3 rear left, 4 front left) alike
  EXPECT_GT(w_x[3], w_x[0]);          // left faster than right: a positive roll
  EXPECT_EQ(w_plus[0], w_plus[2]);    // "+": the roll is rotors 2 and 4 alone
}

TEST(Mixer, XLayoutAgreesWithForceModel) {
  const ControlInput U(4.0, 0.02, 0.01, -0.002);
  AirframeParams p = x_layout();
  p.rotor_inertia_kg_m2 = 0.0;
  RotorState rotors;
  rotors.w_rad_s = mix(p, U).w_cmd_rad_s;
  const BodyWrench wrench =
      body_wrench(p, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), rotors,
                  AirAtBody{});
  EXPECT_NEAR(wrench.f_W_N.z(), U[0], 1e-12);
  EXPECT_LT((wrench.tau_B_Nm - U.tail<3>()).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(Mixer, InverseIsExactInverse) {
  const Eigen::Matrix4d product = allocation_matrix(kParams) * allocation_inverse(kParams);
  EXPECT_LT((product - Eigen::Matrix4d::Identity()).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Mixer, PaperEquation43YawSignIsWrong) {
  // E8: Eq. (43) gives w4^2 = (2b U2 + b l U1 - k l U4) / (4 b l k); the exact inverse has +k l U4.
  const double k = kParams.thrust_coeff_N_s2, l = kParams.arm_length_m, b = kParams.drag_torque_coeff_Nm_s2;
  const ControlInput U(4.6, 0.0, 0.0, 0.01);
  const double w4_sq_paper = (2 * b * U[1] + b * l * U[0] - k * l * U[3]) / (4 * b * l * k);
  const double w4_sq_exact = (allocation_inverse(kParams) * U)[3];
  const Eigen::Vector4d w_sq_paper(w4_sq_exact, w4_sq_exact, w4_sq_exact, w4_sq_paper);
  EXPECT_GT(std::abs(w4_sq_paper - w4_sq_exact), 1e4);
  EXPECT_NEAR(w4_sq_exact, U[0] / (4 * k) + U[3] / (4 * b), 1e-6);
}

TEST(Mixer, FeasibleCommandRoundTripsTo1e12) {
  const ControlInput U(5.0, 0.01, -0.02, 0.003);
  const MixerOutput out = mix(kParams, U);
  EXPECT_FALSE(out.saturated);
  EXPECT_LT(((out.U_achieved - U).array() / U.array()).abs().maxCoeff(), 1e-12);
  const RotorVector w2 = out.w_cmd_rad_s.cwiseProduct(out.w_cmd_rad_s);
  EXPECT_LT(((allocation_matrix(kParams) * w2 - U).array() / U.array()).abs().maxCoeff(), 1e-12);
}

TEST(Mixer, AgreesWithForceModel) {
  const ControlInput U(4.0, 0.02, 0.01, -0.002);
  RotorState rotors;
  rotors.w_rad_s = mix(kParams, U).w_cmd_rad_s;
  AirframeParams p = kParams;
  p.rotor_inertia_kg_m2 = 0.0;
  const BodyWrench wrench =
      body_wrench(p, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), rotors,
                  AirAtBody{});
  EXPECT_NEAR(wrench.f_W_N.z(), U[0], 1e-12);
  EXPECT_LT((wrench.tau_B_Nm - U.tail<3>()).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(Mixer, YawIsGivenUpFirst) {
  // Hover thrust with a yaw torque far beyond what the rotors can make: thrust and roll
  // survive exactly, yaw is reduced until one rotor reaches a bound.
  const double hover_N = kParams.mass_kg * 9.81;
  const ControlInput U(hover_N, 0.05, 0.0, 1.0);
  const MixerOutput out = mix(kParams, U);
  EXPECT_TRUE(out.saturated);
  EXPECT_NEAR(out.U_achieved[0], hover_N, 1e-12);
  EXPECT_NEAR(out.U_achieved[1], 0.05, 1e-14);
  EXPECT_NEAR(out.U_achieved[2], 0.0, 1e-14);
  EXPECT_GT(out.U_achieved[3], 0.0);
  EXPECT_LT(out.U_achieved[3], 1.0);
  const RotorVector w2 = out.w_cmd_rad_s.cwiseProduct(out.w_cmd_rad_s);
  EXPECT_NEAR(w2.minCoeff(), 0.0, 1e-6);  // the binding rotor sits at its bound
}

TEST(Mixer, RollPitchAreNeverSacrificedForYaw) {
  // Roll and pitch beyond the rotors' reach: they are scaled together (their ratio
  // survives), exactly as far as they would be without any yaw request.
  const double hover_N = kParams.mass_kg * 9.81;
  for (double yaw_Nm : {0.01, -0.01, 0.5}) {
    const MixerOutput out = mix(kParams, ControlInput(hover_N, 10.0, 5.0, yaw_Nm));
    const MixerOutput no_yaw = mix(kParams, ControlInput(hover_N, 10.0, 5.0, 0.0));
    EXPECT_TRUE(out.saturated);
    EXPECT_NEAR(out.U_achieved[0], hover_N, 1e-12);
    EXPECT_NEAR(out.U_achieved[1] / out.U_achieved[2], 2.0, 1e-12);
    EXPECT_LT(out.U_achieved[1], 10.0);
    EXPECT_NEAR(out.U_achieved[1], no_yaw.U_achieved[1], 1e-12);
    EXPECT_LE(std::abs(out.U_achieved[3]), std::abs(yaw_Nm) + 1e-15);
  }
}

TEST(Mixer, ThrustIsClampedToRotorLimits) {
  const double w_max = kParams.motor.w_max_rad_s;
  const MixerOutput high = mix(kParams, ControlInput(100.0, 0, 0, 0));
  EXPECT_TRUE(high.saturated);
  EXPECT_NEAR(high.w_cmd_rad_s.maxCoeff(), w_max, 1e-9);
  EXPECT_NEAR(high.w_cmd_rad_s.minCoeff(), w_max, 1e-9);
  const MixerOutput negative = mix(kParams, ControlInput(-3.0, 0.1, 0, 0));
  EXPECT_EQ(negative.w_cmd_rad_s, RotorVector::Zero());
}

TEST(Mixer, NonFiniteCommandNeverGivesNaN) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const ControlInput& U : {ControlInput(nan, 0, 0, 0), ControlInput(4.0, inf, 0, 0),
                                ControlInput(4.0, 0, -inf, nan), ControlInput(inf, inf, inf, inf)}) {
    const MixerOutput out = mix(kParams, U);
    EXPECT_TRUE(out.w_cmd_rad_s.allFinite());
    EXPECT_TRUE(out.U_achieved.allFinite());
    EXPECT_TRUE(out.saturated);
  }
  // Non-finite components are treated as zero: (NaN, 0, 0, 0) means no thrust.
  EXPECT_EQ(mix(kParams, ControlInput(nan, 0, 0, 0)).w_cmd_rad_s, RotorVector::Zero());
}

}  // namespace
}  // namespace quadsim
