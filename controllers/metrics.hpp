#pragma once
// Tracking metrics of a run's time series (docs/controllers.md gives the definitions).
// Samples need not be uniform; integrals use the trapezoidal rule. A metric that is not
// reached (no rise, never settles) is +infinity, so that "<= limit" checks fail.
//
// Each metric is an accumulator fed one sample at a time in time order, holding O(1)
// state (the steady-state error: the samples of one window), so that a run of any length
// is measured as it goes. The span functions below feed a whole series to the same
// accumulators: both give the same bits.

#include <cstddef>
#include <deque>
#include <optional>
#include <span>

#include "quadsim/models/mixer.hpp"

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

// Tracking error e = r - y over [t_begin, t_end].
struct TrackingMetrics {
  double rms_error;  // sqrt( (1/T) integral e^2 dt )
  double max_error;  // max |e|
};

// Control effort over [t_begin, t_end] relative to hover U_hover = [m g, 0, 0, 0]:
// RMS of the thrust deviation T - m g [N] and of the torque norm |tau| [N m].
struct ControlEffort {
  double thrust_rms_N;
  double torque_rms_Nm;
};

// (1/T) integral f dt over [t_begin, t_end], trapezoidal: an interval between two
// consecutive samples counts when both of its ends lie in the window.
class TimeMean {
 public:
  TimeMean(double t_begin_s, double t_end_s) : t_begin_s_(t_begin_s), t_end_s_(t_end_s) {}
  void add(double t_s, double value);
  // Throws std::invalid_argument("metrics: empty time window") if no interval counted.
  double mean() const;

 private:
  double t_begin_s_, t_end_s_;
  bool has_previous_ = false;
  double previous_t_s_ = 0.0, previous_value_ = 0.0;
  double integral_ = 0.0, duration_s_ = 0.0;
};

// Mean |r - y| over the samples with t >= t_last - window (the last window seconds).
// Holds the samples of one window.
class SteadyStateError {
 public:
  explicit SteadyStateError(double window_s = 1.0) : window_s_(window_s) {}
  void add(double t_s, double reference, double actual);
  double value() const;  // throws std::invalid_argument("metrics: need at least two samples")
  std::size_t samples() const { return samples_; }

 private:
  struct Sample {
    double t_s, abs_error;
  };
  double window_s_;
  std::deque<Sample> window_;
  std::size_t samples_ = 0;
};

class TrackingAccumulator {
 public:
  TrackingAccumulator(double t_begin_s, double t_end_s);
  void add(double t_s, double reference, double actual);
  TrackingMetrics result() const;  // throws std::invalid_argument (too few samples, empty window)

 private:
  double t_begin_s_, t_end_s_;
  TimeMean squared_error_;
  double max_error_ = 0.0;
  std::size_t samples_ = 0;
};

// The step response against a reference whose initial value is the first sample's and
// whose final value, r_final, is known before the samples come: step_metrics takes the
// last sample's, a run its reference's final value (scenario/run/monitors.hpp).
class StepAccumulator {
 public:
  explicit StepAccumulator(double r_final, double settling_band = 0.02);
  void add(double t_s, double reference, double actual);
  // Throws std::invalid_argument if the reference has no step (r_final equals the
  // initial value, or no sample left it) or there are fewer than two samples.
  StepMetrics result() const;
  // When the reference left its initial value, once it has.
  std::optional<double> step_time_s() const;

 private:
  // The first time the actual signal reaches r0 + fraction (r_final - r0), interpolated.
  struct Crossing {
    double fraction;
    double t_s;
  };
  void update_crossing(Crossing& c, double t_s, double actual) const;
  void update_band(double t_s, double actual);

  double r_final_, band_;
  SteadyStateError steady_state_;
  bool started_ = false, stepped_ = false;
  double r_initial_ = 0.0, t_step_s_ = 0.0;
  double previous_t_s_ = 0.0, previous_actual_ = 0.0;
  Crossing rise_begin_, rise_end_;
  double peak_ = 0.0;          // max signed fraction of the step beyond r_final
  bool ever_outside_ = false;  // |y - r_final| beyond the band at some sample after the step
  bool last_was_outside_ = false;
  double settled_at_s_ = 0.0;  // the sample after the last one outside the band [s]
};

class EffortAccumulator {
 public:
  EffortAccumulator(double hover_thrust_N, double t_begin_s, double t_end_s);
  void add(double t_s, const ControlInput& U);
  ControlEffort result() const;  // throws std::invalid_argument for an empty window

 private:
  double hover_thrust_N_;
  TimeMean thrust_squared_, torque_squared_;
};

// The accumulators over whole series (same lengths, at least two samples; throws
// std::invalid_argument otherwise).
StepMetrics step_metrics(std::span<const double> t_s, std::span<const double> reference, std::span<const double> actual,
                         double settling_band = 0.02);

TrackingMetrics tracking_metrics(std::span<const double> t_s, std::span<const double> reference,
                                 std::span<const double> actual, double t_begin_s, double t_end_s);

ControlEffort control_effort(std::span<const double> t_s, std::span<const ControlInput> U, double hover_thrust_N,
                             double t_begin_s, double t_end_s);

double steady_state_error(std::span<const double> t_s, std::span<const double> reference,
                          std::span<const double> actual, double window_s = 1.0);

}  // namespace quadsim
