#pragma once
// Who flies a vehicle, as a convenience on top of the tick's commands (sim.hpp): a closed
// loop (a reference and a controller, at the control rate) or an open-loop table of rotor
// speeds. Either one only writes the vehicle's commands into SimData; the world does not
// know who drives it.

#include <atomic>
#include <cstdint>
#include <functional>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "quadsim/controllers/interface.hpp"
#include "quadsim/engine/sim.hpp"
#include "quadsim/models/mixer.hpp"

namespace quadsim {

using ReferenceFn = std::function<Reference(double t_s)>;

// What a closed loop's controller sees on a control tick.
struct ControllerInput {
  double t_s = 0.0;   // now [s]
  double dt_s = 0.0;  // the control period [s]
  Reference reference;
  FlightMeasurement measurement;             // as the vehicle's MeasurementSource says (truth, or pose and gyro)
  const SensorReadings* sensors = nullptr;   // every sensor's latest reading, for a controller that reads them
};

// What it commands until the next control tick: U, mixed every tick, or rotor speeds; and
// the attitude and thrust it asked its inner loops for, logged (NaN: none).
struct ControllerOutput {
  CommandKind kind = CommandKind::control_input;
  ControlInput U = ControlInput::Zero();           // [N, N m, N m, N m]
  RotorVector w_cmd_rad_s = RotorVector::Zero();   // [rad/s]
  AttitudeCommand commanded = {};
};

// The controller of one vehicle for one run: it may keep state (filters, integrators).
using ControllerFn = std::function<ControllerOutput(const ControllerInput&)>;

// What a controller throws when it cannot command this tick because another process that
// computes its commands (a SITL firmware) stopped answering: the run stops cleanly with
// StopReason::controller_lost and this message, and the tick is not stepped.
struct ControllerLost : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Named counts a controller keeps about itself (a SITL link's exchanges and bad packets),
// reported with the run's results (summary.json).
using ControllerCounters = std::vector<std::pair<std::string, std::int64_t>>;

// Closed loop: on every control tick, reference(t) and the controller's command.
struct ClosedLoop {
  ReferenceFn reference;
  ControllerFn controller;
  std::function<ControllerCounters()> counters = {};  // empty: it keeps none
};

struct RotorSpeedRow {
  double t_s = 0.0;                           // [s]
  RotorVector w_rad_s = RotorVector::Zero();  // rotor speeds 1..4 [rad/s]
};

// Open loop: rotor speeds from a table, linear between rows, held before the first row
// and after the last.
class RotorSpeedTable {
 public:
  // Throws std::invalid_argument unless the rows are non-empty, finite, with strictly
  // increasing times and non-negative speeds.
  explicit RotorSpeedTable(std::vector<RotorSpeedRow> rows);
  RotorVector at(double t_s) const;
  const std::vector<RotorSpeedRow>& rows() const { return rows_; }

 private:
  std::vector<RotorSpeedRow> rows_;
};

using InputSource = std::variant<ClosedLoop, RotorSpeedTable>;

// Writes vehicle v's commands for the coming tick. A closed loop, on a control tick:
// reference(t), measurement() and the controller give data.reference, data.commanded and
// data.U or data.w_cmd_rad_s; between control ticks the commands are held. A table,
// every tick: its speeds at t + dt (CommandKind::rotor_speeds), the speeds the motors
// head for over the tick, so that ideal motors follow the table exactly.
void apply_input(const SimModel& model, SimData& data, int vehicle, InputSource& input);

// sense, apply_input for every vehicle (one input each), act.
void step(const SimModel& model, SimData& data, std::span<InputSource> inputs);

// A request to stop runs cleanly at the end of a tick, from a signal handler or another
// thread: 0 while there is none, else what asked, the signal's number (SIGINT, SIGTERM,
// SIGHUP) when a signal did, which the exit code reports (scenario/run/exit_codes.hpp).
using StopFlag = std::atomic<int>;
static_assert(StopFlag::is_always_lock_free, "a signal handler stores into it");

struct RunOptions {
  double duration_s = 1.0;                // stop at this sim time [s]
  const StopFlag* stop_flag = nullptr;    // non-zero: stop cleanly at the end of the tick
};

// Steps until the duration, the stop flag, a divergence or (if configured) a contact.
// Reaching the duration or the flag is not final: run may be called again to go on.
// Returns data.status.
const RunStatus& run(const SimModel& model, SimData& data, std::span<InputSource> inputs, const RunOptions& options);

}  // namespace quadsim
