#include "apps/run_scenario.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>

#include "apps/telemetry.hpp"

namespace quadsim {

namespace {

namespace fs = std::filesystem;

// About this many progress reports (and telemetry flushes) per run.
constexpr std::int64_t kChunksPerRun = 200;

std::unique_ptr<TelemetryWriter> open_telemetry(const std::optional<fs::path>& out_dir) {
  if (!out_dir) return nullptr;
  std::error_code ec;
  fs::create_directories(*out_dir, ec);
  if (ec) throw OutputError("cannot create output directory " + out_dir->string() + ": " + ec.message());
  try {
    return std::make_unique<TelemetryWriter>(*out_dir / "telemetry.csv");
  } catch (const std::runtime_error& e) {
    throw OutputError(std::string(e.what()) + " (is the output directory writable?)");
  }
}

const MeshAsset& vehicle_mesh(const SimModel& model, MeshAsset& storage) {
  if (!model.vehicle_mesh.parts.empty()) return model.vehicle_mesh;  // the analytical backend loads none
  storage = load_mesh(model.config.vehicle.mesh_file, static_cast<float>(model.config.vehicle.mesh_scale));
  return storage;
}

std::vector<SignalMetrics> summarise_tracking(std::span<const LogRow> log) {
  std::vector<SignalMetrics> out;
  if (log.size() < 2) return out;
  for (TrackedSignal signal : {TrackedSignal::x, TrackedSignal::y, TrackedSignal::z, TrackedSignal::phi,
                               TrackedSignal::theta, TrackedSignal::psi}) {
    const SignalSeries s = signal_series(log, signal);
    SignalMetrics m{signal, tracking_metrics(s.t_s, s.reference, s.actual, s.t_s.front(), s.t_s.back()), {}};
    if (s.reference.front() != s.reference.back()) m.step = step_metrics(s.t_s, s.reference, s.actual);
    out.push_back(m);
  }
  return out;
}

Outcome outcome_of(const RunStatus& status, const std::vector<ExpectationResult>& results) {
  if (status.reason == StopReason::stop_requested) return Outcome::interrupted;
  if (status.reason == StopReason::diverged) return Outcome::diverged;
  const bool all_passed = std::all_of(results.begin(), results.end(), [](const auto& r) { return r.passed; });
  return all_passed ? Outcome::ok : Outcome::failed_expectations;
}

// Runs to sim time t_s; with an on_tick observer, one tick at a time so that it sees the
// state before every step.
void run_to(const SimModel& model, SimData& data, InputSource& input, double t_s, const RunRequest& request) {
  if (!request.on_tick) {
    run(model, data, input, {t_s, request.stop_flag});
    return;
  }
  const auto end_tick = static_cast<std::int64_t>(std::llround(t_s / model.dt_s));
  do {
    request.on_tick(data);
    run(model, data, input, {static_cast<double>(data.tick + 1) * model.dt_s, request.stop_flag});
  } while (data.tick < end_tick && data.status.reason == StopReason::duration);
}

// Steps to the end in chunks, appending each chunk's log rows to the telemetry.
void run_chunked(const SimModel& model, SimData& data, InputSource& input, double duration_s, const RunRequest& request,
                 TelemetryWriter* telemetry) {
  const auto total_ticks = static_cast<std::int64_t>(std::llround(duration_s / model.dt_s));
  const std::int64_t chunk_ticks = std::max<std::int64_t>(1, total_ticks / kChunksPerRun);
  std::size_t written = 0;
  for (std::int64_t tick = std::min(chunk_ticks, total_ticks);; tick = std::min(tick + chunk_ticks, total_ticks)) {
    run_to(model, data, input, static_cast<double>(tick) * model.dt_s, request);
    if (telemetry) telemetry->append(std::span(data.log).subspan(written));
    written = data.log.size();
    if (request.on_progress) request.on_progress(data.t_s);
    if (data.status.reason != StopReason::duration || tick >= total_ticks) return;
  }
}

std::vector<LogRow> every_nth(std::span<const LogRow> log, int n) {
  std::vector<LogRow> out;
  if (n <= 0) return out;
  for (std::size_t i = 0; i < log.size(); i += static_cast<std::size_t>(n)) out.push_back(log[i]);
  return out;
}

}  // namespace

const char* to_string(Outcome outcome) {
  switch (outcome) {
    case Outcome::ok:
      return "ok";
    case Outcome::failed_expectations:
      return "failed_expectations";
    case Outcome::diverged:
      return "diverged";
    case Outcome::interrupted:
      return "interrupted";
  }
  return "?";
}

int exit_code(Outcome outcome) {
  switch (outcome) {
    case Outcome::ok:
      return 0;
    case Outcome::failed_expectations:
      return 1;
    case Outcome::diverged:
      return 3;
    case Outcome::interrupted:
      return 130;
  }
  return 1;
}

RunReport run_scenario(const Scenario& scenario, const RunRequest& request) {
  const SimModel model = make_model(scenario.sim);
  SimData data(model);
  InputSource input = make_input_source(scenario);
  // The row logged at t = 0 precedes the first control tick; give it the t = 0 set point.
  if (std::holds_alternative<ClosedLoop>(input)) data.log.front().reference = reference_at(scenario.reference, 0.0);
  std::unique_ptr<TelemetryWriter> telemetry = open_telemetry(request.out_dir);

  const auto start = std::chrono::steady_clock::now();
  run_chunked(model, data, input, scenario.duration_s, request, telemetry.get());
  if (telemetry) telemetry->finish();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  RunReport r;
  r.name = scenario.name;
  r.file = scenario.file;
  r.backend = scenario.sim.backend;
  r.controller = scenario.controller.kind;
  r.seed = scenario.sim.seed;
  r.status = data.status;
  MeshAsset loaded;
  r.vehicle_radius_m = bounding_radius_m(vehicle_mesh(model, loaded));
  // An interrupted or diverged run has no end to judge.
  const bool finished = data.status.reason == StopReason::duration || data.status.reason == StopReason::contact;
  if (finished) r.expectations = evaluate_expectations(scenario, {data.log, data.contact_history, r.vehicle_radius_m});
  r.outcome = outcome_of(data.status, r.expectations);
  r.contacts = data.contact_history;
  r.metrics = summarise_tracking(data.log);
  r.duration_s = scenario.duration_s;
  r.sim_time_s = data.t_s;
  r.wall_time_s = wall_s;
  r.real_time_factor = wall_s > 0.0 ? data.t_s / wall_s : 0.0;
  r.log = every_nth(data.log, request.keep_log_every);
  if (request.out_dir) write_summary_json(r, *request.out_dir / "summary.json");
  return r;
}

}  // namespace quadsim
