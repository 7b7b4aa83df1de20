#include "apps/compare.hpp"

#include <iomanip>

#include "apps/plot.hpp"
#include "quadsim/scenario/run/comparison.hpp"
#include "quadsim/scenario/config/kinds.hpp"
#include "quadsim/scenario/run/exit_codes.hpp"

namespace quadsim {

namespace {

const std::string kBackends = "Bullet against analytical (RK4)";

// `what`: "Bullet against analytical (RK4)", "bullet against traj.csv".
void print_table(std::ostream& out, const Scenario& s, const VehicleComparison& v, bool several,
                 const std::string& what) {
  const double dt_ms = 1e3 * s.model->dt_s;
  out << s.name << (several ? " / " + v.name : "") << ": " << what << ", " << s.duration_s << " s\n"
      << std::left << std::setw(12) << "quantity" << std::setw(10) << "unit" << std::setw(14)
      << ("max @" + std::to_string(dt_ms).substr(0, 5) + "ms") << std::setw(14) << "rms" << std::setw(14) << "max @dt/2"
      << "ratio (first order: 2)\n";
  for (const ComparisonRow& r : v.rows) {
    out << std::setw(12) << r.quantity << std::setw(10) << r.unit << std::setw(14) << r.at_dt.max << std::setw(14)
        << r.at_dt.rms << std::setw(14) << r.at_half_dt.max << r.ratio() << '\n';
  }
}

void plot(const std::string& title, const std::string& what, std::span<const DeviationSample> samples,
          const std::filesystem::path& file) {
  const auto panel = [&](const char* label, double DeviationSample::*field) {
    PlotSeries series{"deviation", {}, {}};
    for (const DeviationSample& d : samples) {
      series.x.push_back(d.t_s);
      series.y.push_back(d.*field);
    }
    return PlotPanel{label, {series}};
  };
  Figure f;
  f.title = title + ": " + what;
  f.panels = {panel("position [m]", &DeviationSample::position_m),
              panel("velocity [m/s]", &DeviationSample::velocity_m_s),
              panel("attitude [rad]", &DeviationSample::attitude_rad),
              panel("body rate [rad/s]", &DeviationSample::body_rate_rad_s)};
  f.panel_height_px = 220;
  render_figure(f, file);
}

}  // namespace

int compare_command(const Scenario& scenario, const std::filesystem::path& out_dir, bool plots, std::ostream& out) {
  const ScenarioComparison c = compare_scenario(scenario, out_dir);
  const bool several = c.vehicles.size() > 1;
  std::string written;
  for (const VehicleComparison& v : c.vehicles) {
    print_table(out, scenario, v, several, kBackends);
    const std::string title = several ? scenario.name + " / " + v.name : scenario.name;
    if (plots) plot(title, kBackends, v.samples.items(), out_dir / ("deviation" + v.file_suffix + ".png"));
    written += " deviation" + v.file_suffix + ".csv," + (plots ? " deviation" + v.file_suffix + ".png," : "");
  }
  out << "wrote in " << out_dir.string() << ":" << written << " compare.json\n";
  if (c.at_dt.vehicle_contact) out << c.at_dt.bullet_status.detail << " (t = " << c.at_dt.bullet_status.t_s << " s)\n";
  if (c.diverged()) {
    out << "a backend diverged: " << c.at_dt.bullet_status.detail << " / " << c.at_dt.analytical_status.detail << '\n';
    return code(ExitCode::diverged);
  }
  return code(ExitCode::ok);
}

int compare_against_command(const Scenario& scenario, const Trajectory& trajectory,
                            const std::filesystem::path& out_dir, bool plots, std::optional<double> tolerance_m,
                            std::ostream& out) {
  const TrajectoryComparison c = compare_with_trajectory(scenario, trajectory, out_dir);
  const std::string what = std::string(name_of(scenario.model->config.backend)) + " against " + trajectory.file().string();
  print_table(out, scenario, c.vehicle, false, what);
  if (plots) plot(scenario.name, what, c.vehicle.samples.items(), out_dir / "deviation.png");
  out << "wrote in " << out_dir.string() << ": deviation.csv," << (plots ? " deviation.png," : "") << " compare.json\n";
  if (c.status.reason == StopReason::diverged) {
    out << "diverged: " << c.status.detail << '\n';
    return code(ExitCode::diverged);
  }
  const double max_m = c.vehicle.rows.front().at_dt.max;  // position
  if (tolerance_m && max_m > *tolerance_m) {
    out << "the position deviation " << max_m << " m exceeds the tolerance " << *tolerance_m << " m\n";
    return code(ExitCode::failed);
  }
  return code(ExitCode::ok);
}

}  // namespace quadsim
