#pragma once
// Scenario-layer internal: the columns of a logged trajectory read by the telemetry's
// names (t, x, y, z, the attitude as phi, theta, psi or qw, qx, qy, qz, optionally vx, vy,
// vz and p, q, r), which a mapping renames; shared by the trajectory a run is compared
// with (trajectory.hpp) and the flight log a fit reads (flight_log.hpp).

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "quadsim/scenario/config/detail/csv_table.hpp"
#include "quadsim/scenario/run/trajectory.hpp"

namespace quadsim::detail {

// The columns of a table, by the telemetry names.
class Columns {
 public:
  Columns(const csv::Table& table, const std::map<std::string, std::string>& rename);

  std::optional<std::size_t> find(const std::string& name) const;
  bool has_all(std::initializer_list<const char*> names) const;
  // The column's index, else an error at the header naming it (and `alternative`).
  std::size_t require(const std::string& name, const std::string& alternative = "") const;

 private:
  const csv::Table& table_;
  const csv::Line& header_;
  const std::map<std::string, std::string>& rename_;
};

struct StateRows {
  std::vector<TrajectoryPoint> points;
  bool has_velocity = false, has_body_rate = false;
};

// Every row's time and state (velocity and body rate zero where the table has none):
// each row as wide as the header, every field a finite number, times increasing, at
// least two rows. Throws ScenarioError at the line and column at fault.
StateRows read_state_rows(const csv::Table& table, const Columns& columns);

}  // namespace quadsim::detail
