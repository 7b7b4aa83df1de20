#include "quadsim/scenario/comparison.hpp"

#include <fstream>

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

// deviation.csv, one line per compared tick of vehicle 0, written as the run goes.
class DeviationCsv {
 public:
  explicit DeviationCsv(const fs::path& file) : file_(file), out_(file_.temp_path(), std::ios::binary) {
    if (!out_) throw OutputError("cannot write " + file.string());
    out_ << "t,position_m,velocity_m_s,attitude_rad,body_rate_rad_s\n";
  }
  void add(const DeviationSample& s) {
    std::string line;
    for (double v : {s.t_s, s.position_m, s.velocity_m_s, s.attitude_rad, s.body_rate_rad_s}) {
      if (!line.empty()) line += ',';
      append_number(line, v);
    }
    out_ << line << '\n';
  }
  void finish() {
    out_.close();
    if (out_.fail()) throw OutputError("cannot write " + file_.final_path().string());
    file_.commit();
  }

 private:
  PendingFile file_;
  std::ofstream out_;
};

std::vector<ComparisonRow> rows(const TrajectoryDeviation& a, const TrajectoryDeviation& b) {
  return {{"position", "m", a.position_m, b.position_m},
          {"velocity", "m/s", a.velocity_m_s, b.velocity_m_s},
          {"attitude", "rad", a.attitude_rad, b.attitude_rad},
          {"body rate", "rad/s", a.body_rate_rad_s, b.body_rate_rad_s}};
}

void write_json(const Scenario& s, const ScenarioComparison& c, const fs::path& file) {
  Json deviation = Json::array();
  for (const ComparisonRow& r : c.rows) {
    deviation.push_back({{"quantity", r.quantity},
                         {"unit", r.unit},
                         {"max", r.at_dt.max},
                         {"rms", r.at_dt.rms},
                         {"max_half_dt", r.at_half_dt.max},
                         {"ratio", r.ratio()}});
  }
  write_json_file({{"name", s.name},
                   {"physics_rate_hz", s.model->config.physics_rate_hz},
                   {"bullet_stop", c.at_dt.bullet_status.detail},
                   {"analytical_stop", c.at_dt.analytical_status.detail},
                   {"deviation", deviation}},
                  file);
}

bool diverged(const BackendComparison& c) {
  return c.bullet_status.reason == StopReason::diverged || c.analytical_status.reason == StopReason::diverged;
}

}  // namespace

bool ScenarioComparison::diverged() const { return quadsim::diverged(at_dt) || quadsim::diverged(at_half_dt); }

ScenarioComparison compare_scenario(const Scenario& s, const fs::path& out_dir) {
  create_output_directory(out_dir);
  ScenarioComparison c;
  DeviationCsv csv(out_dir / "deviation.csv");
  c.at_dt = compare_at(s, 1, [&](const DeviationSample& d) {
    if (d.vehicle != 0) return;
    csv.add(d);
    c.samples.add(d);
  });
  csv.finish();
  c.at_half_dt = compare_at(s, 2, {});
  c.rows = rows(c.at_dt.deviation.front(), c.at_half_dt.deviation.front());
  write_json(s, c, out_dir / "compare.json");
  return c;
}

}  // namespace quadsim
