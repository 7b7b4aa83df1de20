#pragma once
// A trajectory computed elsewhere (your own model, docs/compare.md), read from CSV and
// interpolated onto a run's time base: linear for position, velocity and body rate,
// slerp for attitude. Columns are named as in telemetry.csv: t, x, y, z; the attitude as
// Euler angles phi, theta, psi (ZYX, docs/conventions.md) or as a quaternion qw, qx, qy,
// qz (q_WB); optionally vx, vy, vz and p, q, r. A mapping renames any of them.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "quadsim/models/rigid_body.hpp"

namespace quadsim {

struct TrajectoryPoint {
  double t_s = 0.0;
  RigidBodyState state;
};

class Trajectory {
 public:
  // `columns` maps a telemetry column name to the file's ("x" -> "pos_x"). Throws
  // ScenarioError at the file's line and column: a missing column, a field that is not a
  // finite number, times that do not increase, fewer than two rows.
  static Trajectory load(const std::filesystem::path& file, const std::map<std::string, std::string>& columns = {});

  const std::filesystem::path& file() const { return file_; }
  double begin_s() const { return points_.front().t_s; }
  double end_s() const { return points_.back().t_s; }
  bool has_velocity() const { return has_velocity_; }
  bool has_body_rate() const { return has_body_rate_; }
  // The state at t in [begin_s, end_s]; velocity and body rate zero where the file has none.
  RigidBodyState at(double t_s) const;

 private:
  std::filesystem::path file_;
  std::vector<TrajectoryPoint> points_;
  bool has_velocity_ = false, has_body_rate_ = false;
};

}  // namespace quadsim
