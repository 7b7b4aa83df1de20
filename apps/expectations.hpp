#pragma once
// Evaluates a scenario's expectations (engine/scenario.hpp) on a finished run: the log,
// the contact history, and the obstacle geometry.

#include <Eigen/Core>
#include <span>
#include <string>
#include <vector>

#include "engine/scenario.hpp"
#include "engine/sim.hpp"

namespace quadsim {

struct ExpectationResult {
  std::string label;
  bool passed = false;
  double measured = 0.0;  // the value compared against the bound, in its unit (NaN: none)
  std::string detail;     // what was found, e.g. "first contact with wall at 1.23 s (rotor_1)"
};

struct FlightRecord {
  std::span<const LogRow> log;
  const std::vector<ContactEvent>& contacts;  // begin and end events
  double vehicle_radius_m;                    // bounding sphere about the centre of mass [m]
};

std::vector<ExpectationResult> evaluate_expectations(const Scenario& scenario, const FlightRecord& record);

// Radius of the sphere about the body origin that holds every vertex of the mesh [m].
double bounding_radius_m(const MeshAsset& mesh);

// Signed distance [m] from p_W to the surface of a primitive obstacle (negative inside).
// Throws std::invalid_argument for a mesh obstacle.
double distance_to_obstacle_m(const Obstacle& obstacle, const Eigen::Vector3d& p_W);

// One tracked signal and its reference, column by column from the log.
struct SignalSeries {
  std::vector<double> t_s, reference, actual;
};
SignalSeries signal_series(std::span<const LogRow> log, TrackedSignal signal);

}  // namespace quadsim
