#pragma once
// Tracking metrics from a run's time series (docs/controllers.md gives the definitions).
// Samples need not be uniform; integrals use the trapezoidal rule. A metric that is not
// reached (no rise, never settles) is +infinity, so that "<= limit" checks fail.

#include <span>

#include "models/mixer.hpp"

namespace quadsim {

// Step response of `actual` to a step in `reference` (the first sample where the
// reference leaves its initial value is the step time t_step).
struct StepMetrics {
  double t_step_s;            // time of the step [s]
  double rise_time_s;         // first 90 % crossing minus first 10 % crossing [s]
  double settling_time_s;     // after t_step, from when |y - r_final| stays within the band [s]
  double overshoot_percent;   // max over t >= t_step of (y - r_final)/(r_final - r_initial), x 100, >= 0
  double steady_state_error;  // mean |r - y| over the last second of the series
};

StepMetrics step_metrics(std::span<const double> t_s, std::span<const double> reference, std::span<const double> actual,
                         double settling_band = 0.02);

// Tracking error e = r - y over [t_begin, t_end].
struct TrackingMetrics {
  double rms_error;  // sqrt( (1/T) integral e^2 dt )
  double max_error;  // max |e|
};

TrackingMetrics tracking_metrics(std::span<const double> t_s, std::span<const double> reference,
                                 std::span<const double> actual, double t_begin_s, double t_end_s);

// Control effort over [t_begin, t_end] relative to hover U_hover = [m g, 0, 0, 0]:
// RMS of the thrust deviation T - m g [N] and of the torque norm |tau| [N m].
struct ControlEffort {
  double thrust_rms_N;
  double torque_rms_Nm;
};

ControlEffort control_effort(std::span<const double> t_s, std::span<const ControlInput> U, double hover_thrust_N,
                             double t_begin_s, double t_end_s);

// Mean |r - y| over the samples with t >= t_end - window (the last window seconds).
double steady_state_error(std::span<const double> t_s, std::span<const double> reference,
                          std::span<const double> actual, double window_s = 1.0);

}  // namespace quadsim
