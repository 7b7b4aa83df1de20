#pragma once
// What must hold after a run (a scenario's `expectations:`, docs/scenarios.md), as data.
// scenario/run/monitors.hpp evaluates them while the run goes.

#include <Eigen/Core>
#include <limits>
#include <string>
#include <variant>
#include <vector>

#include "quadsim/scenario/config/kinds.hpp"

namespace quadsim {

// Closed interval of sim time [s].
struct TimeWindow {
  double after_s = 0.0;
  double before_s = std::numeric_limits<double>::infinity();
  bool contains(double t_s) const { return t_s >= after_s && t_s <= before_s; }
};

// No contact begins inside the window, except with the ignored bodies (between two
// vehicles, with either of them ignored).
struct NoCollision {
  std::vector<std::string> ignore;  // body names: obstacles, "ground", vehicles
  TimeWindow window;
};

// A contact with `name` begins inside the window (touching `part` of the vehicle, if given).
struct CollidesWith {
  std::string name;  // body name: an obstacle, "ground", or another vehicle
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

// A tracking metric (controllers/metrics.hpp) of one signal against its reference is in
// [min, max]: at most max (a bound on the error), at least min (evidence that something
// disturbed the flight, e.g. another vehicle's wake).
struct MetricBound {
  TrackedSignal signal = TrackedSignal::z;
  MetricKind metric = MetricKind::overshoot_percent;
  double max = std::numeric_limits<double>::infinity();  // in the metric's unit: [%], [s], or the signal's [m] / [rad]
  double min = -std::numeric_limits<double>::infinity(); // the same unit
  double settling_band = 0.02;  // fraction of the step, for settling_time_s [-]
  double window_s = 1.0;        // trailing window, for steady_state_error [s]
  TimeWindow window;            // for rms_error and max_error
};

// The distance between the centres of mass of every pair of these vehicles stays >= min_m
// at every logged sample.
struct MinSeparation {
  std::vector<int> vehicles;  // indices, at least two
  double min_m = 1.0;         // [m]
};

// The battery's loaded voltage stays >= min_V at every logged sample inside the window
// (a vehicle with airframe.battery).
struct MinBatteryVoltage {
  double min_V = 0.0;  // [V]
  TimeWindow window;
};

// Failsafe behaviour after a fault (docs/faults.md). "Where the fault began" is the
// vehicle's position at the first logged row at which one of its faults is active.

// A touchdown (a contact with the ground begins) inside the window, within within_m
// horizontally of p_W_m (empty: where the fault began), the centre of mass coming down at
// no more than max_vertical_speed_m_s.
struct Landed {
  double within_m = 1.0;                    // horizontal distance [m]
  std::vector<double> p_W_m;                // x, y, z [m]; empty: where the fault began
  double max_vertical_speed_m_s = std::numeric_limits<double>::infinity();  // before the touchdown [m/s]
  TimeWindow window;
};

// Once a fault began, the vehicle stays within max_m horizontally of where it began.
struct NoFlyAway {
  double max_m = 5.0;  // [m]
};

// The centre of mass stays at z_W >= min_m at every logged sample inside the window.
struct MinAltitude {
  double min_m = 0.0;  // [m]
  TimeWindow window;
};

using ExpectationKind = std::variant<NoCollision, CollidesWith, FinalPosition, MaxTilt, MinClearance, MetricBound,
                                     MinSeparation, MinBatteryVoltage, Landed, NoFlyAway, MinAltitude>;

// Expectation::vehicle of one that judges every vehicle (the worst of them).
inline constexpr int kAllVehicles = -1;

struct Expectation {
  ExpectationKind kind;
  std::string label;  // one line for tables and reports, e.g. "collides_with wall in [1, 3] s"
  int vehicle = 0;    // the vehicle it judges, or kAllVehicles
};

struct ExpectationResult {
  std::string label;
  bool passed = false;
  double measured = 0.0;  // the value compared against the bound, in its unit (NaN: none)
  std::string detail;     // what was found, e.g. "first contact with wall at 1.23 s (rotor_1)"
};

}  // namespace quadsim
