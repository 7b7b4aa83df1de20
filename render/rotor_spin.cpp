#include "quadsim/render/rotor_spin.hpp"

#include <cmath>

namespace quadsim {

double visual_rotor_step_rad(double w_rad_s, double frame_dt_s) {
  return kMaxVisualStep_rad * std::tanh(std::abs(w_rad_s) * frame_dt_s / kMaxVisualStep_rad);
}

Eigen::Vector4d advance_rotor_angles(const Eigen::Vector4d& angle_rad, const Eigen::Vector4d& w_rad_s,
                                     double frame_dt_s) {
  const Eigen::Vector4d spin_sign(1.0, -1.0, 1.0, -1.0);  // docs/conventions.md: 1, 3 CCW; 2, 4 CW
  Eigen::Vector4d next_rad;
  for (int i = 0; i < 4; ++i) {
    const double angle = angle_rad[i] + spin_sign[i] * visual_rotor_step_rad(w_rad_s[i], frame_dt_s);
    next_rad[i] = angle - 2.0 * std::numbers::pi * std::floor(angle / (2.0 * std::numbers::pi));
  }
  return next_rad;
}

}  // namespace quadsim
