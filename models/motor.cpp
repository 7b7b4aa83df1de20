#include "quadsim/models/motor.hpp"

#include <cmath>

namespace quadsim {

RotorVector throttle_to_target_speed(const MotorParams& m, const RotorVector& throttle) {
  RotorVector target;
  for (int i = 0; i < 4; ++i) {
    const double u = std::isfinite(throttle[i]) ? std::min(throttle[i], 1.0) : 0.0;
    target[i] = u < m.idle_throttle ? 0.0 : u * m.w_max_rad_s;
  }
  return target;
}

double motor_decay(const MotorParams& m, double dt) {
  return m.time_constant_s > 0.0 ? std::exp(-dt / m.time_constant_s) : 0.0;
}

MotorStep step_motors(const MotorParams& m, const RotorVector& w, const RotorVector& w_cmd, double dt) {
  return step_motors(m, w, w_cmd, dt, motor_decay(m, dt));
}

MotorStep step_motors(const MotorParams& m, const RotorVector& w, const RotorVector& w_cmd, double dt, double decay) {
  const RotorVector target = throttle_to_target_speed(m, w_cmd / m.w_max_rad_s);
  MotorStep out;
  out.w_rad_s = target + (w - target) * decay;
  out.wdot_rad_s2 = (out.w_rad_s - w) / dt;
  return out;
}

}  // namespace quadsim
