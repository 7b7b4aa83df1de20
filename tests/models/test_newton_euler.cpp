// Newton-Euler reference model: closed forms, conservation laws, convergence order,
// quaternion integrity and determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <string_view>
#include <vector>

#include "quadsim/models/rk4.hpp"
#include "test_helpers.hpp"

namespace quadsim {
namespace {

using test::kGravity_W;
using test::kNoGravity_W;

TEST(NewtonEuler, FreeFallMatchesClosedForm) {
  const AirframeParams p = test::dragless();
  RigidBodyState s;
  s.p_W = Eigen::Vector3d(1.0, -2.0, 100.0);
  double worst_m = 0.0;
  test::fly_newton_euler(p, kGravity_W, s, test::constant_rotors(RotorVector::Zero()), 1e-3, 2000,
                         [&](double t, const RigidBodyState& x) {
                           worst_m = std::max(worst_m, std::abs(x.p_W.z() - (100.0 - 0.5 * 9.81 * t * t)));
                         });
  EXPECT_LT(worst_m, 1e-9);
}

TEST(NewtonEuler, ExactHoverSpeedsGiveNoAcceleration) {
  const AirframeParams p = luukkonen2011();
  const RotorVector hover = RotorVector::Constant(hover_rotor_speed_rad_s(p, 9.81));
  RigidBodyState s;
  s.p_W = Eigen::Vector3d(0.0, 0.0, 5.0);
  const newton_euler::StateVector dx =
      newton_euler::derivative(p, kGravity_W, newton_euler::pack(s), RotorState{hover, RotorVector::Zero()},
                               AirAtBody{});
  EXPECT_LT(dx.cwiseAbs().maxCoeff(), 1e-12);
  const RigidBodyState end = test::fly_newton_euler(p, kGravity_W, s, test::constant_rotors(hover), 1e-3, 10000);
  EXPECT_LT((end.p_W - s.p_W).norm(), 1e-9);
}

TEST(NewtonEuler, ConstantYawTorqueSpinsUpLinearly) {
  const AirframeParams p = luukkonen2011();
  // Rotors 2, 4 (CW) faster than 1, 3 (CCW): net yaw torque b (w2^2 + w4^2 - w1^2 - w3^2) > 0.
  const RotorVector w(600.0, 640.0, 600.0, 640.0);
  const double tau_Nm = p.drag_torque_coeff_Nm_s2 * 2.0 * (640.0 * 640.0 - 600.0 * 600.0);
  double worst = 0.0;
  test::fly_newton_euler(p, kNoGravity_W, RigidBodyState{}, test::constant_rotors(w), 1e-3, 3000,
                         [&](double t, const RigidBodyState& x) {
                           const double expected = tau_Nm * t / p.inertia_kg_m2.z();
                           worst = std::max(worst, std::abs(x.w_B.z() - expected) / expected);
                         });
  EXPECT_LT(worst, 1e-9);
}

TEST(NewtonEuler, LinearDragGivesExponentialApproachToTerminalSpeed) {
  const AirframeParams p = luukkonen2011();
  const double m = p.mass_kg, D = p.linear_drag_kg_s.z(), g = 9.81;
  RigidBodyState s;
  s.p_W.z() = 1000.0;
  double worst = 0.0, v_end = 0.0;
  test::fly_newton_euler(p, kGravity_W, s, test::constant_rotors(RotorVector::Zero()), 1e-3, 40000,
                         [&](double t, const RigidBodyState& x) {
                           const double expected = -(m * g / D) * (1.0 - std::exp(-D * t / m));
                           worst = std::max(worst, std::abs(x.v_W.z() - expected));
                           v_end = x.v_W.z();
                         });
  EXPECT_LT(worst, 1e-8);
  EXPECT_NEAR(v_end, -m * g / D, 1e-6 * m * g / D);  // terminal speed mg/D = 18.36 m/s
}

double kinetic_energy(const AirframeParams& p, const RigidBodyState& s) {
  return 0.5 * s.w_B.dot(p.inertia_kg_m2.cwiseProduct(s.w_B));
}

// World-frame total angular momentum, body plus rotors: R_WB (I w_B + h e_z) (E3).
Eigen::Vector3d angular_momentum_W(const AirframeParams& p, const RigidBodyState& s, const RotorVector& w_rotor) {
  Eigen::Vector3d L_B = p.inertia_kg_m2.cwiseProduct(s.w_B);
  L_B.z() += rotor_angular_momentum(p, w_rotor);
  return s.q_WB * L_B;
}

TEST(NewtonEuler, TorqueFreeAsymmetricSpinConservesEnergyAndMomentum) {
  const AirframeParams p = test::asymmetric();
  RigidBodyState s;
  s.w_B = Eigen::Vector3d(0.3, 2.0, 0.4);  // near the unstable intermediate axis: it tumbles
  const double E0 = kinetic_energy(p, s);
  const Eigen::Vector3d L0 = angular_momentum_W(p, s, RotorVector::Zero());
  double worst_E = 0.0, worst_L = 0.0, min_wy = 10.0;
  test::fly_newton_euler(p, kNoGravity_W, s, test::constant_rotors(RotorVector::Zero()), 1e-3, 10000,
                         [&](double, const RigidBodyState& x) {
                           worst_E = std::max(worst_E, std::abs(kinetic_energy(p, x) - E0) / E0);
                           worst_L = std::max(worst_L,
                                              (angular_momentum_W(p, x, RotorVector::Zero()) - L0).norm() / L0.norm());
                           min_wy = std::min(min_wy, x.w_B.y());
                         });
  EXPECT_LT(min_wy, -1.0);  // it really flipped over
  EXPECT_LT(worst_E, 1e-8);
  EXPECT_LT(worst_L, 1e-8);
}

// Rotors at unequal speeds, constant for 2 s and then ramping; no thrust, no drag torque.
RotorState gyro_profile(double t) {
  const RotorVector w0(400.0, 300.0, 500.0, 200.0);
  const RotorVector ramp(60.0, -40.0, 25.0, 80.0);
  if (t < 2.0) return {w0, RotorVector::Zero()};
  return {w0 + ramp * (t - 2.0), ramp};
}

AirframeParams gyro_airframe() {
  AirframeParams p = test::asymmetric();
  p.thrust_coeff_N_s2 = 0.0;
  p.drag_torque_coeff_Nm_s2 = 0.0;
  return p;
}

// Worst relative drift of total angular momentum over 5 s, with an optional extra body
// torque that turns the correct precession term into the paper's Eq. (14).
double gyro_momentum_drift(bool paper_sign) {
  const AirframeParams p = gyro_airframe();
  RigidBodyState s;
  s.w_B = Eigen::Vector3d(0.5, -0.3, 0.8);
  const double dt = 1e-3;
  const Eigen::Vector3d L0 = angular_momentum_W(p, s, gyro_profile(0.0).w_rad_s);
  double worst = 0.0;
  for (int i = 0; i < 5000; ++i) {
    const RotorState r0 = gyro_profile(i * dt);
    const auto f = [&](double offset, const newton_euler::StateVector& x) {
      const RotorState r = rotors_at(r0, offset);
      newton_euler::StateVector dx = newton_euler::derivative(p, kNoGravity_W, x, r, AirAtBody{});
      if (paper_sign) {
        // Paper: +I_m w_B x e_z w_Gamma with w_Gamma = -h / I_m, i.e. +w x (h e_z): flip ours.
        const Eigen::Vector3d w_B = x.segment<3>(10);
        const double h = rotor_angular_momentum(p, r.w_rad_s);
        dx.segment<3>(10) += (2.0 * w_B.cross(Eigen::Vector3d(0, 0, h))).cwiseQuotient(p.inertia_kg_m2);
      }
      return dx;
    };
    s = newton_euler::unpack(rk4_step(f, newton_euler::pack(s), dt));
    s.q_WB.normalize();
    const Eigen::Vector3d L = angular_momentum_W(p, s, gyro_profile((i + 1) * dt).w_rad_s);
    worst = std::max(worst, (L - L0).norm() / L0.norm());
  }
  return worst;
}

TEST(NewtonEuler, RotorGyroscopicTermConservesTotalAngularMomentum) { EXPECT_LT(gyro_momentum_drift(false), 1e-8); }

TEST(NewtonEuler, PaperGyroscopicSignViolatesConservation) {
  // E3: the paper's sign creates angular momentum from nothing.
  EXPECT_GT(gyro_momentum_drift(true), 1e-2);
}

// A tumbling flight with all rotor terms active, for convergence and determinism. The
// rotor speeds ramp linearly, so each step's linear rotor input is exact at any dt.
RotorState busy_profile(double t) {
  const RotorVector w0(620.0, 600.0, 640.0, 610.0);
  const RotorVector wdot(30.0, -20.0, 10.0, 15.0);
  return {w0 + wdot * t, wdot};
}

RigidBodyState busy_start() {
  RigidBodyState s;
  s.p_W = Eigen::Vector3d(0.1, 0.2, 3.0);
  s.v_W = Eigen::Vector3d(1.0, -0.5, 0.3);
  s.q_WB = quaternion_from_euler(EulerAngles(0.2, -0.1, 0.5));
  s.w_B = Eigen::Vector3d(1.5, -2.0, 0.7);
  return s;
}

RigidBodyState fly_busy(double dt, double duration_s) {
  const int n = static_cast<int>(std::lround(duration_s / dt));
  return test::fly_newton_euler(test::asymmetric(), kGravity_W, busy_start(), busy_profile, dt, n);
}

double state_error(const RigidBodyState& a, const RigidBodyState& b) {
  return (a.p_W - b.p_W).norm() + (a.v_W - b.v_W).norm() + a.q_WB.angularDistance(b.q_WB) + (a.w_B - b.w_B).norm();
}

TEST(NewtonEuler, Rk4IsFourthOrder) {
  // Against a much finer step; the error ratio for dt and dt/2 is 2^4 = 16 for RK4.
  const RigidBodyState ref = fly_busy(0.02 / 64, 1.0);
  const double e1 = state_error(fly_busy(0.02, 1.0), ref);
  const double e2 = state_error(fly_busy(0.01, 1.0), ref);
  EXPECT_GT(e1, 1e-9);  // errors are well above round-off
  EXPECT_GE(e1 / e2, 12.0);
  EXPECT_LE(e1 / e2, 20.0);
}

TEST(NewtonEuler, QuaternionStaysUnitOverMillionSteps) {
  const AirframeParams p = test::asymmetric();
  RigidBodyState s;
  s.w_B = Eigen::Vector3d(3.0, -5.0, 2.0);
  double worst = 0.0;
  test::fly_newton_euler(
      p, kNoGravity_W, s, test::constant_rotors(RotorVector::Zero()), 1e-3, 1000000,
      [&](double, const RigidBodyState& x) { worst = std::max(worst, std::abs(x.q_WB.norm() - 1.0)); });
  EXPECT_LT(worst, 1e-12);
}

TEST(EulerAngles, RoundTripIncludingNearGimbalLock) {
  std::vector<EulerAngles> cases = {{0.1, -0.2, 0.3}, {-3.0, 1.2, 2.9}, {1.0, -1.4, -3.1}, {0.0, 0.0, 0.0}};
  for (double sign : {1.0, -1.0}) {
    for (double gap : {1e-3, 5e-4, 1e-4}) cases.push_back({0.4, sign * (M_PI / 2 - gap), -0.7});
  }
  for (const EulerAngles& eta : cases) {
    const EulerAngles back = euler_from_rotation(rotation_from_euler(eta));
    EXPECT_LT((back - eta).cwiseAbs().maxCoeff(), 1e-9) << eta.transpose();
    // Eq. (3) written out, term by term, against the quaternion path.
    const double sf = std::sin(eta[0]), cf = std::cos(eta[0]), st = std::sin(eta[1]), ct = std::cos(eta[1]);
    const double ss = std::sin(eta[2]), cs = std::cos(eta[2]);
    Eigen::Matrix3d R3;
    R3 << cs * ct, cs * st * sf - ss * cf, cs * st * cf + ss * sf,  //
        ss * ct, ss * st * sf + cs * cf, ss * st * cf - cs * sf,    //
        -st, ct * sf, ct * cf;
    EXPECT_LT((rotation_from_euler(eta) - R3).cwiseAbs().maxCoeff(), 1e-15);
  }
}

TEST(EulerAngles, EulerRateMapsAreInversesAndSingularAtPiOverTwo) {
  const EulerAngles eta(0.3, -0.6, 1.1);
  EXPECT_LT((euler_rates_to_body_rates(eta) * body_rates_to_euler_rates(eta) - Eigen::Matrix3d::Identity())
                .cwiseAbs()
                .maxCoeff(),
            1e-14);
  // E2: W_eta is singular at theta = (2a - 1) pi / 2, for any phi (the paper writes phi).
  for (double theta : {M_PI / 2, -M_PI / 2, 3 * M_PI / 2}) {
    EXPECT_LT(std::abs(euler_rates_to_body_rates(EulerAngles(0.7, theta, 0.2)).determinant()), 1e-15);
  }
  EXPECT_NEAR(std::abs(euler_rates_to_body_rates(EulerAngles(M_PI / 2, 0.0, 0.2)).determinant()), 1.0, 1e-15);
}

TEST(NewtonEuler, RerunsAreBitIdentical) {
  const auto history = [] {
    std::vector<double> out;
    test::fly_newton_euler(test::asymmetric(), kGravity_W, busy_start(), busy_profile, 1e-3, 3000,
                           [&](double, const RigidBodyState& x) {
                             const newton_euler::StateVector v = newton_euler::pack(x);
                             out.insert(out.end(), v.data(), v.data() + v.size());
                           });
    return out;
  };
  const std::vector<double> a = history(), b = history();
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
}

}  // namespace
}  // namespace quadsim
