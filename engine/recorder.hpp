#pragma once
// Telemetry as an observer: every period_ticks-th tick (and the tick it is attached or
// reset at) one row per vehicle goes to each sink. The recorder keeps no rows; a sink
// that writes a file or computes a metric streams, so a run of any length is recorded in
// bounded memory.

#include <optional>
#include <span>
#include <vector>

#include "quadsim/engine/estimator.hpp"
#include "quadsim/engine/observer.hpp"
#include "quadsim/engine/sim.hpp"

namespace quadsim {

// One vehicle at one logged tick: a row of telemetry.csv (docs/scenarios.md).
struct LogRow {
  double t_s = 0.0;
  RigidBodyState state;
  EulerAngles eta = EulerAngles::Zero();          // ZYX from state.q_WB [rad]
  RotorVector w_rad_s = RotorVector::Zero();      // rotor speeds [rad/s]
  RotorVector w_cmd_rad_s = RotorVector::Zero();  // rotor speed commands [rad/s]
  ControlInput U = ControlInput::Zero();          // the control vector (zero for rotor-speed commands)
  Reference reference;                            // the set point (default for rotor-speed commands)
  AttitudeCommand commanded;                      // the controller's attitude and thrust set point (NaN: none)
  bool in_contact = false;                        // touching anything at the end of the tick
  std::optional<EstimateSample> estimate;         // the filter's, for a vehicle on measurement: estimate
  PowerState power;                               // the electric drive and battery (zero for the paper's motor)
  std::uint64_t faults_active = 0;                // bit i set while SimConfig::faults[i] is active
};

LogRow log_row(const SimData& data, int vehicle);

class RowSink {
 public:
  virtual ~RowSink() = default;
  // Rows come in time order per vehicle; at a tick, vehicle 0 first.
  virtual void on_row(int vehicle, const LogRow& row) = 0;
};

class Recorder final : public Observer {
 public:
  // period_ticks >= 1 (throws std::invalid_argument otherwise).
  Recorder(int period_ticks, std::vector<RowSink*> sinks);
  std::int64_t observe(const SimModel& model, const SimData& data) override;
  int period_ticks() const { return period_ticks_; }

 private:
  int period_ticks_;
  std::vector<RowSink*> sinks_;
};

// A sink that keeps every row, per vehicle: for tests and short runs only.
class RowBuffer final : public RowSink {
 public:
  void on_row(int vehicle, const LogRow& row) override;
  std::span<const LogRow> rows(int vehicle = 0) const;

 private:
  std::vector<std::vector<LogRow>> rows_;
};

}  // namespace quadsim
