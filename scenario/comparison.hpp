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
#include "quadsim/scenario/scenario.hpp"
#include "quadsim/scenario/thinned.hpp"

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

}  // namespace quadsim
