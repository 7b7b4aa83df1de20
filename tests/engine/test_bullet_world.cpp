// The Bullet backend against closed forms and conservation laws.

#include <gtest/gtest.h>

#include <cmath>

#include "engine_test_util.hpp"
#include "quadsim/engine/sim.hpp"
#include "quadsim/models/force_model.hpp"

namespace quadsim {
namespace {

using test::config_at;
using test::run_for;

TEST(BulletWorld, RunsInDoublePrecision) {
  // Bullet's btScalar is checked by static_assert in engine/detail/bullet_convert.hpp; here, a
  // run resolves a position change far below float's resolution at 1 km.
  SimConfig c = config_at({1000.0, 0.0, 10.0});
  c.world.g_W_m_s2.setZero();
  test::vehicle(c).airframe.linear_drag_kg_s.setZero();
  test::vehicle(c).initial.state.v_W = {1e-6, 0.0, 0.0};  // 1 um per second
  const auto r = run_for(c, test::motors_off(), 0.1);
  const double dx_m = r.data.state[0].p_W.x() - 1000.0;
  EXPECT_GT(dx_m, 0.0);  // single precision would lose it: ulp(1000 f) = 6e-5 m
  // 100 additions of 1e-9 m at 1000 m, each rounded to half an ulp (5.7e-14 m).
  EXPECT_NEAR(dx_m, 1e-7, 100 * 5.7e-14);
}

// Free fall from rest, motors off. With drag D the closed form is
//   z(t) = z0 - (g/c) (t - (1 - e^{-c t}) / c),  c = D/m;   with D = 0, z0 - g t^2 / 2.
// Semi-implicit Euler is first order: the gap stays below g t dt.
void expect_free_fall(double drag_kg_s) {
  SimConfig c = config_at({0.0, 0.0, 20.0});
  test::vehicle(c).airframe.linear_drag_kg_s.setConstant(drag_kg_s);
  const auto r = run_for(c, test::motors_off(), 1.0);
  const double g = test::gravity_m_s2(c);
  const double k = drag_kg_s / test::vehicle(c).airframe.mass_kg;
  double worst_ratio = 0.0;
  for (const LogRow& row : r.log) {
    if (row.t_s == 0.0) continue;
    const double t = row.t_s;
    const double z = drag_kg_s > 0.0 ? 20.0 - (g / k) * (t - (1.0 - std::exp(-k * t)) / k) : 20.0 - 0.5 * g * t * t;
    const double bound_m = g * t * r.model.dt_s;
    ASSERT_LE(std::abs(row.state.p_W.z() - z), bound_m) << "t = " << t;
    worst_ratio = std::max(worst_ratio, std::abs(row.state.p_W.z() - z) / bound_m);
    EXPECT_EQ(row.state.p_W.x(), 0.0);
  }
  // Semi-implicit Euler's error is g t dt / 2 in vacuum: a first-order gap, not zero.
  EXPECT_GT(worst_ratio, 0.4);
  std::printf("free fall (D = %.2f): worst gap / (g t dt) = %.3f\n", drag_kg_s, worst_ratio);
  EXPECT_EQ(r.data.status.reason, StopReason::duration);
}

TEST(BulletWorld, FreeFallInVacuumMatchesClosedFormToFirstOrder) { expect_free_fall(0.0); }
TEST(BulletWorld, FreeFallWithLinearDragMatchesClosedFormToFirstOrder) { expect_free_fall(0.25); }

TEST(BulletWorld, HoverAtExactRotorSpeedsHoldsPositionAndAttitude) {
  SimConfig c = config_at({0.0, 0.0, 5.0});
  InputSource input = test::hover_input(c);
  const auto r = run_for(c, input, 10.0);
  double drift_m = 0.0, attitude_rad = 0.0;
  for (const LogRow& row : r.log) {
    drift_m = std::max(drift_m, (row.state.p_W - test::vehicle(c).initial.state.p_W).norm());
    attitude_rad = std::max(attitude_rad, row.state.q_WB.angularDistance(Eigen::Quaterniond::Identity()));
  }
  EXPECT_LE(drift_m, 1e-6);
  EXPECT_LE(attitude_rad, 1e-9);
  EXPECT_NEAR(r.data.t_s, 10.0, 1e-12);
  std::printf("hover: drift %.3e m, attitude %.3e rad over 10 s\n", drift_m, attitude_rad);
}

double kinetic_energy_J(const AirframeParams& a, const Eigen::Vector3d& w_B) {
  return 0.5 * w_B.dot(a.inertia_kg_m2.cwiseProduct(w_B));
}

TEST(BulletWorld, TorqueFreeAsymmetricSpinNeverGainsEnergy) {
  SimConfig c = config_at({0.0, 0.0, 10.0});
  c.world.g_W_m_s2.setZero();
  test::vehicle(c).airframe.inertia_kg_m2 = {3e-3, 5e-3, 7e-3};
  // Near the intermediate axis: the tumbling (tennis-racket) motion exercises w x (I w).
  test::vehicle(c).initial.state.w_B = {0.2, 4.0, 0.3};
  const auto r = run_for(c, test::motors_off(), 10.0);
  const double E0 = kinetic_energy_J(test::vehicle(c).airframe, test::vehicle(c).initial.state.w_B);
  double previous = E0;
  for (const LogRow& row : r.log) {
    const double E = kinetic_energy_J(test::vehicle(c).airframe, row.state.w_B);
    ASSERT_LE(E, previous * (1.0 + 1e-12)) << "t = " << row.t_s;
    previous = E;
  }
  const double drift = std::abs(previous - E0) / E0;
  EXPECT_LT(drift, 0.01);
  // It did tumble: the spin left the intermediate axis.
  double min_wy = 1e9;
  for (const LogRow& row : r.log) min_wy = std::min(min_wy, row.state.w_B.y());
  EXPECT_LT(min_wy, 0.0);
  std::printf("torque-free spin: energy drift %.3e over 10 s\n", drift);
}

// Total angular momentum about the centre of mass, body plus rotors, in W:
//   L_W = R_WB (I w_B + h e_z),   h = I_m (w1 - w2 + w3 - w4)   (E3)
Eigen::Vector3d total_angular_momentum_W(const AirframeParams& a, const LogRow& row) {
  const Eigen::Vector3d body_B = a.inertia_kg_m2.cwiseProduct(row.state.w_B);
  const Eigen::Vector3d rotors_B = rotor_angular_momentum(a, row.w_rad_s) * Eigen::Vector3d::UnitZ();
  return row.state.q_WB * (body_B + rotors_B);
}

TEST(BulletWorld, RotorGyroscopicTermConservesTotalAngularMomentum) {
  SimConfig c = config_at({0.0, 0.0, 10.0});
  c.world.g_W_m_s2.setZero();
  // b = 0 and opposite rotors at equal speeds: the rotors exert no external torque about
  // the centre of mass (thrust passes through it), only -w x (h e_z) - dh/dt e_z.
  // (validate() requires k > 0; equal pairs make the thrust torque exactly zero.)
  test::vehicle(c).airframe.drag_torque_coeff_Nm_s2 = 0.0;
  test::vehicle(c).airframe.linear_drag_kg_s.setZero();
  test::vehicle(c).initial.state.w_B = {1.0, -0.6, 0.4};
  test::vehicle(c).initial.rotor_speeds_rad_s = {300.0, 100.0, 300.0, 100.0};
  // h changes by up to 40 %, so -dh/dt e_z acts too; body rates stay below ~1.5 rad/s,
  // where Bullet's own implicit w x (I w) step dissipates little (it removes a fraction
  // of order |w|^2 dt t of |L|: 5e-3 at 6 rad/s over 5 s).
  InputSource input = RotorSpeedTable({{0.0, test::vehicle(c).initial.rotor_speeds_rad_s},
                                       {1.5, {400.0, 150.0, 400.0, 150.0}},
                                       {3.0, {250.0, 150.0, 250.0, 150.0}},
                                       {5.0, {300.0, 100.0, 300.0, 100.0}}});
  const auto r = run_for(c, input, 5.0);
  const Eigen::Vector3d L0 = total_angular_momentum_W(test::vehicle(c).airframe, r.log.front());
  double drift = 0.0, swing = 0.0;
  for (const LogRow& row : r.log) {
    drift = std::max(drift, (total_angular_momentum_W(test::vehicle(c).airframe, row) - L0).norm() / L0.norm());
    swing = std::max(swing, (row.state.w_B - test::vehicle(c).initial.state.w_B).norm());
  }
  EXPECT_LT(drift, 1e-3);
  EXPECT_GT(swing, 0.5) << "the rotor momentum must actually move the body";
  std::printf("rotor gyroscopic: |L| drift %.3e (relative) over 5 s\n", drift);
}

TEST(BulletWorld, RestsOnTheGroundWithMotorsOff) {
  SimConfig c = config_at({0.0, 0.0, 0.0});
  const double z_rest_m = test::rest_height_m(c);
  test::vehicle(c).initial.state.p_W.z() = z_rest_m + 0.005;  // dropped from 5 mm
  const auto r = run_for(c, test::motors_off(), 10.0);
  const LogRow* settled = nullptr;
  double worst_dz = 0.0, creep = 0.0, speed = 0.0;
  for (const LogRow& row : r.log) {
    if (row.t_s < 1.0) continue;
    if (!settled) settled = &row;
    worst_dz = std::max(worst_dz, std::abs(row.state.p_W.z() - z_rest_m));
    creep = std::max(creep, (row.state.p_W - settled->state.p_W).head<2>().norm());
    speed = std::max(speed, row.state.v_W.norm());
    EXPECT_TRUE(row.in_contact) << row.t_s;
  }
  EXPECT_LE(worst_dz, 1e-3);
  EXPECT_LE(creep, 1e-3);
  EXPECT_LT(speed, 1e-3);
  std::printf("resting: height error %.3e m, creep %.3e m, max |v| %.3e m/s\n", worst_dz, creep, speed);
}

}  // namespace
}  // namespace quadsim
