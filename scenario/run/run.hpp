#pragma once
// One scenario, start to finish, with no console output: the model's data and the
// pilots' inputs, a recorder whose sinks stream the telemetry and judge the expectations
// as the run goes, then the report. Memory stays bounded whatever the duration.

#include <atomic>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "quadsim/scenario/run/exit_codes.hpp"
#include "quadsim/scenario/run/monitors.hpp"
#include "quadsim/scenario/config/scenario.hpp"
#include "quadsim/world/output_file.hpp"

namespace quadsim {

// How a run ended.
enum class Outcome { ok, failed_expectations, diverged, interrupted, controller_lost };
template <>
struct EnumNames<Outcome> {
  static constexpr std::array<std::string_view, 5> names{"ok", "failed_expectations", "diverged", "interrupted",
                                                         "controller_lost"};
};

// Whether the run stopped before its end (nothing to judge its expectations on).
constexpr bool ended_early(Outcome o) {
  return o == Outcome::diverged || o == Outcome::interrupted || o == Outcome::controller_lost;
}

// The run's exit code (exit_codes.hpp): ok, failed (an expectation), diverged, or the
// code of the signal that stopped it (stopped_by); bad input never gets this far.
int exit_code(Outcome outcome, int stop_signal = 0);

struct RunRequest {
  std::optional<std::filesystem::path> out_dir;  // telemetry.csv and summary.json go here
  const StopFlag* stop_flag = nullptr;  // set from SIGINT, SIGTERM or SIGHUP
  std::function<void(double t_s)> on_progress;   // now and then, with the sim time [s]
  std::vector<Observer*> observers;              // also attached for the run (e.g. a VideoRecorder)
  std::vector<RowSink*> row_sinks;               // also see every logged row
  bool trace = false;                            // keep RunReport's decimated rows for plots
};

struct VehicleReport {
  std::string name;
  std::string file_suffix;     // "" or "_NAME" before its output files' extensions (vehicle_file_suffix)
  std::string telemetry_file;  // its file's name in the output directory (telemetry_file_name)
  std::string estimate_file;   // with measurement: estimate, its estimate file's (estimate_file_name); else ""
  std::string power_file;      // with airframe.battery, its power file's (power_file_name); else ""
  std::string controller;      // its type's name ("pd")
  double radius_m = 0.0;               // bounding sphere about the centre of mass [m]
  std::vector<SignalMetrics> metrics;  // over the whole run
  std::vector<LogRow> trace;           // every 10th logged row, thinned for long runs (RunRequest::trace)
  ControllerCounters controller_counters;  // what its controller counted of itself (a SITL link's packets)
};

// A fault of the scenario and what its timeline did (engine/faults.hpp).
struct FaultReport {
  std::string kind;     // VariantNames<FaultKind>, e.g. "rotor_stop"
  std::string label;    // e.g. "rotor 3 stopped"
  std::string vehicle;  // the vehicle it broke
  FaultState state;     // when it began and ended; neither: it never began
};

struct RunReport {
  std::string name;
  std::filesystem::path file;
  Backend backend = Backend::bullet;
  std::uint64_t seed = 1;
  Outcome outcome = Outcome::ok;
  int stop_signal = 0;  // interrupted: the stop flag's value, the signal that asked (0: none)
  RunStatus status;
  std::vector<ExpectationResult> expectations;  // empty unless the run reached its end
  std::vector<ContactEvent> contacts;           // begin and end events
  std::size_t contacts_dropped = 0;             // beyond ContactLog's limit
  std::vector<VehicleReport> vehicles;
  std::vector<FaultReport> faults;  // SimConfig::faults' order: fault_I of telemetry is faults[I]
  double duration_s = 0.0;        // requested [s]
  double sim_time_s = 0.0;        // reached [s]
  double wall_time_s = 0.0;       // [s]
  double real_time_factor = 0.0;  // sim time / wall time [-]
};

// What identifies this build: "quadsim VERSION COMMIT COMPILER VERSION BUILD_TYPE" (the
// commit at configure time). `quadsim --version` prints it and summary.json holds it;
// sweep shards merge only from the same build, since only it gives the same bytes.
const char* build_id();

// The files run_scenario streams into out_dir, each vehicle's telemetry (a row at t = 0
// and every telemetry_decimation-th tick), with their estimated sizes, for
// require_output_space before the run.
std::vector<PlannedOutput> planned_outputs(const Scenario& scenario, const std::filesystem::path& out_dir);

// Throws OutputError if out_dir cannot be written (before running).
RunReport run_scenario(const Scenario& scenario, const RunRequest& request);

// summary.json: status, collisions, metrics, expectations, timing; with several vehicles,
// each vehicle's and the contacts between them (docs/scenarios.md). The text, and the
// file (throws OutputError).
std::string summary_json(const RunReport& report);
void write_summary_json(const RunReport& report, const std::filesystem::path& file);

}  // namespace quadsim
