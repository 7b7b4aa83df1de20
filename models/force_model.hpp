#pragma once
// The force model: one pure function from (airframe, state, rotor speeds and
// accelerations) to the wrench on the body. Both backends (Bullet and the analytical
// integrators) call it, so a comparison between them measures the integrators only.
//
// It does NOT contain the rigid-body gyroscopic term w_B x (I w_B): that belongs to the
// integrator (Bullet adds it itself; the Newton-Euler ODE adds it explicitly).

#include <Eigen/Core>

#include "quadsim/models/airframe.hpp"
#include "quadsim/models/mixer.hpp"

namespace quadsim {

struct RotorState {
  RotorVector w_rad_s = RotorVector::Zero();      // rotor speeds, all >= 0 [rad/s]
  RotorVector wdot_rad_s2 = RotorVector::Zero();  // rotor accelerations [rad/s^2]
};

struct BodyWrench {
  Eigen::Vector3d f_W_N = Eigen::Vector3d::Zero();     // total non-gravity force, inertial frame [N]
  Eigen::Vector3d tau_B_Nm = Eigen::Vector3d::Zero();  // torque about the centre of mass, body frame [N m]
};

// Rotor state a time offset [s] into a step over which the speeds vary linearly.
inline RotorState rotors_at(const RotorState& start, double offset_s) {
  return {start.w_rad_s + start.wdot_rad_s2 * offset_s, start.wdot_rad_s2};
}

// Net rotor angular momentum about +z_B: h = I_m (w1 - w2 + w3 - w4) [kg m^2/s] (E3).
double rotor_angular_momentum(const AirframeParams& params, const RotorVector& w_rad_s);

// Rotor wrench plus linear drag:
//   thrust       f = R_WB (0, 0, k sum w_i^2)                     Eq. (8)
//   roll, pitch  tau_xy from the allocation matrix                 Eq. (9), E7
//   yaw          sum -spin_i b w_i^2  - dh/dt                       Eq. (7), (9)
//   precession   -w_B x (h e_z)                                     E3
//   drag         -D (v_W - wind_W), inertial frame                  Eq. (31), E6
// wind_W is the air's velocity at the vehicle [m/s] (another vehicle's wake,
// models/downwash.hpp); the paper's model is still air, wind_W = 0.
BodyWrench body_wrench(const AirframeParams& params, const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& v_W,
                       const Eigen::Vector3d& w_B, const RotorState& rotors, const Eigen::Vector3d& wind_W);

}  // namespace quadsim
