#include "apps/compare.hpp"

#include <fstream>
#include <iomanip>

#include "apps/json_writer.hpp"
#include "apps/plot.hpp"
#include "apps/run_scenario.hpp"
#include "apps/telemetry.hpp"
#include "engine/compare.hpp"

namespace quadsim {

namespace {

namespace fs = std::filesystem;

BackendComparison compare_at(const Scenario& scenario, double physics_rate_hz) {
  SimConfig config = scenario.sim;
  config.physics_rate_hz = physics_rate_hz;
  // Log at the same instants at both rates, so the two comparisons sample alike.
  config.log_decimation =
      scenario.sim.log_decimation * static_cast<int>(physics_rate_hz / scenario.sim.physics_rate_hz);
  return compare_backends(
      config, [&] { return make_input_source(scenario); }, scenario.duration_s);
}

struct Row {
  const char* quantity;
  const char* unit;
  DeviationStats at_dt, at_half_dt;
};

std::vector<Row> rows(const TrajectoryDeviation& a, const TrajectoryDeviation& b) {
  return {{"position", "m", a.position_m, b.position_m},
          {"velocity", "m/s", a.velocity_m_s, b.velocity_m_s},
          {"attitude", "rad", a.attitude_rad, b.attitude_rad},
          {"body rate", "rad/s", a.body_rate_rad_s, b.body_rate_rad_s}};
}

void print_table(std::ostream& out, const Scenario& s, const std::vector<Row>& table) {
  const double dt_ms = 1e3 / s.sim.physics_rate_hz;
  out << s.name << ": Bullet against analytical (RK4), " << s.duration_s << " s\n"
      << std::left << std::setw(12) << "quantity" << std::setw(10) << "unit" << std::setw(14)
      << ("max @" + std::to_string(dt_ms).substr(0, 5) + "ms") << std::setw(14) << "rms" << std::setw(14) << "max @dt/2"
      << "ratio (first order: 2)\n";
  for (const Row& r : table) {
    out << std::setw(12) << r.quantity << std::setw(10) << r.unit << std::setw(14) << r.at_dt.max << std::setw(14)
        << r.at_dt.rms << std::setw(14) << r.at_half_dt.max
        << (r.at_half_dt.max > 0.0 ? r.at_dt.max / r.at_half_dt.max : 0.0) << '\n';
  }
}

void write_csv(const DeviationSeries& s, const fs::path& file) {
  std::ofstream out(file);
  out << "t,position_m,velocity_m_s,attitude_rad,body_rate_rad_s\n";
  for (std::size_t i = 0; i < s.t_s.size(); ++i) {
    std::string line;
    for (double v : {s.t_s[i], s.position_m[i], s.velocity_m_s[i], s.attitude_rad[i], s.body_rate_rad_s[i]}) {
      if (!line.empty()) line += ',';
      append_number(line, v);
    }
    out << line << '\n';
  }
  if (!out) throw OutputError("cannot write " + file.string());
}

void write_json(const Scenario& s, const std::vector<Row>& table, const BackendComparison& c, const fs::path& file) {
  std::ofstream out(file);
  JsonWriter j(out);
  j.begin_object().member("name", s.name).member("physics_rate_hz", s.sim.physics_rate_hz);
  j.member("bullet_stop", c.bullet_status.detail).member("analytical_stop", c.analytical_status.detail);
  j.key("deviation").begin_array();
  for (const Row& r : table) {
    j.begin_object()
        .member("quantity", r.quantity)
        .member("unit", r.unit)
        .member("max", r.at_dt.max)
        .member("rms", r.at_dt.rms)
        .member("max_half_dt", r.at_half_dt.max)
        .member("ratio", r.at_half_dt.max > 0.0 ? r.at_dt.max / r.at_half_dt.max : 0.0)
        .end_object();
  }
  j.end_array().end_object();
  out << '\n';
  if (!out) throw OutputError("cannot write " + file.string());
}

void plot(const Scenario& s, const DeviationSeries& d, const fs::path& file) {
  const auto panel = [&](const char* label, const std::vector<double>& y) {
    return PlotPanel{label, {PlotSeries{"Bullet - analytical", d.t_s, y, false}}};
  };
  Figure f;
  f.title = s.name + ": Bullet against analytical (RK4)";
  f.panels = {panel("position [m]", d.position_m), panel("velocity [m/s]", d.velocity_m_s),
              panel("attitude [rad]", d.attitude_rad), panel("body rate [rad/s]", d.body_rate_rad_s)};
  f.panel_height_px = 220;
  render_figure(f, file);
}

bool diverged(const BackendComparison& c) {
  return c.bullet_status.reason == StopReason::diverged || c.analytical_status.reason == StopReason::diverged;
}

}  // namespace

int compare_command(const Scenario& scenario, const fs::path& out_dir, bool plots, std::ostream& out) {
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw OutputError("cannot create output directory " + out_dir.string() + ": " + ec.message());
  const BackendComparison at_dt = compare_at(scenario, scenario.sim.physics_rate_hz);
  const BackendComparison at_half_dt = compare_at(scenario, 2.0 * scenario.sim.physics_rate_hz);
  const std::vector<Row> table = rows(at_dt.deviation, at_half_dt.deviation);
  print_table(out, scenario, table);
  write_csv(at_dt.deviation.series, out_dir / "deviation.csv");
  write_json(scenario, table, at_dt, out_dir / "compare.json");
  if (plots) plot(scenario, at_dt.deviation.series, out_dir / "deviation.png");
  out << "wrote " << (out_dir / "deviation.csv").string() << ", compare.json" << (plots ? " and deviation.png" : "")
      << '\n';
  if (diverged(at_dt) || diverged(at_half_dt)) {
    out << "a backend diverged: " << at_dt.bullet_status.detail << " / " << at_dt.analytical_status.detail << '\n';
    return 3;
  }
  return 0;
}

}  // namespace quadsim
