#pragma once
// Model 4: the quasi-LPV state-space form of Eq. (32)-(38), corrected (E9):
//   X' = A(X, h) X + B(X) U + c
// with the state of Eq. (33), 12 rows for 12 states, b1..b3 = 1/I (U2..U4 are torques),
// drag opposing velocity (E6), and gravity as the affine term c instead of a6 = -g/z.
// It assumes eta' ~ w_B (small angles, as the paper says below Eq. 34), so it is valid
// for small roll and pitch; yaw may be large.

#include <Eigen/Core>

#include "quadsim/models/airframe.hpp"
#include "quadsim/models/hover_linear.hpp"
#include "quadsim/models/mixer.hpp"

namespace quadsim::quasi_lpv {

struct Matrices {
  Eigen::Matrix<double, 12, 12> A;
  Eigen::Matrix<double, 12, 4> B;
  PaperStateVector c;
};

// h is the rotor angular momentum about z_B [kg m^2/s] (rotor_angular_momentum); the
// paper's I_m w_Gamma equals -h.
Matrices matrices(const AirframeParams& params, double gravity_m_s2, const PaperStateVector& X, double h);

PaperStateVector derivative(const AirframeParams& params, double gravity_m_s2, const PaperStateVector& X,
                            const ControlInput& U, double h);

}  // namespace quadsim::quasi_lpv
