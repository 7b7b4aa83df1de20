#pragma once
// The body rates and angular accelerations that a reference's flat outputs ask for
// (Mellinger and Kumar 2011, Section III; docs/controllers.md, "Geometric SE(3)"), for a
// controller to feed forward. The thrust per unit mass is a + g e_z, so its direction
// b3 = (a + g e_z) / |a + g e_z| moves with the jerk, and the yaw rate turns b1 about it:
//   b3' = (j - (b3 . j) b3) / |a + g e_z| = q b1 - p b2,
//   r = -b1 . b2' with b2 = b3 x b1c / |b3 x b1c| (the construction of attitude_for_thrust).
// The angular acceleration is the derivative of these along the reference's Taylor
// expansion (snap and yaw acceleration), by a central difference of step 1e-3 s: its
// error is of order (1e-3 s)^2 times the reference's fifth derivative.

#include <Eigen/Core>

#include "quadsim/controllers/interface.hpp"

namespace quadsim {

struct FlatRates {
  // In the body frame of attitude_for_thrust(a + g e_z, psi) [rad/s], [rad/s^2].
  Eigen::Vector3d w_B_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d dw_B_rad_s2 = Eigen::Vector3d::Zero();
};

// Zero where the reference asks for free fall (|a + g e_z| below 1e-6 g): there the
// attitude is undefined and nothing is fed forward.
FlatRates flat_rates(const Reference& ref, double gravity_m_s2);

}  // namespace quadsim
