#include "quadsim/scenario/comparison.hpp"

#include <fstream>
#include <memory>

#include "quadsim/scenario/json_output.hpp"
#include "quadsim/scenario/names.hpp"
#include "quadsim/scenario/telemetry.hpp"

namespace quadsim {

namespace {

namespace fs = std::filesystem;

SimModel with(const SimModel& model, Backend backend, double physics_rate_hz) {
  SimConfig config = model.config;
  config.backend = backend;
  config.physics_rate_hz = physics_rate_hz;
  return make_model(config);  // the meshes are not read again (world/mesh.hpp)
}

// The scenario on both backends at `rate_factor` times its physics rate, compared at the
// same instants whatever the rate: its logged ticks.
BackendComparison compare_at(const Scenario& s, int rate_factor, const DeviationSink& sink) {
  const double rate_hz = s.model->config.physics_rate_hz * rate_factor;
  const SimModel bullet = with(*s.model, Backend::bullet, rate_hz);
  const SimModel analytical = with(*s.model, Backend::analytical, rate_hz);
  return compare_backends(
      bullet, analytical, [&] { return make_inputs(s); }, s.duration_s, s.telemetry_decimation * rate_factor, sink);
}

std::vector<ComparisonRow> rows(const TrajectoryDeviation& a, const TrajectoryDeviation& b) {
  return {{"position", "m", a.position_m, b.position_m},
          {"velocity", "m/s", a.velocity_m_s, b.velocity_m_s},
          {"attitude", "rad", a.attitude_rad, b.attitude_rad},
          {"body rate", "rad/s", a.body_rate_rad_s, b.body_rate_rad_s}};
}

Json deviation(const std::vector<ComparisonRow>& rows) {
  Json out = Json::array();
  for (const ComparisonRow& r : rows) {
    out.push_back({{"quantity", r.quantity},
                   {"unit", r.unit},
                   {"max", r.at_dt.max},
                   {"rms", r.at_dt.rms},
                   {"max_half_dt", r.at_half_dt.max},
                   {"ratio", r.ratio()}});
  }
  return out;
}

// With one vehicle its deviation at the top level; with several, each vehicle's.
void write_json(const Scenario& s, const ScenarioComparison& c, const fs::path& file) {
  Json j = {{"name", s.name},
            {"physics_rate_hz", s.model->config.physics_rate_hz},
            {"bullet_stop", c.at_dt.bullet_status.detail},
            {"analytical_stop", c.at_dt.analytical_status.detail}};
  if (c.vehicles.size() == 1) {
    j["deviation"] = deviation(c.vehicles.front().rows);
  } else {
    Json vehicles = Json::array();
    for (const VehicleComparison& v : c.vehicles) vehicles.push_back({{"name", v.name}, {"deviation", deviation(v.rows)}});
    j["vehicles"] = std::move(vehicles);
  }
  write_json_file(j, file);
}

bool diverged(const BackendComparison& c) {
  return c.bullet_status.reason == StopReason::diverged || c.analytical_status.reason == StopReason::diverged;
}

}  // namespace

bool ScenarioComparison::diverged() const { return quadsim::diverged(at_dt) || quadsim::diverged(at_half_dt); }

ScenarioComparison compare_scenario(const Scenario& s, const fs::path& out_dir) {
  create_output_directory(out_dir);
  const SimModel& m = *s.model;
  ScenarioComparison c;
  std::vector<std::unique_ptr<CsvFile>> csv;  // one line per compared tick, written as the run goes
  for (int v = 0; v < m.vehicle_count(); ++v) {
    VehicleComparison& vc = c.vehicles.emplace_back();
    vc.name = m.config.vehicles[static_cast<std::size_t>(v)].name;
    vc.file_suffix = vehicle_file_suffix(m, v);
    csv.push_back(std::make_unique<CsvFile>(out_dir / ("deviation" + vc.file_suffix + ".csv"),
                                            "t,position_m,velocity_m_s,attitude_rad,body_rate_rad_s"));
  }
  c.at_dt = compare_at(s, 1, [&](const DeviationSample& d) {
    const auto v = static_cast<std::size_t>(d.vehicle);
    csv[v]->append_row({d.t_s, d.position_m, d.velocity_m_s, d.attitude_rad, d.body_rate_rad_s});
    c.vehicles[v].samples.add(d);
  });
  for (const auto& file : csv) file->finish();
  c.at_half_dt = compare_at(s, 2, {});
  for (std::size_t v = 0; v < c.vehicles.size(); ++v) {
    c.vehicles[v].rows = rows(c.at_dt.deviation[v], c.at_half_dt.deviation[v]);
  }
  write_json(s, c, out_dir / "compare.json");
  return c;
}

}  // namespace quadsim
