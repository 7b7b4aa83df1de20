#pragma once
// Identification of an airframe's parameters from a flight log (docs/fit.md). Pure
// functions of the log and a base airframe:
//   - the rigid body's parameters (thrust and torque coefficients, inertia, drag, rotor
//     drag) by weighted Gauss-Newton on the equation error of the Newton-Euler model
//     (models/newton_euler.hpp): over disjoint windows of the log, the measured change of
//     v_W and w_B against the model's derivative integrated by the trapezoid rule, with
//     the logged rotor speeds. The measured change is on the left-hand side, so the noise
//     of the logged velocities and rates does not bias the estimate;
//   - then a nonlinear refinement of the same parameters: weighted Gauss-Newton on the
//     simulation error over short disjoint windows (position and attitude at each
//     window's end, Newton-Euler integrated from its first logged state);
//   - the motor's spin-up and spin-down time constants from its first-order lag,
//     w_k - c_k = a (w_{k-1} - c_k), a = exp(-h / tau), by instrumental variables (the row
//     before, w_{k-2} - c_k), so the noise of the logged speeds does not bias it either;
//   - a model's prediction error over windows of a log: the rigid body integrated from
//     each window's first logged state with the logged rotor speeds.
// A log of ESC throttles and battery voltages instead of rotor speeds is flown through the
// airframe's own electric motor model (with_rotor_speeds): every evaluation of a model
// reconstructs the rotor speeds with that model's parameters, so the motor's time
// constants are then fitted with the rigid body's.
// The air is still and the vehicle out of ground effect (the log's rows in contact are
// left out); the mass, the arm and the layout are the base's.

#include <array>
#include <functional>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "quadsim/models/airframe.hpp"
#include "quadsim/models/mixer.hpp"
#include "quadsim/models/rigid_body.hpp"

namespace quadsim::identification {

// One logged instant.
struct LogSample {
  double t_s = 0.0;
  RigidBodyState state;                       // p_W, v_W, q_WB, w_B
  RotorVector w_rad_s = RotorVector::Zero();  // rotor speeds; NaN in a log of throttles [rad/s]
  // The speed commands the motors followed over the interval that ends here (quadsim's
  // telemetry.csv w1_cmd..w4_cmd); NaN where the log has none [rad/s]
  RotorVector w_cmd_rad_s = RotorVector::Constant(std::numeric_limits<double>::quiet_NaN());
  // A log of throttles: the ESCs' throttles over the interval that ends here, and the
  // battery's loaded voltage at this row, which the ESCs apply over the next; NaN in a log
  // of rotor speeds [-], [V]
  RotorVector throttle = RotorVector::Constant(std::numeric_limits<double>::quiet_NaN());
  double supply_V = std::numeric_limits<double>::quiet_NaN();
  bool in_contact = false;  // touching the ground or an obstacle: left out of the fit
};

// Whether the samples log throttles and voltages and no rotor speeds.
bool logs_throttle(std::span<const LogSample> samples);

// The samples with the rotor speeds airframe `a` (its motor.electric and lag) flies from
// their throttles: at row k the target is the speed that holds steady at the voltage
// u_k V_{k-1} (steady_speed_rad_s, 0 below the idle throttle), and the speed approaches it
// by the first-order lag over the interval (spin-up or spin-down); the first row steady at
// the first interval's target.
// This inverts quadsim's own ESC (models/motor.hpp) exactly for a log at its physics rate.
std::vector<LogSample> with_rotor_speeds(const AirframeParams& a, std::span<const LogSample> samples);

// What `quadsim fit --fit` can estimate; each is one or more airframe fields.
enum class FitParameter { k_thrust, k_torque, inertia, drag, rotor_drag, motor_time_constant };
}  // namespace quadsim::identification

namespace quadsim {
template <>
struct EnumNames<identification::FitParameter> {
  static constexpr std::array<std::string_view, 6> names{"k_thrust", "k_torque",   "inertia",
                                                         "drag",     "rotor_drag", "motor_time_constant"};
};
}  // namespace quadsim

namespace quadsim::identification {

// The fit cannot be made from this log as asked (too few rows, parameters the log cannot
// tell apart, no convergence, a non-physical result): its message says which and why.
class FitError : public std::runtime_error {
 public:
  using runtime_error::runtime_error;
};

// The fit was stopped by FitSettings::stopped (a signal): nothing was estimated.
class FitStopped : public std::runtime_error {
 public:
  using runtime_error::runtime_error;
};

struct FitSettings {
  std::vector<FitParameter> fit;
  double gravity_m_s2 = 9.81;  // g, along -z_W [m/s^2]
  double window_s = 0.1;       // the equation error's windows: their length [s]
  // The refinement's windows: their length; 0, the default: no refinement. Each window
  // starts from a logged, noisy state, so on logs with state noise the refinement's
  // estimates scatter more than the equation error's (docs/fit.md measures it) [s]
  double refine_window_s = 0.0;
  // Polled before each evaluation of the model over the log; true stops the fit with
  // FitStopped. None: never stopped.
  std::function<bool()> stopped = nullptr;
};

// One airframe field's estimate.
struct FittedValue {
  std::string key;          // the airframe's key, "inertia_kg_m2[2]", "motor.time_constant_s"
  double base = 0.0;        // the base airframe's value
  double equation_error = 0.0;  // the first stage's estimate (the motor lag's only)
  double fitted = 0.0;      // the estimate: the refinement's if refined
  double std_error = 0.0;   // its standard error, from the residuals
};

// One Gauss-Newton stage (none without rigid-body parameters: all zero).
struct FitStage {
  int iterations = 0;
  std::size_t windows = 0;
  std::array<double, 6> residual_rms{};  // each of the six rows' RMS at the stage's estimate
};

struct FitResult {
  AirframeParams fitted;  // the base with the estimates in place, validated
  std::vector<FittedValue> values;
  FitStage equation_error;  // rows: a_W [m/s^2], dw_B/dt [rad/s^2]
  FitStage refinement;      // rows: p_W [m], the attitude's rotation vector [rad]; none if not refined
  std::size_t motor_rows = 0;  // the motor lag's rows (rotors times rows)
};

// Fits `settings.fit` from the samples (times increasing). Throws FitError, and
// FitStopped when settings.stopped says so.
FitResult fit(const AirframeParams& base, std::span<const LogSample> samples, const FitSettings& settings);

// One window's prediction error at its end.
struct WindowError {
  double t0_s = 0.0;        // the window's first logged time [s]
  double position_m = 0.0;  // |p_predicted - p_logged| [m]
  double attitude_deg = 0.0;  // the rotation angle from the logged attitude to the predicted [deg]
};

struct PredictionError {
  double window_s = 0.0;  // [s]
  std::vector<WindowError> windows;
  double position_rms_m = 0.0, position_max_m = 0.0;
  double attitude_rms_deg = 0.0, attitude_max_deg = 0.0;
};

// The prediction error over back-to-back windows of window_s from the first row at or
// after from_s (the last one left out if shorter), windows with a row in contact skipped.
// Each window integrates Newton-Euler (RK4, one step per logged interval, the rotor speeds
// linear over it) from its first logged state. A log of throttles is flown through the
// airframe's motors from its first row, so the windows start with its rotors' own speeds.
// Throws FitError if no window fits.
PredictionError prediction_error(const AirframeParams& params, std::span<const LogSample> samples, double from_s,
                                 double window_s, double gravity_m_s2);

}  // namespace quadsim::identification
