#include "quadsim/scenario/run/run.hpp"

#include <algorithm>
#include <chrono>
#include <memory>

#include "quadsim/engine/input.hpp"
#include "quadsim/scenario/run/estimate_log.hpp"
#include "quadsim/scenario/run/telemetry.hpp"

namespace quadsim {

namespace {

namespace fs = std::filesystem;

// About this many progress reports (and telemetry flushes) per run, and at least one
// every this many ticks (a few milliseconds of wall time), however long the run.
constexpr std::int64_t kChunksPerRun = 200;
constexpr std::int64_t kMaxChunkTicks = 16384;

// One telemetry file per vehicle (telemetry_file_name), or none without an output directory.
std::vector<std::unique_ptr<TelemetryWriter>> open_telemetry(const SimModel& m, const std::optional<fs::path>& out_dir) {
  std::vector<std::unique_ptr<TelemetryWriter>> writers;
  if (!out_dir) return writers;
  create_output_directory(*out_dir);
  try {
    for (int v = 0; v < m.vehicle_count(); ++v) {
      writers.push_back(std::make_unique<TelemetryWriter>(m, *out_dir / telemetry_file_name(m, v), v));
    }
  } catch (const OutputError& e) {
    throw OutputError(std::string(e.what()) + " (is the output directory writable?)");
  }
  return writers;
}

bool logs_power(const SimModel& m, int v) {
  return m.config.vehicles[static_cast<std::size_t>(v)].airframe.battery.has_value();
}

// One power file per vehicle with a battery (power_file_name).
std::vector<std::unique_ptr<PowerWriter>> open_power(const SimModel& m, const std::optional<fs::path>& out_dir) {
  std::vector<std::unique_ptr<PowerWriter>> writers;
  if (!out_dir) return writers;
  for (int v = 0; v < m.vehicle_count(); ++v) {
    if (logs_power(m, v)) writers.push_back(std::make_unique<PowerWriter>(*out_dir / power_file_name(m, v), v));
  }
  return writers;
}

bool logs_estimate(const SimModel& m, int v) {
  return m.config.vehicles[static_cast<std::size_t>(v)].measurement == MeasurementSource::estimate;
}

// One estimate file per vehicle flying on the estimator (estimate_file_name).
std::vector<std::unique_ptr<EstimateWriter>> open_estimates(const Scenario& s, const std::optional<fs::path>& out_dir) {
  std::vector<std::unique_ptr<EstimateWriter>> writers;
  if (!out_dir) return writers;
  const SimModel& m = *s.model;
  for (int v = 0; v < m.vehicle_count(); ++v) {
    if (!logs_estimate(m, v)) continue;
    writers.push_back(std::make_unique<EstimateWriter>(*out_dir / estimate_file_name(m, v), v, s.telemetry_decimation));
  }
  return writers;
}

ControllerCounters counters_of(const InputSource& input) {
  const auto* loop = std::get_if<ClosedLoop>(&input);
  return loop && loop->counters ? loop->counters() : ControllerCounters{};
}

Outcome outcome_of(const RunStatus& status, const std::vector<ExpectationResult>& results) {
  if (status.reason == StopReason::stop_requested) return Outcome::interrupted;
  if (status.reason == StopReason::diverged) return Outcome::diverged;
  if (status.reason == StopReason::controller_lost) return Outcome::controller_lost;
  const bool all_passed = std::all_of(results.begin(), results.end(), [](const auto& r) { return r.passed; });
  return all_passed ? Outcome::ok : Outcome::failed_expectations;
}

// The run's observers, attached for its lifetime.
struct Watchers {
  ExpectationMonitor expectations;
  FlightMetrics metrics;
  ContactLog contacts;
  Trace trace;
  std::vector<std::unique_ptr<TelemetryWriter>> telemetry;
  std::vector<std::unique_ptr<EstimateWriter>> estimates;
  std::vector<std::unique_ptr<PowerWriter>> power;
  std::unique_ptr<Recorder> recorder;

