#pragma once
// Geometric tracking on SE(3) (Lee, Leok and McClamroch 2010, "Geometric tracking control
// of a quadrotor UAV on SE(3)", Eq. 15-19; docs/controllers.md, "Geometric SE(3)"), with
// the position integral of Goodarzi, Lee and Lee 2013 and its anti-windup. W is z up and
// the thrust is along +b3, so, per unit mass and per unit inertia:
//   F_d = m (-kx e_x - kv e_v - I + g e_z + a_d),   I = int(ki_v e_v + ki_x e_x) dt,
//   b3_d = F_d / |F_d|, R_d = attitude_for_thrust(F_d, psi_d), f = F_d . R e_z,
//   e_R = (R_d^T R - R^T R_d)^v / 2,  e_w = w - R^T R_d w_d,
//   M = J (-kR e_R - kw e_w) + w x J w - J (hat(w) R^T R_d w_d - R^T R_d w_d'),
// with e_x = p - p_d, e_v = v - v_d, and w_d, w_d' from the reference's jerk and snap
// (controllers/flatness.hpp). The attitude error then obeys e_w' = -kR e_R - kw e_w: per
// axis a second-order loop of natural frequency sqrt(kR). A pure function of (reference,
// measurement, state, config), like pd_step.

#include <Eigen/Core>

#include "quadsim/controllers/interface.hpp"
#include "quadsim/controllers/thrust_vector.hpp"
#include "quadsim/fields/fields.hpp"
#include "quadsim/models/airframe.hpp"

namespace quadsim {

struct Se3Gains {
  // The integrand is Goodarzi, Lee and Lee's e_v + c1 e_x (2013, Eq. 23), so
  // I' = ki_v e_v + ki_x e_x with ki_v = ki and ki_x = ki c1. Linearised at hover with the
  // attitude ideal, the position loop's poles are the roots of
  // s^3 + kv s^2 + (kx + ki_v) s + ki_x, and a step's zero is at -ki_x / kx. The defaults
  // put the poles at -1.5 and -2.4 +- 1.8 i (3 rad/s at damping 0.8) and the zero on the
  // real pole, so a step answers as the second-order pair alone (1.5 % overshoot) while a
  // steady force decays with all three.
  double position_kp_1_s2 = 9.0;    // kx / m [1/s^2]
  double velocity_kd_1_s = 6.3;     // kv / m [1/s]
  double position_ki_1_s3 = 13.5;   // ki_x / m [1/s^3]
  double velocity_ki_1_s2 = 7.2;    // ki_v / m [1/s^2]
  // s^2 + kw s + kR per axis: 14 rad/s at damping 0.8 in roll and pitch, 4 rad/s in yaw.
  double attitude_roll_pitch_kp_1_s2 = 196.0;  // kR / J [1/s^2]
  double attitude_yaw_kp_1_s2 = 16.0;
  double rate_roll_pitch_kd_1_s = 22.4;        // kw / J [1/s]
  double rate_yaw_kd_1_s = 6.4;
};

struct Se3Limits {
  // |e_x| is cut to this before the gains: the approach runs at about kx/kv times it.
  double position_error_max_m = 1.0;
  double integral_max_m_s2 = 4.0;  // |I| per axis, the integrator's clamp [m/s^2]
  ThrustLimits thrust;             // the tilt bound and thrust band, keys at this level
};

struct Se3Params {
  Se3Gains gains;
  Se3Limits limits;
  double mass_error = 0.0;  // the controller believes the mass is m (1 + mass_error) [-]
};
void describe(Binder& b, Se3Gains& g);
void describe(Binder& b, Se3Limits& l);
void describe(Binder& b, Se3Params& p);
// The thrust band, and the attitude loop faster than the position loop
// (sqrt(kR) at least 2 sqrt(kx + ki_v)). Throws ConfigError naming the field.
void validate(const Se3Params& p);

// What one run flies with: the gains and limits, and what the controller believes of the
// vehicle.
struct Se3Config {
  Se3Gains gains;
  Se3Limits limits;
  double mass_kg = 0.0;                                      // believed [kg]
  Eigen::Vector3d inertia_kg_m2 = Eigen::Vector3d::Ones();  // diag(Ixx, Iyy, Izz) [kg m^2]
  double gravity_m_s2 = 9.81;                                // [m/s^2]
  ThrustBand thrust;                                         // [N]
};
Se3Config se3_config(const Se3Params& p, const AirframeParams& airframe, double gravity_m_s2);

struct Se3State {
  Eigen::Vector3d position_integral_m_s2 = Eigen::Vector3d::Zero();  // I = int(ki_v e_v + ki_x e_x) dt, W [m/s^2]
};

// e_R = (R_d^T R - R^T R_d)^v / 2: for R = R_d exp(theta u^), sin(theta) u [-], B.
Eigen::Vector3d attitude_error(const Eigen::Matrix3d& R_WB, const Eigen::Matrix3d& R_WB_d);

// The commanded force F_d [N], W, cut to the thrust band, and the integrator's update:
// it integrates only while F_d is inside the band (conditional integration), so it does
// not wind up in a saturated manoeuvre, and is clamped per axis.
Eigen::Vector3d se3_force_W_N(const Reference& ref, const FlightMeasurement& meas, Se3State& state,
                              const Se3Config& c, double dt_s);

ControlInput se3_step(const Reference& ref, const FlightMeasurement& meas, Se3State& state, const Se3Config& config,
                      double dt_s, AttitudeCommand* commanded = nullptr);

}  // namespace quadsim
