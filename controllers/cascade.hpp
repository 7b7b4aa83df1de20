#pragma once
// The cascade shared by the PD and the fuzzy controller (paper, Fig. 3 and Section 2.2):
//   outer x, y loops -> tilt set points (phi_d, theta_d), rotated by yaw (E11);
//   altitude loop    -> collective thrust with gravity feed-forward (E12);
//   attitude loops   -> body torques.
// Each controller supplies only its per-channel law; the wiring lives here once.

#include <Eigen/Core>

#include "quadsim/controllers/interface.hpp"
#include "quadsim/fields/fields.hpp"
#include "quadsim/models/mixer.hpp"

namespace quadsim {

// What the controller believes about the vehicle (may differ from the airframe, e.g.
// in the mass-error robustness runs). Set from the believed airframe by
// pd_config_from_design and load_fuzzy_config (scenario/config/config_files.hpp).
struct VehicleModel {
  double mass_kg = 0.0;        // m [kg]
  double gravity_m_s2 = 9.81;  // |g| [m/s^2]
};

struct CascadeLimits {
  double tilt_max_rad = 0.5;  // bound on |(phi_d, theta_d)| from the position loops [rad]
  double min_tilt_cos = 0.5;  // lower clamp on cos(phi) cos(theta) in the thrust compensation [-]
  friend bool operator==(const CascadeLimits&, const CascadeLimits&) = default;
};
void describe(Binder& b, CascadeLimits& l);

// The six feedback channels, in the order of Eq. (41).
enum class Channel { x, y, z, phi, theta, psi };

// Angle wrapped to (-pi, pi] [rad].
double wrap_angle(double a_rad);

// Maps the outer loops' outputs to tilt set points. u_x and u_y [rad] are the tilts that
// would accelerate the vehicle along +x_W and +y_W at psi = 0 (x'' ~ g u_x, y'' ~ g u_y).
// From Eq. (12) at small angles, x'' = g (theta c_psi + phi s_psi) and
// y'' = g (theta s_psi - phi c_psi), so theta_d = u_x c_psi + u_y s_psi and
// phi_d = u_x s_psi - u_y c_psi (phi_d = -u_y at psi = 0, E11). The pair is scaled down
// to norm tilt_max_rad if larger. Returns (phi_d, theta_d) [rad].
Eigen::Vector2d tilt_setpoint(double u_x_rad, double u_y_rad, double psi_rad, double tilt_max_rad);

// Collective thrust T [N] whose vertical component is m g + u_z: (m g + u_z)/(C_phi C_theta)
// (E12), with the cosine product clamped to >= min_tilt_cos.
double compensated_thrust_N(double u_z_N, const EulerAngles& eta, const VehicleModel& model,
                            const CascadeLimits& limits);

// The torques of a first-order body-rate loop: tau = I (w_des - w_B) / T + w_B x I w_B
// (Euler's equations: the rate error decays with time constant T). I = diag(inertia)
// [kg m^2], rates [rad/s], T [s]; returns [N m].
Eigen::Vector3d rate_loop_torque_Nm(const Eigen::Vector3d& inertia_kg_m2, const Eigen::Vector3d& w_B_rad_s,
                                    const Eigen::Vector3d& w_des_B_rad_s, double time_constant_s);

// The rotation still to make from R_WB to R_WB_d as a vector in B: 2 sign(q_e.w) vec(q_e)
// with q_e = q_WB^-1 q_WB_d, the shorter way round; about the error angle times its axis
// for small errors [rad].
Eigen::Vector3d attitude_error_B_rad(const Eigen::Matrix3d& R_WB, const Eigen::Matrix3d& R_WB_d);

// Euler-angle rates eta' = W_eta^{-1} w_B [rad/s], Eq. (4).
Eigen::Vector3d euler_rates_rad_s(const FlightMeasurement& meas);

// Whether a law reads its feedback_rate argument. The Euler-angle rates cost a sin, two
// cos and a tan per step; a law that ignores them (the paper's PD, Eq. 41) gets zeros.
enum class RateFeedback { used, unused };

// One cascade step. law(channel, error, feedback_rate) returns that channel's output:
//   x, y: tilt command u [rad];  z: vertical force correction u_z [N];
//   phi, theta, psi: torque [N m].
// error is set point minus measurement (angles wrapped); feedback_rate is the measured
// rate of the feedback signal (v_W for positions, eta' for angles). In attitude-direct
// mode eta_d comes from the reference; the x and y laws still run (their output unused)
// so that stateful laws stay current and a later switch back does not kick. `commanded`,
// if given, receives eta_d.
template <RateFeedback kRates, class Law>
ControlInput cascade_step(const Reference& ref, const FlightMeasurement& meas, const VehicleModel& model,
                          const CascadeLimits& limits, Law&& law, AttitudeCommand* commanded = nullptr) {
  const double u_x = law(Channel::x, ref.p_W.x() - meas.p_W.x(), meas.v_W.x());
  const double u_y = law(Channel::y, ref.p_W.y() - meas.p_W.y(), meas.v_W.y());
  EulerAngles eta_d = ref.eta_d;
  if (!ref.attitude_direct) {
    eta_d.head<2>() = tilt_setpoint(u_x, u_y, meas.eta.z(), limits.tilt_max_rad);
    eta_d.z() = ref.psi_rad;
  }
  const double u_z = law(Channel::z, ref.p_W.z() - meas.p_W.z(), meas.v_W.z());
  Eigen::Vector3d eta_rate = Eigen::Vector3d::Zero();
  if constexpr (kRates == RateFeedback::used) eta_rate = euler_rates_rad_s(meas);
  ControlInput U;
  U[0] = compensated_thrust_N(u_z, meas.eta, model, limits);
  U[1] = law(Channel::phi, wrap_angle(eta_d.x() - meas.eta.x()), eta_rate.x());
  U[2] = law(Channel::theta, wrap_angle(eta_d.y() - meas.eta.y()), eta_rate.y());
  U[3] = law(Channel::psi, wrap_angle(eta_d.z() - meas.eta.z()), eta_rate.z());
  if (commanded) commanded->eta_rad = eta_d;
  return U;
}

}  // namespace quadsim
