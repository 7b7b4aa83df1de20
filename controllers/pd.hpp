#pragma once
// The cascaded PD controller of Section 2.2 with six feedback signals (x, y, z, phi,
// theta, psi), Eq. (41), wired as in cascade.hpp. Derivatives are filtered derivatives of
// the error signals (Simulink's N-filter), not measured rates. The gains come from pole
// placement on the corrected hover-linear model (models/hover_linear.hpp, docs/controllers.md).

#include <array>

#include "quadsim/controllers/cascade.hpp"
#include "quadsim/controllers/filtered_derivative.hpp"
#include "quadsim/controllers/interface.hpp"
#include "quadsim/models/airframe.hpp"

namespace quadsim {

// u = kp e + kd e'. Units per channel: x, y [rad/m], [rad s/m]; z [N/m], [N s/m];
// phi, theta, psi [N m/rad], [N m s/rad].
// e' is the N-filtered derivative of e; each loop has its own N, as each Simulink PID
// block does: the position loops need a low N against sensor noise, the attitude loops a
// high one for phase margin.
struct PdGains {
  double kp = 0.0;
  double kd = 0.0;
  double derivative_filter_rad_s = 100.0;  // N of D(s) = N s/(s + N) [rad/s]
};

struct PdConfig {
  PdGains x, y, z, phi, theta, psi;
  CascadeLimits limits;
  VehicleModel model;
};

struct PdState {
  FilteredDerivative x, y, z, phi, theta, psi;  // one filter per error signal
};

// A loop of the hover-linear model: J y'' + c y' = beta u.
//   attitude  J = I_axis, c = 0,   beta = 1   (phi'' = U2/Ixx, ...)
//   altitude  J = m,      c = D_z, beta = 1   (m z'' = U1 - m g - D_z z', with feed-forward)
//   position  J = 1,      c = D/m, beta = g   (x'' = g theta - (D_x/m) x', theta = u_x)
struct SecondOrderPlant {
  double J = 1.0;
  double c = 0.0;
  double beta = 1.0;
};

// One loop's design: closed-loop poles -slow and -fast [rad/s] under u = kp e + kd e',
// and the derivative filter's N [rad/s].
struct LoopDesign {
  std::array<double, 2> poles_rad_s{1.0, 1.0};  // [slow, fast], slow <= fast [rad/s]
  double derivative_filter_rad_s = 100.0;
  double slow_rad_s() const { return poles_rad_s[0]; }
  double fast_rad_s() const { return poles_rad_s[1]; }
  friend bool operator==(const LoopDesign&, const LoopDesign&) = default;
};

struct PdLoops {
  LoopDesign x, y, z, phi, theta, psi;
  friend bool operator==(const PdLoops&, const PdLoops&) = default;
};

// What a PD is designed from (assets/rules/pd.yaml): the gains follow for an airframe.
struct PdDesign {
  PdLoops loops;
  CascadeLimits limits;
  friend bool operator==(const PdDesign&, const PdDesign&) = default;
};

// The fields, their units and ranges (fields/fields.hpp).
void describe(Binder& b, LoopDesign& l);
void describe(Binder& b, PdLoops& l);
void describe(Binder& b, PdDesign& d);

// What the fields' ranges cannot say: slow <= fast. Throws ConfigError naming the field
// (relative to the design).
void validate(const PdDesign& design);

// Gains placing the roots of J s^2 + (c + beta kd) s + beta kp at -slow and -fast:
// kp = J slow fast / beta, kd = (J (slow + fast) - c) / beta.
PdGains pd_gains_from_poles(const SecondOrderPlant& plant, const LoopDesign& loop);

// The gains of every loop for this airframe (its mass becomes the controller's model).
PdConfig pd_config_from_design(const PdDesign& design, const AirframeParams& airframe, double gravity_m_s2);

// U = [T, tau_phi, tau_theta, tau_psi] for the reference at this instant. dt_s is the
// time since the previous call (the control period). `commanded`, if given, receives the
// outer loops' attitude set point.
ControlInput pd_step(const Reference& ref, const FlightMeasurement& meas, PdState& state, const PdConfig& config,
                     double dt_s, AttitudeCommand* commanded = nullptr);

}  // namespace quadsim
