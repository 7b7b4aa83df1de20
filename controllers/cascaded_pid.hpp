#pragma once
// A cascaded PID in the structure of PX4's multicopter controllers (docs/controllers.md,
// "Cascaded PID"): P on position -> velocity set point; PID on velocity with anti-windup
// -> acceleration set point, with gravity fed forward, the tilt and thrust bounded; the
// attitude that points the thrust there at the set yaw, by a P on the quaternion error
// -> body-rate set point; PID on body rate with a filtered D term -> body torques. The
// integral on the velocity error holds position against a steady force (wind, a wrong
// mass), which the paper's PD and fuzzy controllers cannot. A pure function of
// (reference, measurement, state, config), like pd_step.

#include <Eigen/Core>

#include "quadsim/controllers/filtered_derivative.hpp"
#include "quadsim/controllers/interface.hpp"
#include "quadsim/controllers/thrust_vector.hpp"
#include "quadsim/fields/fields.hpp"
#include "quadsim/models/airframe.hpp"

namespace quadsim {

// The gains, per loop: a horizontal (x, y) and a vertical one for position and velocity,
// roll/pitch and yaw for attitude and rate. Accelerations are per unit mass and angular
// accelerations per unit inertia, so the gains are the airframe's bandwidths.
struct CascadedPidGains {
  double position_xy_kp_1_s = 1.0;  // v_sp = kp (p_ref - p)  [1/s]
  double position_z_kp_1_s = 1.0;
  double velocity_xy_kp_1_s = 4.0;   // a_sp = kp e_v + ki int(e_v) - kd dv/dt  [1/s]
  double velocity_xy_ki_1_s2 = 2.0;  // [1/s^2]
  double velocity_xy_kd = 0.0;       // on the measured velocity's filtered derivative [-]
  double velocity_z_kp_1_s = 4.0;
  double velocity_z_ki_1_s2 = 2.0;
  double velocity_z_kd = 0.0;
  double velocity_derivative_filter_rad_s = 20.0;  // N of the velocity's D term [rad/s]
  double attitude_roll_pitch_kp_1_s = 8.0;         // w_sp = kp 2 vec(q_e)  [1/s]
  double attitude_yaw_kp_1_s = 4.0;
  double rate_roll_pitch_kp_1_s = 25.0;   // alpha = kp e_w + ki int(e_w) - kd dw/dt  [1/s]
  double rate_roll_pitch_ki_1_s2 = 5.0;   // [1/s^2]
  double rate_roll_pitch_kd = 0.0;        // [-]
  double rate_yaw_kp_1_s = 10.0;
  double rate_yaw_ki_1_s2 = 2.0;
  double rate_derivative_filter_rad_s = 100.0;  // N of the rate's D term [rad/s]
};

struct CascadedPidLimits {
  double velocity_xy_max_m_s = 5.0;       // |v_sp| horizontally [m/s]
  double velocity_up_max_m_s = 3.0;       // climb [m/s]
  double velocity_down_max_m_s = 1.5;     // descent [m/s]
  double velocity_integral_max_m_s2 = 5.0;  // |ki int(e_v)| per axis, the integrator's clamp [m/s^2]
  double rate_integral_max_rad_s2 = 20.0;   // |ki int(e_w)| per axis [rad/s^2]
  ThrustLimits thrust;                    // the tilt bound and thrust band, keys at this level
  double rate_xy_max_rad_s = 3.5;         // |w_sp| roll and pitch [rad/s]
  double rate_yaw_max_rad_s = 2.0;        // [rad/s]
};

struct CascadedPidParams {
  CascadedPidGains gains;
  CascadedPidLimits limits;
  double mass_error = 0.0;  // the controller believes the mass is m (1 + mass_error) [-]
};
void describe(Binder& b, CascadedPidGains& g);
void describe(Binder& b, CascadedPidLimits& l);
void describe(Binder& b, CascadedPidParams& p);
// Across fields: the thrust band and the loops' order (each inner loop faster than the
// one it serves). Throws ConfigError naming the field.
void validate(const CascadedPidParams& p);

// What one run flies with: the gains and limits, and what the controller believes of the
// vehicle.
struct CascadedPidConfig {
  CascadedPidGains gains;
  CascadedPidLimits limits;
  double mass_kg = 0.0;                                        // believed [kg]
  Eigen::Vector3d inertia_kg_m2 = Eigen::Vector3d::Ones();    // diag(Ixx, Iyy, Izz) [kg m^2]
  double gravity_m_s2 = 9.81;                                  // [m/s^2]
  ThrustBand thrust;                                           // [N]
};
CascadedPidConfig cascaded_pid_config(const CascadedPidParams& p, const AirframeParams& airframe, double gravity_m_s2);

struct CascadedPidState {
  Eigen::Vector3d velocity_integral_m_s2 = Eigen::Vector3d::Zero();  // ki int(e_v), W [m/s^2]
  Eigen::Vector3d rate_integral_rad_s2 = Eigen::Vector3d::Zero();    // ki int(e_w), B [rad/s^2]
  FilteredDerivative vx, vy, vz, p, q, r;                            // the D terms' filters
};

// The velocity loop's acceleration set point (with the reference's acceleration a_ff_W
// fed forward), bounded, and the integrator's update with back-calculation anti-windup
// (the part of the command the bounds cut off is fed back, so the integral stops growing
// while saturated). e_v_W [m/s], dv_W the velocity's derivative [m/s^2]; returns [m/s^2], W.
Eigen::Vector3d velocity_loop_m_s2(const Eigen::Vector3d& e_v_W, const Eigen::Vector3d& dv_W_m_s2,
                                   CascadedPidState& state, const CascadedPidConfig& c, double dt_s,
                                   const Eigen::Vector3d& a_ff_W = Eigen::Vector3d::Zero());

// The thrust vector F_W = m (a_sp + g e_z) cut to the band (clamp_thrust_W_N) [N], W.
Eigen::Vector3d bounded_thrust_W_N(const Eigen::Vector3d& a_sp_W_m_s2, const CascadedPidConfig& c);

// The body-rate set point of a P on the quaternion error q_e = q_WB^-1 q_WB_d:
// w_sp = kp 2 sign(q_e.w) vec(q_e) (about kp times the error angle for small errors),
// bounded per axis [rad/s], B.
Eigen::Vector3d attitude_rate_setpoint_rad_s(const Eigen::Matrix3d& R_WB, const Eigen::Matrix3d& R_WB_d,
                                             const CascadedPidConfig& c);

ControlInput cascaded_pid_step(const Reference& ref, const FlightMeasurement& meas, CascadedPidState& state,
                               const CascadedPidConfig& config, double dt_s, AttitudeCommand* commanded = nullptr);

}  // namespace quadsim
