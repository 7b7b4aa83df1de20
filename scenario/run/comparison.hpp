#pragma once
// Bullet against the analytical model for a scenario (`quadsim compare`): both backends
// with the same force model, motors, sensors and controllers, at the scenario's physics
// rate and at twice it, compared at the scenario's logged ticks as they run, every vehicle
// on its own until two vehicles touch. Writes deviation.csv (streamed; one per vehicle,
// deviation_NAME.csv, with several) and compare.json.

#include <filesystem>
#include <span>
#include <vector>

#include "quadsim/engine/compare.hpp"
#include "quadsim/scenario/config/scenario.hpp"
#include "quadsim/scenario/run/thinned.hpp"
#include "quadsim/scenario/run/trajectory.hpp"

namespace quadsim {

// One quantity's deviation at dt and at dt/2, of one vehicle.
struct ComparisonRow {
  const char* quantity;
  const char* unit;
  DeviationStats at_dt, at_half_dt;
  double ratio() const { return at_half_dt.max > 0.0 ? at_dt.max / at_half_dt.max : 0.0; }  // first order: 2
};

struct VehicleComparison {
  std::string name;
  std::string file_suffix;              // "" or "_NAME" (vehicle_file_suffix)
  std::vector<ComparisonRow> rows;      // position, velocity, attitude, body rate
  Thinned<DeviationSample> samples{1};  // at dt, for plots
};

struct ScenarioComparison {
  BackendComparison at_dt, at_half_dt;
  std::vector<VehicleComparison> vehicles;
  bool diverged() const;
};

// Runs both comparisons and writes out_dir/deviation.csv and out_dir/compare.json.
// Throws OutputError for outputs that cannot be written.
ScenarioComparison compare_scenario(const Scenario& scenario, const std::filesystem::path& out_dir);

// A one-vehicle scenario on its own backend against a trajectory computed elsewhere
// (`quadsim compare --against`), at its physics rate and at twice it, compared at its
// logged ticks with the trajectory interpolated there. Rows: position, attitude, and
// velocity and body rate when the trajectory has them.
struct TrajectoryComparison {
  VehicleComparison vehicle;
  RunStatus status;  // the run at the scenario's rate
};

// Writes out_dir/deviation.csv and out_dir/compare.json. Throws ScenarioError naming the
// trajectory's file if it does not cover [0, duration_s] or the scenario has several
// vehicles, and OutputError for outputs that cannot be written.
TrajectoryComparison compare_with_trajectory(const Scenario& scenario, const Trajectory& trajectory,
                                             const std::filesystem::path& out_dir);

}  // namespace quadsim
