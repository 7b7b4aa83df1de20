// rotor_momentum_torque_W: the rotors' gyroscopic and spin-up torque as the exact reaction
// to their momentum's change over a step. Its closed forms, and its limit as dt -> 0,
// which is the force model's rotor torque, approached at first order.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "test_helpers.hpp"

namespace quadsim {
namespace {

const Eigen::Matrix3d kTilted_WB =
    (Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitX())).toRotationMatrix();

// Unequal rotors spinning up: net rotor momentum h and dh/dt both non-zero.
RotorState spinning_up() {
  return {RotorVector(420.0, 380.0, 450.0, 360.0), RotorVector(900.0, -300.0, 600.0, -1200.0)};
}

// The force model's rotor terms, R_WB (-w_B x (h e_z) - (dh/dt) e_z), in W.
Eigen::Vector3d force_model_rotor_torque_W(const AirframeParams& p, const Eigen::Matrix3d& R_WB,
                                           const Eigen::Vector3d& w_B, const RotorState& r) {
  const Eigen::Vector3d e_z = Eigen::Vector3d::UnitZ();
  const double h = rotor_angular_momentum(p, r.w_rad_s);
  const double hdot = rotor_angular_momentum(p, r.wdot_rad_s2);
  return R_WB * (-w_B.cross(h * e_z) - hdot * e_z);
}

TEST(RotorMomentum, WithoutRotorInertiaThereIsNoTorque) {
  AirframeParams p = test::asymmetric();
  p.rotor_inertia_kg_m2 = 0.0;
  const Eigen::Vector3d tau_W = rotor_momentum_torque_W(p, kTilted_WB, Eigen::Vector3d(1.0, -2.0, 0.5),
                                                        Eigen::Vector3d(0.01, 0.0, 0.0), spinning_up(), 1e-3);
  EXPECT_EQ(tau_W, Eigen::Vector3d::Zero());
}

TEST(RotorMomentum, AtRestASpinUpIsTheReactionAlongTheRotorAxis) {
  // w_B = 0 and no other torque: the body turns about z_B only, which stays where it is,
  // so the torque is -(dh/dt) z_B exactly (h is linear over the step).
  const AirframeParams p = test::asymmetric();
  const RotorState r = spinning_up();
  const double dt_s = 1e-3;
  const Eigen::Vector3d tau_W = rotor_momentum_torque_W(p, kTilted_WB, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), r, dt_s);
  const Eigen::Vector3d expected_W = -rotor_angular_momentum(p, r.wdot_rad_s2) * kTilted_WB.col(2);
  ASSERT_GT(expected_W.norm(), 1e-3);
  EXPECT_LT((tau_W - expected_W).norm(), 1e-12 * expected_W.norm() / dt_s);
}

TEST(RotorMomentum, ConvergesToTheForceModelsRotorTorqueAtFirstOrder) {
  const AirframeParams p = test::asymmetric();
  const Eigen::Vector3d w_B(1.5, -0.8, 0.6);
  const Eigen::Vector3d tau_B_Nm(0.02, -0.01, 0.004);
  const RotorState r = spinning_up();
  const Eigen::Vector3d limit_W = force_model_rotor_torque_W(p, kTilted_WB, w_B, r);
  double previous = 0.0;
  for (const double dt_s : {1e-3, 5e-4, 2.5e-4, 1.25e-4}) {
    const double error = (rotor_momentum_torque_W(p, kTilted_WB, w_B, tau_B_Nm, r, dt_s) - limit_W).norm();
    EXPECT_LT(error, 0.05 * limit_W.norm()) << "dt " << dt_s;
    if (previous > 0.0) {
      EXPECT_NEAR(previous / error, 2.0, 0.1) << "halving dt to " << dt_s << " should halve the error";
    }
    previous = error;
  }
}

}  // namespace
}  // namespace quadsim
