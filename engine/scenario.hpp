#pragma once
// Scenario files (YAML, docs/scenarios.md): everything one run needs, i.e. the world and
// vehicle (a SimConfig), who flies it, what it should follow, for how long, and what
// must hold afterwards (expectations). load_scenario validates the whole file before
// anything runs, so that a bad file fails with one "file:line:column: message".

#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "controllers/reference.hpp"
#include "engine/input.hpp"
#include "engine/sim.hpp"

namespace quadsim {

// Every problem with a scenario file; what() is "<file>:<line>:<column>: <message>" (or
// "<file>: <message>" when there is no position, e.g. a missing file).
class ScenarioError : public std::runtime_error {
 public:
  using runtime_error::runtime_error;
};

enum class ControllerKind { pd, fuzzy, open_loop };

struct ControllerSpec {
  ControllerKind kind = ControllerKind::pd;
  // PD design or fuzzy config; empty means the default for the kind
  // (assets/rules/pd.yaml, assets/rules/fuzzy.yaml).
  std::filesystem::path config_file;
  // The controller's model mass is m (1 + mass_error) while the airframe keeps m: the
  // robustness runs' model error [-].
  double mass_error = 0.0;
  std::vector<RotorSpeedRow> rotor_speeds;  // open_loop only
};

// Closed interval of sim time [s].
struct TimeWindow {
  double after_s = 0.0;
  double before_s = std::numeric_limits<double>::infinity();
  bool contains(double t_s) const { return t_s >= after_s && t_s <= before_s; }
};

// No contact begins inside the window, except with the ignored bodies.
struct NoCollision {
  std::vector<std::string> ignore;  // obstacle names, or "ground"
  TimeWindow window;
};

// A contact with `name` begins inside the window (touching `part` of the vehicle, if given).
struct CollidesWith {
  std::string name;  // obstacle name, or "ground"
  std::string part;  // vehicle mesh part, e.g. "rotor_4"; empty: any
  TimeWindow window;
};

// |p_W(t_end) - p_W_m| <= tolerance_m at the last logged sample.
struct FinalPosition {
  Eigen::Vector3d p_W_m = Eigen::Vector3d::Zero();  // [m]
  double tolerance_m = 0.1;                         // [m]
};

// The tilt, the angle between z_B and z_W (acos(cos phi cos theta)), stays <= max_deg.
struct MaxTilt {
  double max_deg = 10.0;  // [deg]
  TimeWindow window;
};

// Distance from the vehicle's bounding sphere (centred on the centre of mass) to each
// named primitive obstacle stays >= min_m at every logged sample.
struct MinClearance {
  std::vector<std::string> obstacles;  // empty: every obstacle
  double min_m = 0.2;                  // [m]
};

enum class TrackedSignal { x, y, z, phi, theta, psi };
enum class MetricKind { overshoot_percent, settling_time_s, rise_time_s, steady_state_error, rms_error, max_error };

// A tracking metric (controllers/metrics.hpp) of one signal against its reference is <= max.
struct MetricBound {
  TrackedSignal signal = TrackedSignal::z;
  MetricKind metric = MetricKind::overshoot_percent;
  double max = 0.0;             // in the metric's unit: [%], [s], or the signal's [m] / [rad]
  double settling_band = 0.02;  // fraction of the step, for settling_time_s [-]
  double window_s = 1.0;        // trailing window, for steady_state_error [s]
  TimeWindow window;            // for rms_error and max_error
};

using ExpectationKind = std::variant<NoCollision, CollidesWith, FinalPosition, MaxTilt, MinClearance, MetricBound>;

struct Expectation {
  ExpectationKind kind;
  std::string label;  // one line for tables and reports, e.g. "collides_with wall in [1, 3] s"
};

struct Scenario {
  std::filesystem::path file;
  std::string name;          // default: the file's stem
  SimConfig sim;             // the world, vehicle, rates, sensors, seed, decimation
  double duration_s = 10.0;  // [s]
  ControllerSpec controller;
  ReferenceSpec reference;  // default: hold the initial position and yaw
  std::vector<Expectation> expectations;
};

// Reads and validates a scenario: schema, types and ranges, the SimConfig (make_model's
// checks, rates included), meshes, and the controller config. Throws ScenarioError.
Scenario load_scenario(const std::filesystem::path& file);

// The input source the scenario describes: the controller with its config loaded and
// its own state, driven by the reference; or the open-loop table. Throws
// std::runtime_error for an unreadable controller config.
InputSource make_input_source(const Scenario& scenario);

const char* to_string(ControllerKind kind);
const char* to_string(TrackedSignal signal);
const char* to_string(MetricKind metric);

}  // namespace quadsim
