#pragma once
// A cascaded PID with integral action, as a user of quadsim would write one: position PID
// with the set point's velocity fed forward (an acceleration set point), thrust with
// gravity feed-forward and tilt set points from it, then a PD on the attitude. Its parameters are typed fields, so a scenario sets them
// like any key (`controller: {type: pid, position_ki_1_s3: 0.5}`), validated with
// file:line:column messages.

#include <optional>
#include <quadsim/scenario/config/controller_registry.hpp>

namespace example {

struct PidParams {
  double position_kp_1_s2 = 4.0;    // a = kp e + ki int(e) + kd e'  [1/s^2]
  double position_ki_1_s3 = 1.0;    // [1/s^3]
  double position_kd_1_s = 4.0;     // on the velocity error v_ref - v [1/s]
  double max_feed_forward_m_s = 2.0; // the set point's velocity fed forward, at most (a step's is not) [m/s]
  double integral_limit_m_s2 = 4.0; // |ki int(e)| per axis, the anti-windup clamp [m/s^2]
  double tilt_max_rad = 0.5;        // bound on the commanded tilt [rad]
  double attitude_kp_1_s2 = 225.0;  // tau = I (kp (eta_d - eta) - kd w_B)  [1/s^2]
  double attitude_kd_1_s = 30.0;    // [1/s]
};

// The fields (found by quadsim next to the struct): key, unit, range, doc line.
void describe(quadsim::Binder& b, PidParams& p);

// What the fields' ranges cannot say; throws quadsim::ConfigError naming the field.
void validate(const PidParams& p);

class Pid final : public quadsim::Controller {
 public:
  Pid(const PidParams& params, const quadsim::ControllerContext& context);
  quadsim::Command update(const quadsim::ControllerInput& in) override;

 private:
  PidParams p_;
  quadsim::AirframeParams airframe_;
  double g_m_s2_;
  Eigen::Vector3d integral_W_ = Eigen::Vector3d::Zero();  // int(e) dt [m s]
  std::optional<Eigen::Vector3d> last_reference_W_;        // the set point a control tick ago [m]
};

}  // namespace example
