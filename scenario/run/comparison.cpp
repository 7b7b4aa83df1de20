#include "quadsim/scenario/run/comparison.hpp"

#include <fstream>
#include <memory>
#include <sstream>

#include "quadsim/scenario/run/json_output.hpp"
#include "quadsim/scenario/run/run.hpp"
#include "quadsim/scenario/config/kinds.hpp"
#include "quadsim/scenario/run/telemetry.hpp"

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

// The scenario at `rate_factor` times its physics rate, logging at the same instants.
Scenario at_rate(const Scenario& s, int rate_factor) {
  Scenario out = s;
  SimConfig config = s.model->config;
  config.physics_rate_hz *= rate_factor;
  out.model = std::make_shared<const SimModel>(make_model(config));
  out.telemetry_decimation *= rate_factor;
  out.expectations.clear();
  return out;
}

// The run's logged rows against the trajectory at their times; what the trajectory lacks
// (velocity, body rate) counts as agreeing.
class AgainstTrajectory final : public RowSink {
 public:
  AgainstTrajectory(const Trajectory& trajectory, std::function<void(const DeviationSample&)> also)
      : trajectory_(trajectory), also_(std::move(also)) {}
  void on_row(int, const LogRow& row) override {
    RigidBodyState theirs = trajectory_.at(row.t_s);
    if (!trajectory_.has_velocity()) theirs.v_W = row.state.v_W;
    if (!trajectory_.has_body_rate()) theirs.w_B = row.state.w_B;
    const DeviationSample d = deviation(row.t_s, 0, row.state, theirs);
    accumulator.add(d);
    if (also_) also_(d);
  }
  DeviationAccumulator accumulator;

 private:
  const Trajectory& trajectory_;
  std::function<void(const DeviationSample&)> also_;
};

RunStatus fly_against(const Scenario& s, AgainstTrajectory& sink) {
  RunRequest request;
  request.row_sinks = {&sink};
  return run_scenario(s, request).status;
}

void require_covered(const Scenario& s, const Trajectory& trajectory) {
  const auto fail = [&](const std::string& what) { throw ScenarioError({trajectory.file().string(), 0, 0, "", what}); };
  if (s.model->vehicle_count() != 1) fail("--against compares one vehicle; " + s.file.string() + " has several");
  const double slack_s = 1e-9 * std::max(1.0, s.duration_s);
  if (trajectory.begin_s() > slack_s || trajectory.end_s() < s.duration_s - slack_s) {
    std::ostringstream why;
    why << "the trajectory spans [" << trajectory.begin_s() << ", " << trajectory.end_s()
        << "] s; it must cover the run, [0, " << s.duration_s << "] s";
    fail(why.str());
  }
}

bool diverged(const BackendComparison& c) {
  return c.bullet_status.reason == StopReason::diverged || c.analytical_status.reason == StopReason::diverged;
}

}  // namespace

TrajectoryComparison compare_with_trajectory(const Scenario& s, const Trajectory& trajectory, const fs::path& out_dir) {
  require_covered(s, trajectory);
  create_output_directory(out_dir);
  TrajectoryComparison c;
  c.vehicle.name = s.model->config.vehicles.front().name;
  CsvFile csv(out_dir / "deviation.csv", "t,position_m,velocity_m_s,attitude_rad,body_rate_rad_s");
  AgainstTrajectory at_dt(trajectory, [&](const DeviationSample& d) {
    csv.append_row({d.t_s, d.position_m, d.velocity_m_s, d.attitude_rad, d.body_rate_rad_s});
    c.vehicle.samples.add(d);
  });
  c.status = fly_against(s, at_dt);
  csv.finish();
  AgainstTrajectory at_half_dt(trajectory, {});
  fly_against(at_rate(s, 2), at_half_dt);
  std::vector<ComparisonRow> all = rows(at_dt.accumulator.result(), at_half_dt.accumulator.result());
  for (const ComparisonRow& r : all) {
    const bool absent = (r.quantity == std::string("velocity") && !trajectory.has_velocity()) ||
                        (r.quantity == std::string("body rate") && !trajectory.has_body_rate());
    if (!absent) c.vehicle.rows.push_back(r);
  }
  write_json_file({{"name", s.name},
                   {"backend", name_of(s.model->config.backend)},
                   {"against", trajectory.file().string()},
                   {"physics_rate_hz", s.model->config.physics_rate_hz},
                   {"stop", c.status.detail},
                   {"deviation", deviation(c.vehicle.rows)}},
                  out_dir / "compare.json");
  return c;
}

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
