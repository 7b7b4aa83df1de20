#pragma once
// Model 3: the linearized hover model, Eq. (39) corrected (E10: the angular rows divide
// by Ixx, Iyy, Izz, not by m), extended with the small-angle translation that the
// outer position loops rely on (E11) and with linear drag. Linearized about hover at
// psi = 0 with U0 = [m g, 0, 0, 0]; valid for small angles, rates and speeds.
//   phi'' = U2 / Ixx   theta'' = U3 / Iyy   psi'' = U4 / Izz
//   x''   =  g theta - (D_x/m) x'
//   y''   = -g phi   - (D_y/m) y'
//   z''   = (U1 - m g)/m - (D_z/m) z'

#include <Eigen/Core>

#include "quadsim/models/airframe.hpp"
#include "quadsim/models/mixer.hpp"
#include "quadsim/models/rigid_body.hpp"

namespace quadsim {

// The state of Eq. (33): [phi phi' theta theta' psi psi' x x' y y' z z'].
using PaperStateVector = Eigen::Matrix<double, 12, 1>;

// Conversion from the rigid-body state, with eta' = W_eta^{-1} w_B.
PaperStateVector paper_state_from_rigid_body(const RigidBodyState& s);

namespace hover_linear {

struct Model {
  Eigen::Matrix<double, 12, 12> A;
  Eigen::Matrix<double, 12, 4> B;
  PaperStateVector c;  // affine term: X' = A X + B U + c (gravity, E9)
};

// gravity_m_s2 > 0 is the magnitude of g along -z.
Model linearize(const AirframeParams& params, double gravity_m_s2);

PaperStateVector derivative(const Model& model, const PaperStateVector& X, const ControlInput& U);

}  // namespace hover_linear
}  // namespace quadsim
