#pragma once
// One scenario, start to finish: build the model and the input source, run in chunks
// (streaming telemetry and reporting progress between them), then evaluate the
// expectations and summarise.

#include <atomic>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "apps/expectations.hpp"
#include "controllers/metrics.hpp"
#include "engine/scenario.hpp"

namespace quadsim {

enum class Outcome { ok, failed_expectations, diverged, interrupted };

const char* to_string(Outcome outcome);
// 0 ok, 1 failed expectations, 3 diverged, 130 interrupted (2, bad input, never gets here).
int exit_code(Outcome outcome);

// An output directory or file that cannot be written: bad input, exit code 2.
class OutputError : public std::runtime_error {
 public:
  using runtime_error::runtime_error;
};

struct RunRequest {
  std::optional<std::filesystem::path> out_dir;  // telemetry.csv and summary.json go here
  const std::atomic<bool>* stop_flag = nullptr;  // set from SIGINT
  std::function<void(double t_s)> on_progress;   // after each chunk, with the sim time [s]
  // Called with the state before every physics step (the flight video samples the world
  // through it: a run of T seconds shows the frames in [0, T)); the run then goes tick by tick.
  std::function<void(const SimData& data)> on_tick;
  int keep_log_every = 0;  // keep every n-th logged row in RunReport::log; 0 keeps none
};

// Tracking metrics of one signal over the whole run; step metrics if its reference steps.
struct SignalMetrics {
  TrackedSignal signal = TrackedSignal::z;
  TrackingMetrics tracking{};
  std::optional<StepMetrics> step;
};

struct RunReport {
  std::string name;
  std::filesystem::path file;
  Backend backend = Backend::bullet;
  ControllerKind controller = ControllerKind::pd;
  std::uint64_t seed = 1;
  Outcome outcome = Outcome::ok;
  RunStatus status;
  std::vector<ExpectationResult> expectations;  // empty unless the run reached its end
  std::vector<ContactEvent> contacts;           // begin and end events
  std::vector<SignalMetrics> metrics;
  double vehicle_radius_m = 0.0;  // [m]
  double duration_s = 0.0;        // requested [s]
  double sim_time_s = 0.0;        // reached [s]
  double wall_time_s = 0.0;       // [s]
  double real_time_factor = 0.0;  // sim time / wall time [-]
  std::vector<LogRow> log;        // every keep_log_every-th logged row, for plots
};

// Throws OutputError if out_dir cannot be written (before running), and
// std::invalid_argument / std::runtime_error if the scenario cannot be built.
RunReport run_scenario(const Scenario& scenario, const RunRequest& request);

// summary.json: status, collisions, metrics, expectations, timing.
void write_summary_json(const RunReport& report, const std::filesystem::path& file);

}  // namespace quadsim
