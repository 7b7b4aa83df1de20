#include "quadsim/scenario/run/input_export.hpp"

#include <fstream>

#include "quadsim/engine/sim.hpp"
#include "quadsim/world/output_file.hpp"

namespace quadsim {

namespace {

namespace fs = std::filesystem;

// FILE's table for vehicle v: beside it, FILE's stem, "_inputs" for a scenario file, and
// "_NAME" with several vehicles.
fs::path table_path(const fs::path& file, bool scenario_format, const SimModel& m, int v) {
  if (!scenario_format && m.vehicle_count() == 1) return file;
  const std::string stem = file.stem().string() + (scenario_format ? "_inputs" : "");
  return file.parent_path() / (stem + vehicle_file_suffix(m, v) + ".csv");
}

// Vehicle v flies its table on ideal motors. The spec is only written: its rows stay in
// the table's file, which the replay reads.
void fly_open_loop(VehicleSpec& v, const fs::path& table) {
  const ControllerRegistry* registry = v.controller.registry;
  v.controller = open_loop_controller(TimedTable{fs::absolute(table).lexically_normal(), {}});
  v.controller.registry = registry;
  v.airframe.params.motor.time_constant_s = 0.0;
  v.airframe.params.motor.idle_throttle = 0.0;
}

}  // namespace

std::vector<PlannedOutput> planned_input_tables(const Scenario& scenario, const fs::path& file) {
  const SimModel& m = *scenario.model;
  const bool scenario_format = file.extension() != ".csv";
  std::vector<PlannedOutput> out;
  for (int v = 0; v < m.vehicle_count(); ++v) {
    out.push_back(planned_csv(table_path(file, scenario_format, m, v), ticks_in(m, scenario.duration_s) + 1,
                              kInputRowBytes));
  }
  return out;
}

InputExporter::InputExporter(const Scenario& scenario, fs::path file) : scenario_(scenario), file_(std::move(file)) {
  const std::string ext = file_.extension().string();
  if (ext != ".csv" && ext != ".yaml" && ext != ".yml") {
    throw OutputError("--export-inputs " + file_.string() + ": the file must end in .csv, .yaml or .yml");
  }
  scenario_format_ = ext != ".csv";
  const SimModel& m = *scenario.model;
  for (int v = 0; v < m.vehicle_count(); ++v) {
    tables_.push_back(std::make_unique<CsvFile>(table_path(file_, scenario_format_, m, v), "t,w1,w2,w3,w4"));
  }
}

std::int64_t InputExporter::observe(const SimModel&, const SimData& data) {
  for (std::size_t v = 0; v < tables_.size(); ++v) {
    const RotorVector& w = data.w_rad_s[v];
    tables_[v]->append_row({data.t_s, w[0], w[1], w[2], w[3]});
  }
  return data.tick + 1;
}

void InputExporter::finish() {
  for (const auto& t : tables_) t->finish();
  if (!scenario_format_) return;
  // An open-loop pilot tracks no reference: the file's expectations would judge a zero one.
  ScenarioSpec replay = *scenario_.spec;
  replay.expectations.clear();
  for (std::size_t v = 0; v < tables_.size(); ++v) fly_open_loop(replay.vehicles[v], tables_[v]->path());
  const std::string yaml = scenario_yaml(replay);
  write_text_file(file_, "# Exported by quadsim run --export-inputs from " + scenario_.file.string() +
                             ": the rotor speeds its motors reached, replayed open loop on ideal motors.\n" + yaml);
}

std::vector<fs::path> InputExporter::files() const {
  std::vector<fs::path> out;
  for (const auto& t : tables_) out.push_back(t->path());
  if (scenario_format_) out.push_back(file_);
  return out;
}

}  // namespace quadsim
