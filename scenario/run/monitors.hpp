#pragma once
// What a scenario run measures while it goes, each in bounded memory: the expectations,
// the tracking metrics of summary.json, the contact events, and a decimated trace for
// plots. They are the recorder's row sinks (engine/recorder.hpp) and observers of the
// contacts, so a run of any length is judged without keeping its telemetry.

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "quadsim/controllers/metrics.hpp"
#include "quadsim/engine/recorder.hpp"
#include "quadsim/scenario/config/expectations.hpp"
#include "quadsim/scenario/config/scenario.hpp"
#include "quadsim/scenario/run/thinned.hpp"

namespace quadsim {

// One tracked signal of a logged row: the set point and the actual value ([m] or [rad]).
struct SignalSample {
  double t_s, reference, actual;
};
SignalSample signal_sample(const LogRow& row, TrackedSignal signal);

// The set point of one tracked signal.
double set_point(const Reference& r, TrackedSignal signal);

// The yaw set point: eta_d.z() in attitude-direct mode, else psi_rad (controllers/interface.hpp).
double psi_reference_rad(const Reference& r);

class ExpectationMonitor final : public Observer, public RowSink {
 public:
  explicit ExpectationMonitor(const Scenario& scenario);
  ~ExpectationMonitor() override;
  std::int64_t observe(const SimModel& model, const SimData& data) override;
  void observe_contacts(const SimModel& model, const SimData& data) override;
  void on_row(int vehicle, const LogRow& row) override;
  // One result per expectation, in the scenario's order.
  std::vector<ExpectationResult> results() const;

  struct Judge;  // one expectation's judgement so far (monitors.cpp)

 private:
  std::vector<std::unique_ptr<Judge>> judges_;
};

// Tracking metrics of one signal over the whole run; step metrics if its reference steps.
struct SignalMetrics {
  TrackedSignal signal = TrackedSignal::z;
  TrackingMetrics tracking{};
  std::optional<StepMetrics> step;
};

// One signal's metrics by name, in summary.json's order: rms_error, max_error, then, with
// a step, t_step_s, rise_time_s, settling_time_s, overshoot_percent, steady_state_error.
std::vector<std::pair<std::string_view, double>> metric_fields(const SignalMetrics& m);

// The metrics of every signal of every vehicle (summary.json's "metrics").
class FlightMetrics final : public RowSink {
 public:
  explicit FlightMetrics(const Scenario& scenario);
  void on_row(int vehicle, const LogRow& row) override;
  // Vehicle v's signals; none with fewer than two rows.
  std::vector<SignalMetrics> results(int vehicle) const;
  // What results() gives after a whole run: every signal, with step metrics where its
  // reference steps, the values zero. Names the metrics before a run.
  std::vector<SignalMetrics> layout(int vehicle) const;

 private:
  struct Signal {
    TrackedSignal signal;
    TrackingAccumulator tracking;
    std::optional<StepAccumulator> step;
  };
  std::vector<std::vector<Signal>> vehicles_;
};

// Every contact that began or ended, up to a limit (then only counted).
class ContactLog final : public Observer {
 public:
  explicit ContactLog(std::size_t max_events = 100000) : max_events_(max_events) {}
  std::int64_t observe(const SimModel& model, const SimData& data) override;
  void observe_contacts(const SimModel& model, const SimData& data) override;
  const std::vector<ContactEvent>& events() const { return events_; }
  std::size_t dropped() const { return dropped_; }

 private:
  std::size_t max_events_;
  std::vector<ContactEvent> events_;
  std::size_t dropped_ = 0;
};

// Every tenth row of each vehicle, thinned further for long runs (scenario/run/thinned.hpp)
// so that all vehicles together hold at most max(8192, 512 per vehicle) rows: enough
// points for a plot, whatever the duration.
class Trace final : public RowSink {
 public:
  explicit Trace(int vehicle_count);
  void on_row(int vehicle, const LogRow& row) override;
  std::span<const LogRow> rows(int vehicle) const;

 private:
  std::vector<Thinned<LogRow>> vehicles_;
};

}  // namespace quadsim
