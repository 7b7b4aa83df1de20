#pragma once
// Model 2: Euler-Lagrange equations in Euler angles (Eq. 18-29), for comparison with
// Newton-Euler. Valid away from theta = +-pi/2, where J(eta) is singular (E2).
//   m xi''  = m g_W + f_W                                         Eq. (22) with drag
//   J(eta) eta'' = W_eta^T tau_B - C(eta, eta') eta'              Eq. (28)
// The generalized torque is W_eta^T tau_B: the virtual work of tau_B through
// delta theta_B = W_eta delta eta. The paper writes tau_B (E13, docs/model.md).
// C eta' = J' eta' - 1/2 d/d eta (eta'^T J eta'), from the analytic partials of Eq. (23).

#include <Eigen/Core>

#include "quadsim/models/airframe.hpp"
#include "quadsim/models/force_model.hpp"
#include "quadsim/models/rigid_body.hpp"

namespace quadsim::euler_lagrange {

// [xi_W (3), xi_W' (3), eta (3), eta' (3)]
using StateVector = Eigen::Matrix<double, 12, 1>;

StateVector from_rigid_body(const RigidBodyState& s);
RigidBodyState to_rigid_body(const StateVector& x);

// J(eta) = W_eta^T I W_eta, Eq. (23).
Eigen::Matrix3d inertia_matrix(const AirframeParams& params, const EulerAngles& eta);
// The Coriolis-centripetal vector C(eta, eta') eta', Eq. (27).
Eigen::Vector3d coriolis_vector(const AirframeParams& params, const EulerAngles& eta, const Eigen::Vector3d& eta_dot);

StateVector derivative(const AirframeParams& params, const Eigen::Vector3d& g_W, const StateVector& x,
                       const RotorState& rotors);

// One RK4 step, rotor speeds linear over the step as in newton_euler::step.
StateVector step(const AirframeParams& params, const Eigen::Vector3d& g_W, const StateVector& x,
                 const RotorState& rotors, double dt);

}  // namespace quadsim::euler_lagrange
