#pragma once
// Visual rotor spin. A real rotor at hover (~620 rad/s) turns ~20 rad between 30 fps
// frames; drawn at its true angle it would strobe, often appearing to turn backwards. The
// drawn two-blade propeller looks the same after half a turn, so any apparent step above
// pi/2 per frame is ambiguous. The visual step therefore follows the true step for slow
// rotors and saturates smoothly (tanh) below kMaxVisualStep_rad: faster rotors still look
// faster, and the sampled motion always reads as turning the right way.

#include <Eigen/Core>
#include <numbers>

namespace quadsim {

inline constexpr int kPropellerBlades = 2;
// Largest apparent advance per frame [rad]: 80 % of the aliasing limit pi / blades.
inline constexpr double kMaxVisualStep_rad = 0.8 * std::numbers::pi / kPropellerBlades;

// Visual advance of one rotor spinning at w_rad_s (magnitude) over one frame [rad].
double visual_rotor_step_rad(double w_rad_s, double frame_dt_s);

// Advances the four visual angles, wrapped to [0, 2 pi). Rotors 1 and 3 turn CCW (about
// +z_B), rotors 2 and 4 CW; w_rad_s holds speed magnitudes.
Eigen::Vector4d advance_rotor_angles(const Eigen::Vector4d& angle_rad, const Eigen::Vector4d& w_rad_s,
                                     double frame_dt_s);

}  // namespace quadsim
