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
#include "quadsim/models/wind.hpp"

namespace quadsim {

struct RotorState {
  RotorVector w_rad_s = RotorVector::Zero();      // rotor speeds, all >= 0 [rad/s]
  RotorVector wdot_rad_s2 = RotorVector::Zero();  // rotor accelerations [rad/s^2]
  // The share of its thrust and drag torque each propeller keeps: 1 intact, less for a
  // damaged one (a fault, engine/faults.hpp) [-]
  RotorVector thrust_factor = RotorVector::Ones();
};

struct BodyWrench {
  Eigen::Vector3d f_W_N = Eigen::Vector3d::Zero();     // total non-gravity force, inertial frame [N]
  Eigen::Vector3d tau_B_Nm = Eigen::Vector3d::Zero();  // torque about the centre of mass, body frame [N m]
};

// The air around a vehicle, as the force model sees it.
struct AirAtBody {
  Eigen::Vector3d wind_W_m_s = Eigen::Vector3d::Zero();  // the air's velocity at the centre of mass [m/s]
  RotorVector thrust_ratio = RotorVector::Ones();     // ground effect, T_IGE / T_OGE per rotor [-]
};

// The air over one step from t0: a part held over the step (turbulence, other vehicles'
// wakes, the ground effect: sampled at its start) plus the deterministic field
// (models/wind.hpp), evaluated where and when an integrator asks.
struct AirOverStep {
  AirAtBody held;
  const WindParams* field = nullptr;  // none: the held part only
  double t0_s = 0.0;                  // the step's start [s]

  AirAtBody at(const Eigen::Vector3d& p_W_m, double offset_s) const {
    if (field == nullptr) return held;
    return {held.wind_W_m_s + wind_field_W(*field, p_W_m, t0_s + offset_s), held.thrust_ratio};
  }
};

// Rotor state a time offset [s] into a step over which the speeds vary linearly.
inline RotorState rotors_at(const RotorState& start, double offset_s) {
  return {start.w_rad_s + start.wdot_rad_s2 * offset_s, start.wdot_rad_s2, start.thrust_factor};
}

// Net rotor angular momentum about +z_B: h = I_m (w1 - w2 + w3 - w4) [kg m^2/s] (E3).
double rotor_angular_momentum(const AirframeParams& params, const RotorVector& w_rad_s);

// Rotor wrench plus drag, with T_i = T_s(w_i) d_i c_i f_i: T_s the propeller's static
// thrust (k w_i^2 for the paper's; models/propeller.hpp), d_i the propeller's
// thrust_factor (its drag torque scales with it), c_i the ground effect's thrust_ratio,
// f_i the axial inflow's factor (1 without zero_thrust_advance_ratio):
//   thrust       f = R_WB (0, 0, sum T_i)                          Eq. (8)
//   roll, pitch  tau_x = l (T_4 - T_2), tau_y = l (T_3 - T_1)       Eq. (9), E7
//   yaw          sum -spin_i (b / k) T_s(w_i) d_i  - dh/dt          Eq. (7), (9)
//   precession   -w_B x (h e_z)                                     E3
//   drag         -D (v_W - wind_W_m_s), inertial frame                Eq. (31), E6
//   rotor drag   f_i = -(k_d w_i + A_flap T_i) v_perp,i at hub r_i, torque r_i x f_i
//                (RotorS, RotorPy; the blade flapping's first-order tilt, Mahony 2012)
// where v_perp,i is the in-plane part of the air-relative hub velocity
// R_WB^T (v_W - wind_W_m_s) + w_B x r_i. The paper's model is still air, no ground effect
// and k_d = 0: AirAtBody{}.
BodyWrench body_wrench(const AirframeParams& params, const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& v_W,
                       const Eigen::Vector3d& w_B, const RotorState& rotors, const AirAtBody& air);

// The rotors' terms of body_wrench, -w_B x (h e_z) - (dh/dt) e_z, as the exact reaction
// over one step of dt_s [s] to the change of the rotors' angular momentum h z_B in W, for
// an integrator that rotates the body by exp(w_B(t+dt) dt) (Bullet). Applied at the
// step's start they would be explicit Euler on a rotation, which pumps |L| at first order
// (0.3 % over 5 s at 1 kHz). Instead the body gets exactly the opposite of that change,
//   tau_W dt = -(h(t+dt) R_WB(t+dt) - h(t) R_WB(t)) e_z,
// with w_B(t+dt) from one explicit step of I w' = tau_B - w x (I w + h e_z) - h' e_z,
// tau_B_Nm the rest of the body torque. As dt -> 0 it is body_wrench's rotor torque
// (first order); per step it conserves body plus rotor momentum. [N m, W]
Eigen::Vector3d rotor_momentum_torque_W(const AirframeParams& params, const Eigen::Matrix3d& R_WB,
                                        const Eigen::Vector3d& w_B, const Eigen::Vector3d& tau_B_Nm,
                                        const RotorState& rotors, double dt_s);

}  // namespace quadsim
