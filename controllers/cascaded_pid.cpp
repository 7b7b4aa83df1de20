#include "quadsim/controllers/cascaded_pid.hpp"

#include <algorithm>
#include <cmath>
#include <Eigen/Geometry>

#include "quadsim/controllers/cascade.hpp"
#include "quadsim/models/rigid_body.hpp"

namespace quadsim {

namespace {

Eigen::Vector3d clamp_each(const Eigen::Vector3d& v, double bound) { return v.cwiseMax(-bound).cwiseMin(bound); }

// The velocity set point of the position loop, bounded horizontally and vertically [m/s], W.
Eigen::Vector3d velocity_setpoint_m_s(const Eigen::Vector3d& e_p_W, const CascadedPidConfig& c) {
  const CascadedPidGains& g = c.gains;
  Eigen::Vector3d v(g.position_xy_kp_1_s * e_p_W.x(), g.position_xy_kp_1_s * e_p_W.y(), g.position_z_kp_1_s * e_p_W.z());
  const double xy = v.head<2>().norm();
  if (xy > c.limits.velocity_xy_max_m_s) v.head<2>() *= c.limits.velocity_xy_max_m_s / xy;
  v.z() = std::clamp(v.z(), -c.limits.velocity_down_max_m_s, c.limits.velocity_up_max_m_s);
  return v;
}

// The rate loop's torque: alpha = kp e_w + ki int(e_w) - kd dw/dt per unit inertia, and
// Euler's gyroscopic term w x I w, so that the loop sees a pure integrator per axis
// (tau = I w' + w x I w) [N m], B.
Eigen::Vector3d rate_loop_Nm(const Eigen::Vector3d& w_sp_B, const Eigen::Vector3d& w_B, CascadedPidState& s,
                             const CascadedPidConfig& c, double dt_s) {
  const CascadedPidGains& g = c.gains;
  const Eigen::Vector3d kp(g.rate_roll_pitch_kp_1_s, g.rate_roll_pitch_kp_1_s, g.rate_yaw_kp_1_s);
  const Eigen::Vector3d ki(g.rate_roll_pitch_ki_1_s2, g.rate_roll_pitch_ki_1_s2, g.rate_yaw_ki_1_s2);
  const Eigen::Vector3d e_w = w_sp_B - w_B;
  s.rate_integral_rad_s2 = clamp_each(s.rate_integral_rad_s2 + ki.cwiseProduct(e_w) * dt_s, c.limits.rate_integral_max_rad_s2);
  const double N = g.rate_derivative_filter_rad_s;
  const Eigen::Vector3d dw(filtered_derivative(s.p, w_B.x(), N, dt_s), filtered_derivative(s.q, w_B.y(), N, dt_s),
                           filtered_derivative(s.r, w_B.z(), N, dt_s));
  Eigen::Vector3d alpha = kp.cwiseProduct(e_w) + s.rate_integral_rad_s2;
  alpha.head<2>() -= g.rate_roll_pitch_kd * dw.head<2>();
  const Eigen::Vector3d Iw = c.inertia_kg_m2.cwiseProduct(w_B);
  return c.inertia_kg_m2.cwiseProduct(alpha) + w_B.cross(Iw);
}

}  // namespace

void describe(Binder& b, CascadedPidGains& g) {
  b(g.position_xy_kp_1_s, {"position_xy_kp_1_s", "1/s", kPositive, "horizontal position error to velocity set point"});
  b(g.position_z_kp_1_s, {"position_z_kp_1_s", "1/s", kPositive, "vertical position error to velocity set point"});
  b(g.velocity_xy_kp_1_s, {"velocity_xy_kp_1_s", "1/s", kPositive, "horizontal velocity error to acceleration"});
  b(g.velocity_xy_ki_1_s2, {"velocity_xy_ki_1_s2", "1/s^2", kNonNegative, "its integral to acceleration (0: no integral)"});
  b(g.velocity_xy_kd, {"velocity_xy_kd", "-", kNonNegative, "the velocity's filtered derivative to acceleration"});
  b(g.velocity_z_kp_1_s, {"velocity_z_kp_1_s", "1/s", kPositive, "vertical velocity error to acceleration"});
  b(g.velocity_z_ki_1_s2, {"velocity_z_ki_1_s2", "1/s^2", kNonNegative, "its integral to acceleration"});
  b(g.velocity_z_kd, {"velocity_z_kd", "-", kNonNegative, "the vertical velocity's filtered derivative to acceleration"});
  b(g.velocity_derivative_filter_rad_s,
    {"velocity_derivative_filter_rad_s", "rad/s", kPositive, "N of the velocity D terms' filter N s / (s + N)"});
  b(g.attitude_roll_pitch_kp_1_s,
    {"attitude_roll_pitch_kp_1_s", "1/s", kPositive, "roll and pitch attitude error to body-rate set point"});
  b(g.attitude_yaw_kp_1_s, {"attitude_yaw_kp_1_s", "1/s", kPositive, "yaw error to yaw-rate set point"});
  b(g.rate_roll_pitch_kp_1_s, {"rate_roll_pitch_kp_1_s", "1/s", kPositive, "roll and pitch rate error to angular acceleration"});
  b(g.rate_roll_pitch_ki_1_s2, {"rate_roll_pitch_ki_1_s2", "1/s^2", kNonNegative, "its integral to angular acceleration"});
  b(g.rate_roll_pitch_kd, {"rate_roll_pitch_kd", "-", kNonNegative, "the rates' filtered derivative to angular acceleration"});
  b(g.rate_yaw_kp_1_s, {"rate_yaw_kp_1_s", "1/s", kPositive, "yaw rate error to angular acceleration"});
  b(g.rate_yaw_ki_1_s2, {"rate_yaw_ki_1_s2", "1/s^2", kNonNegative, "its integral to angular acceleration"});
  b(g.rate_derivative_filter_rad_s,
    {"rate_derivative_filter_rad_s", "rad/s", kPositive, "N of the rate D term's filter N s / (s + N)"});
}

void describe(Binder& b, CascadedPidLimits& l) {
  b(l.velocity_xy_max_m_s, {"velocity_xy_max_m_s", "m/s", kPositive, "bound on the horizontal velocity set point"});
  b(l.velocity_up_max_m_s, {"velocity_up_max_m_s", "m/s", kPositive, "bound on the climb rate set point"});
  b(l.velocity_down_max_m_s, {"velocity_down_max_m_s", "m/s", kPositive, "bound on the descent rate set point"});
  b(l.velocity_integral_max_m_s2,
    {"velocity_integral_max_m_s2", "m/s^2", kNonNegative, "anti-windup: the velocity integral's bound per axis"});
  b(l.rate_integral_max_rad_s2,
    {"rate_integral_max_rad_s2", "rad/s^2", kNonNegative, "anti-windup: the rate integral's bound per axis"});
  describe_thrust_limits(b, l.thrust);
  b(l.rate_xy_max_rad_s, {"rate_xy_max_rad_s", "rad/s", kPositive, "bound on the roll and pitch rate set points"});
  b(l.rate_yaw_max_rad_s, {"rate_yaw_max_rad_s", "rad/s", kPositive, "bound on the yaw rate set point"});
}

void describe(Binder& b, CascadedPidParams& p) {
  b(p.gains, {"gains", "-", kAny, "the loops' gains (docs/controllers.md, \"Cascaded PID\")"});
  b(p.limits, {"limits", "-", kAny, "the set points' bounds, the integrators' clamps, the thrust band"});
  b(p.mass_error, {"mass_error", "-", {-1.0, kInf, true}, "the controller believes the mass is m (1 + mass_error)"});
}

void validate(const CascadedPidParams& p) {
  const CascadedPidGains& g = p.gains;
  validate(p.limits.thrust);
  // Each loop must be faster than the one it serves, or the cascade's separation fails.
  const auto faster = [](double inner, double outer, const char* group, const char* inner_key, const char* outer_key) {
    if (inner < 2.0 * outer) {
      throw ConfigError(FieldPath() / "gains" / inner_key,
                        std::string("must be at least 2 ") + group + "." + outer_key + " (the inner loop is the faster)");
    }
  };
  faster(g.velocity_xy_kp_1_s, g.position_xy_kp_1_s, "gains", "velocity_xy_kp_1_s", "position_xy_kp_1_s");
  faster(g.velocity_z_kp_1_s, g.position_z_kp_1_s, "gains", "velocity_z_kp_1_s", "position_z_kp_1_s");
  faster(g.rate_roll_pitch_kp_1_s, g.attitude_roll_pitch_kp_1_s, "gains", "rate_roll_pitch_kp_1_s",
         "attitude_roll_pitch_kp_1_s");
  faster(g.rate_yaw_kp_1_s, g.attitude_yaw_kp_1_s, "gains", "rate_yaw_kp_1_s", "attitude_yaw_kp_1_s");
}

CascadedPidConfig cascaded_pid_config(const CascadedPidParams& p, const AirframeParams& airframe, double gravity_m_s2) {
  CascadedPidConfig c;
  c.gains = p.gains;
  c.limits = p.limits;
  c.mass_kg = airframe.mass_kg * (1.0 + p.mass_error);
  c.inertia_kg_m2 = airframe.inertia_kg_m2;
  c.gravity_m_s2 = gravity_m_s2;
  c.thrust = thrust_band(p.limits.thrust, airframe);
  return c;
}

Eigen::Vector3d velocity_loop_m_s2(const Eigen::Vector3d& e_v_W, const Eigen::Vector3d& dv_W_m_s2,
                                   CascadedPidState& s, const CascadedPidConfig& c, double dt_s,
                                   const Eigen::Vector3d& a_ff_W) {
  const CascadedPidGains& g = c.gains;
  const Eigen::Vector3d kp(g.velocity_xy_kp_1_s, g.velocity_xy_kp_1_s, g.velocity_z_kp_1_s);
  const Eigen::Vector3d ki(g.velocity_xy_ki_1_s2, g.velocity_xy_ki_1_s2, g.velocity_z_ki_1_s2);
  const Eigen::Vector3d kd(g.velocity_xy_kd, g.velocity_xy_kd, g.velocity_z_kd);
  const Eigen::Vector3d a_unbounded =
      a_ff_W + kp.cwiseProduct(e_v_W) + s.velocity_integral_m_s2 - kd.cwiseProduct(dv_W_m_s2);
  // What the thrust's bounds let through, as an acceleration: the rest is fed back into
  // the integrator (back-calculation, gain 1/kp), so it does not wind up while saturated.
  const Eigen::Vector3d a_bounded = bounded_thrust_W_N(a_unbounded, c) / c.mass_kg - Eigen::Vector3d(0, 0, c.gravity_m_s2);
  const Eigen::Vector3d cut = (a_unbounded - a_bounded).cwiseQuotient(kp);
  s.velocity_integral_m_s2 =
      clamp_each(s.velocity_integral_m_s2 + ki.cwiseProduct(e_v_W - cut) * dt_s, c.limits.velocity_integral_max_m_s2);
  return a_bounded;
}

Eigen::Vector3d bounded_thrust_W_N(const Eigen::Vector3d& a_sp_W_m_s2, const CascadedPidConfig& c) {
  return clamp_thrust_W_N(c.mass_kg * (a_sp_W_m_s2 + Eigen::Vector3d(0, 0, c.gravity_m_s2)), c.thrust);
}

Eigen::Vector3d attitude_rate_setpoint_rad_s(const Eigen::Matrix3d& R_WB, const Eigen::Matrix3d& R_WB_d,
                                             const CascadedPidConfig& c) {
  const CascadedPidGains& g = c.gains;
  const Eigen::Vector3d kp(g.attitude_roll_pitch_kp_1_s, g.attitude_roll_pitch_kp_1_s, g.attitude_yaw_kp_1_s);
  Eigen::Vector3d w = kp.cwiseProduct(attitude_error_B_rad(R_WB, R_WB_d));
  w.head<2>() = clamp_each(Eigen::Vector3d(w.x(), w.y(), 0.0), c.limits.rate_xy_max_rad_s).head<2>();
  w.z() = std::clamp(w.z(), -c.limits.rate_yaw_max_rad_s, c.limits.rate_yaw_max_rad_s);
  return w;
}

ControlInput cascaded_pid_step(const Reference& ref, const FlightMeasurement& meas, CascadedPidState& s,
                               const CascadedPidConfig& c, double dt_s, AttitudeCommand* commanded) {
  const double N = c.gains.velocity_derivative_filter_rad_s;
  const Eigen::Vector3d dv(filtered_derivative(s.vx, meas.v_W.x(), N, dt_s), filtered_derivative(s.vy, meas.v_W.y(), N, dt_s),
                           filtered_derivative(s.vz, meas.v_W.z(), N, dt_s));
  // The reference's own velocity and acceleration fed forward (zero but on a smooth trajectory).
  const Eigen::Vector3d e_v = velocity_setpoint_m_s(ref.p_W - meas.p_W, c) + ref.v_W - meas.v_W;
  const Eigen::Vector3d a_sp = velocity_loop_m_s2(e_v, dv, s, c, dt_s, ref.a_W);
  const Eigen::Vector3d F_W = bounded_thrust_W_N(a_sp, c);
  const Eigen::Matrix3d R_WB = rotation_from_euler(meas.eta);
  const Eigen::Matrix3d R_WB_d = commanded_attitude(ref, F_W);
  const double thrust_N = collective_thrust_N(ref, F_W, R_WB, c.thrust);
  const Eigen::Vector3d w_sp = attitude_rate_setpoint_rad_s(R_WB, R_WB_d, c);
  const Eigen::Vector3d tau_B = rate_loop_Nm(w_sp, meas.w_B, s, c, dt_s);
  if (commanded) commanded->eta_rad = euler_from_rotation(R_WB_d);
  return ControlInput(thrust_N, tau_B.x(), tau_B.y(), tau_B.z());
}

}  // namespace quadsim