  Watchers(const Scenario& s, const RunRequest& request)
      : expectations(s),
        metrics(s),
        trace(s.model->vehicle_count()),
        telemetry(open_telemetry(*s.model, request.out_dir)),
        estimates(open_estimates(s, request.out_dir)),
        power(open_power(*s.model, request.out_dir)) {
    std::vector<RowSink*> sinks{&expectations, &metrics};
    if (request.trace) sinks.push_back(&trace);
    for (auto& writer : telemetry) sinks.push_back(writer.get());
    for (auto& writer : power) sinks.push_back(writer.get());
    sinks.insert(sinks.end(), request.row_sinks.begin(), request.row_sinks.end());
    recorder = std::make_unique<Recorder>(s.telemetry_decimation, std::move(sinks));
  }
};

// Steps to the end in chunks, reporting progress and flushing the telemetry between them.
void run_chunked(const Scenario& s, SimData& data, std::vector<InputSource>& inputs, const RunRequest& request,
                 const Watchers& w) {
  const SimModel& m = *s.model;
  const std::int64_t total_ticks = ticks_in(m, s.duration_s);
  const std::int64_t chunk_ticks = std::clamp<std::int64_t>(total_ticks / kChunksPerRun, 1, kMaxChunkTicks);
  for (std::int64_t tick = std::min(chunk_ticks, total_ticks);; tick = std::min(tick + chunk_ticks, total_ticks)) {
    run(m, data, inputs, {static_cast<double>(tick) * m.dt_s, request.stop_flag});
    for (const auto& writer : w.telemetry) writer->flush();
    for (const auto& writer : w.estimates) writer->flush();
    for (const auto& writer : w.power) writer->flush();
    if (request.on_progress) request.on_progress(data.t_s);
    if (data.status.reason != StopReason::duration || tick >= total_ticks) return;
  }
}

}  // namespace

int exit_code(Outcome outcome, int stop_signal) {
  switch (outcome) {
    case Outcome::ok:
      return code(ExitCode::ok);
    case Outcome::failed_expectations:
      return code(ExitCode::failed);
    case Outcome::diverged:
      return code(ExitCode::diverged);
    case Outcome::interrupted:
      return code(stopped_by(stop_signal));
    case Outcome::controller_lost:
      return code(ExitCode::controller_lost);
  }
  return code(ExitCode::failed);
}

std::vector<PlannedOutput> planned_outputs(const Scenario& s, const fs::path& out_dir) {
  const SimModel& m = *s.model;
  const std::int64_t rows = ticks_in(m, s.duration_s) / s.telemetry_decimation + 1;
  std::vector<PlannedOutput> out;
  for (int v = 0; v < m.vehicle_count(); ++v) {
    out.push_back(planned_csv(out_dir / telemetry_file_name(m, v), rows, kTelemetryRowBytes));
    if (logs_estimate(m, v)) out.push_back(planned_csv(out_dir / estimate_file_name(m, v), rows, kEstimateRowBytes));
    if (logs_power(m, v)) out.push_back(planned_csv(out_dir / power_file_name(m, v), rows, kPowerRowBytes));
  }
  return out;
}

RunReport run_scenario(const Scenario& s, const RunRequest& request) {
  const SimModel& m = *s.model;
  SimData data(m);
  std::vector<InputSource> inputs = make_inputs(s);
  // The row logged at t = 0 precedes the first control tick; give it the t = 0 set point.
  for (int v = 0; v < m.vehicle_count(); ++v) data.reference[static_cast<std::size_t>(v)] = initial_reference(s, v);
  Watchers w(s, request);
  attach(m, data, *w.recorder);
  attach(m, data, w.expectations);
  attach(m, data, w.contacts);
  for (auto& writer : w.estimates) attach(m, data, *writer);
  for (Observer* o : request.observers) attach(m, data, *o);

  const auto start = std::chrono::steady_clock::now();
  run_chunked(s, data, inputs, request, w);
  for (const auto& writer : w.telemetry) writer->finish();
  for (const auto& writer : w.estimates) writer->finish();
  for (const auto& writer : w.power) writer->finish();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  RunReport r;
  r.name = s.name;
  r.file = s.file;
  r.backend = m.config.backend;
  r.seed = m.config.seed;
  r.status = data.status;
  // An interrupted or diverged run has no end to judge.
  if (judged_end(data.status.reason)) r.expectations = w.expectations.results();
  r.outcome = outcome_of(data.status, r.expectations);
  if (r.outcome == Outcome::interrupted) {
    r.stop_signal = request.stop_flag->load();
    r.status.detail = std::string("stopped by ").append(stop_cause(r.stop_signal));
  }
  r.contacts = w.contacts.events();
  r.contacts_dropped = w.contacts.dropped();
  for (int v = 0; v < m.vehicle_count(); ++v) {
    const auto i = static_cast<std::size_t>(v);
    const std::span<const LogRow> trace = w.trace.rows(v);
    r.vehicles.push_back({m.config.vehicles[i].name, vehicle_file_suffix(m, v), telemetry_file_name(m, v),
                          logs_estimate(m, v) ? estimate_file_name(m, v) : "",
                          logs_power(m, v) ? power_file_name(m, v) : "", s.pilots[i].controller,
                          m.vehicles[i].radius_m,
                          w.metrics.results(v), std::vector<LogRow>(trace.begin(), trace.end()),
                          counters_of(inputs[i])});
  }
  for (std::size_t i = 0; i < m.config.faults.size(); ++i) {
    const Fault& f = m.config.faults[i];
    r.faults.push_back({std::string(VariantNames<FaultKind>::names[f.kind.index()]), fault_label(f.kind),
                        m.config.vehicles[static_cast<std::size_t>(f.vehicle)].name, data.faults[i]});
  }
  r.duration_s = s.duration_s;
  r.sim_time_s = data.t_s;
  r.wall_time_s = wall_s;
  r.real_time_factor = wall_s > 0.0 ? data.t_s / wall_s : 0.0;
  if (request.out_dir) write_summary_json(r, *request.out_dir / "summary.json");
  return r;
}

}  // namespace quadsim
