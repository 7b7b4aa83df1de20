// Motor model: first-order lag, saturation, cut-off, ideal when tau = 0.
#include <gtest/gtest.h>

#include <cmath>

#include "quadsim/models/motor.hpp"

namespace quadsim {
namespace {

RotorVector run(const MotorParams& m, RotorVector w, const RotorVector& w_cmd, double dt, int steps) {
  for (int i = 0; i < steps; ++i) w = step_motors(m, w, w_cmd, dt).w_rad_s;
  return w;
}

TEST(Motor, Reaches63PercentAtOneTimeConstant) {
  const MotorParams m;  // tau = 0.02 s
  const RotorVector w_cmd = RotorVector::Constant(600.0);
  const RotorVector w = run(m, RotorVector::Zero(), w_cmd, 1e-3, 20);
  EXPECT_NEAR(w[0] / 600.0, 1.0 - std::exp(-1.0), 0.01 * (1.0 - std::exp(-1.0)));
  EXPECT_NEAR(w[0] / 600.0, 0.632, 0.00633);
}

TEST(Motor, LagIsExactAndIndependentOfStepSize) {
  const MotorParams m;
  const RotorVector w_cmd = RotorVector::Constant(700.0);
  const RotorVector fine = run(m, RotorVector::Zero(), w_cmd, 1e-4, 500);
  const RotorVector coarse = run(m, RotorVector::Zero(), w_cmd, 1e-2, 5);
  EXPECT_NEAR(fine[0], coarse[0], 1e-9);
  EXPECT_NEAR(fine[0], 700.0 * (1.0 - std::exp(-0.05 / 0.02)), 1e-9);
}

TEST(Motor, AccelerationIsTheSecant) {
  const MotorParams m;
  const RotorVector w0 = RotorVector::Constant(300.0);
  const MotorStep s = step_motors(m, w0, RotorVector::Constant(600.0), 1e-3);
  EXPECT_LT(((w0 + s.wdot_rad_s2 * 1e-3) - s.w_rad_s).cwiseAbs().maxCoeff(), 1e-10);
  // Near the start the secant is close to the instantaneous (w* - w)/tau = 15000 rad/s^2.
  EXPECT_NEAR(s.wdot_rad_s2[0], 15000.0, 0.03 * 15000.0);
}

TEST(Motor, SaturatesAtMaxSpeed) {
  const MotorParams m;
  const RotorVector w = run(m, RotorVector::Zero(), RotorVector::Constant(5000.0), 1e-3, 2000);
  EXPECT_NEAR(w.maxCoeff(), m.w_max_rad_s, 1e-9);
}

TEST(Motor, CutsOffBelowIdleThrottle) {
  const MotorParams m;  // idle throttle 5 % = 50 rad/s
  RotorVector w_cmd(49.0, 51.0, 0.0, 600.0);
  const RotorVector target = throttle_to_target_speed(m, w_cmd / m.w_max_rad_s);
  EXPECT_EQ(target[0], 0.0);
  EXPECT_DOUBLE_EQ(target[1], 51.0);
  EXPECT_EQ(target[2], 0.0);
  EXPECT_DOUBLE_EQ(target[3], 600.0);
  const RotorVector spun_down = run(m, RotorVector::Constant(400.0), w_cmd, 1e-3, 1000);
  EXPECT_LT(spun_down[0], 1e-18);
}

TEST(Motor, ThrottleMapIsLinear) {
  const MotorParams m;
  const RotorVector throttle(0.1, 0.25, 0.5, 1.0);
  EXPECT_EQ(throttle_to_target_speed(m, throttle), throttle * m.w_max_rad_s);
}

TEST(Motor, IdealWhenTimeConstantIsZero) {
  MotorParams m;
  m.time_constant_s = 0.0;
  const MotorStep s = step_motors(m, RotorVector::Constant(100.0), RotorVector::Constant(620.0), 1e-3);
  EXPECT_EQ(s.w_rad_s, RotorVector::Constant(620.0));
  EXPECT_NEAR(s.wdot_rad_s2[0], 520.0 / 1e-3, 1e-6);
}

}  // namespace
}  // namespace quadsim
