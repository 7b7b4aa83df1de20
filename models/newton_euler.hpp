#pragma once
// Model 1, the reference: Newton-Euler equations (Eq. 11-14 with drag, Eq. 31),
// attitude as a unit quaternion so that no attitude is singular.
//   m dv_W/dt   = m g_W + f_W                 (f_W from the force model)
//   dq_WB/dt    = 1/2 q_WB (0, w_B)
//   I dw_B/dt   = tau_B - w_B x (I w_B)       (tau_B from the force model, E3)

#include <Eigen/Core>

#include "quadsim/models/airframe.hpp"
#include "quadsim/models/force_model.hpp"
#include "quadsim/models/rigid_body.hpp"

namespace quadsim::newton_euler {

// [p_W (3), v_W (3), q_WB (w, x, y, z) (4), w_B (3)]
using StateVector = Eigen::Matrix<double, 13, 1>;

StateVector pack(const RigidBodyState& x);
RigidBodyState unpack(const StateVector& x);

// d/dt of the state for the given rotor speeds and accelerations, in the given air
// (force_model.hpp).
StateVector derivative(const AirframeParams& params, const Eigen::Vector3d& g_W, const StateVector& x,
                       const RotorState& rotors, const AirAtBody& air);

// One RK4 step of dt [s]. Over the step the rotor speeds vary linearly,
// w(s) = rotors.w + rotors.wdot * s, as the motor model's secant says. The quaternion
// is renormalised after the step. Each stage evaluates the air's deterministic field at
// its own position and time; the held part is constant over the step.
RigidBodyState step(const AirframeParams& params, const Eigen::Vector3d& g_W, const RigidBodyState& x,
                    const RotorState& rotors, double dt, const AirOverStep& air);

}  // namespace quadsim::newton_euler
