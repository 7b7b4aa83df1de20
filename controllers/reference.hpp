#pragma once
// Reference generators: pure functions of time t [s] that give the set point
// (controllers/interface.hpp Reference). Scenario files describe them
// (scenario/config/config_files.hpp reads them).

#include <Eigen/Core>
#include <functional>
#include <string>
#include <variant>
#include <vector>

#include "quadsim/controllers/interface.hpp"
#include "quadsim/fields/fields.hpp"

namespace quadsim {

// value = initial for t < t_s, final from t_s on.
struct StepSignal {
  double t_s = 0.0;
  double initial = 0.0;
  double final = 0.0;
};
// value = offset + amplitude sin(frequency t + phase).
struct SineSignal {
  double amplitude = 0.0;
  double frequency_rad_s = 0.0;
  double phase_rad = 0.0;
  double offset = 0.0;
};
// value = initial before t_start_s, final after t_end_s, linear in between.
struct RampSignal {
  double t_start_s = 0.0;
  double t_end_s = 1.0;
  double initial = 0.0;
  double final = 0.0;
};
// A constant is a double.
using ScalarSignal = std::variant<double, StepSignal, SineSignal, RampSignal>;
template <>
struct VariantNames<ScalarSignal> {
  static constexpr std::string_view tag = "type";
  static constexpr std::string_view doc = "the signal's shape; a plain number is a constant";
  static constexpr std::array<std::string_view, 4> names{"", "step", "sine", "ramp"};
  static constexpr bool scalar = true;  // a number is the constant alternative
};

double evaluate(const ScalarSignal& signal, double t_s);

// One scalar signal per axis: x, y, z [m] and yaw [rad]. With attitude_direct, phi and
// theta (and psi) are attitude set points tracked directly, and only z is held.
struct AxisReference {
  ScalarSignal x = 0.0, y = 0.0, z = 0.0, psi = 0.0;
  bool attitude_direct = false;
  ScalarSignal phi = 0.0, theta = 0.0;
};

struct Waypoint {
  Eigen::Vector3d p_W_m = Eigen::Vector3d::Zero();  // [m]
  double psi_rad = 0.0;                             // [rad]
  double dwell_s = 0.0;                             // time held at this point [s]
};

// Holds each waypoint for its dwell time, then travels in a straight line to the next at
// travel_speed_m_s (0: jumps), and holds the last one forever.
struct WaypointReference {
  std::vector<Waypoint> waypoints;  // at least one
  double travel_speed_m_s = 0.0;    // [m/s]
  double t_start_s = 0.0;           // time at which the first dwell begins [s]
};

// p_W(t) = center + radius (cos a, sin a, 0) with a = phase + angular_rate (t - t_start),
// from t_start on; before it, held at the start point.
struct CircleReference {
  Eigen::Vector3d center_W_m = Eigen::Vector3d::Zero();  // [m]
  double radius_m = 1.0;
  double angular_rate_rad_s = 0.5;
  double phase_rad = 0.0;
  double t_start_s = 0.0;
  double psi_rad = 0.0;  // held yaw [rad]
};

// A circle that climbs: p_W(t) = circle + (0, 0, climb_rate (t - t_start)).
struct HelixReference {
  Eigen::Vector3d center_W_m = Eigen::Vector3d::Zero();  // [m]
  double radius_m = 1.0;
  double angular_rate_rad_s = 0.5;
  double phase_rad = 0.0;
  double climb_rate_m_s = 0.0;
  double t_start_s = 0.0;
  double psi_rad = 0.0;  // held yaw [rad]
};

// Lemniscate of Gerono in the horizontal plane, from t_start on (held before):
//   p_W = center + (a sin(w s), (a/2) sin(2 w s), 0),  s = t - t_start,  a = half_width.
struct FigureEightReference {
  Eigen::Vector3d center_W_m = Eigen::Vector3d::Zero();  // [m]
  double half_width_m = 1.0;
  double angular_rate_rad_s = 0.5;
  double t_start_s = 0.0;
  double psi_rad = 0.0;
};

// A minimum-snap trajectory through the points (controllers/min_snap.hpp), from rest at
// the first at t_start to rest at the last, each segment timed by the straight distance
// at speed_m_s (at least min_segment_s); its velocity and acceleration are fed forward.
struct MinSnapPoint {
  Eigen::Vector3d p_W_m = Eigen::Vector3d::Zero();  // [m]
};
struct MinSnapReference {
  std::vector<MinSnapPoint> points;  // at least two
  double speed_m_s = 1.0;            // the time allocation's mean speed [m/s]
  double min_segment_s = 0.5;        // [s]
  double t_start_s = 0.0;            // [s]
  double psi_rad = 0.0;              // held yaw [rad]
};

using ReferenceSpec = std::variant<AxisReference, WaypointReference, CircleReference, HelixReference,
                                   FigureEightReference, MinSnapReference>;
template <>
struct VariantNames<ReferenceSpec> {
  static constexpr std::string_view tag = "type";
  static constexpr std::string_view doc = "the reference's shape";
  static constexpr std::array<std::string_view, 6> names{"axes",   "waypoints",    "circle",
                                                         "helix", "figure_eight", "min_snap"};
};

// The fields, their units and ranges (fields/fields.hpp).
void describe(Binder& b, StepSignal& s);
void describe(Binder& b, SineSignal& s);
void describe(Binder& b, RampSignal& s);
void describe(Binder& b, AxisReference& a);
void describe(Binder& b, Waypoint& w);
void describe(Binder& b, WaypointReference& w);
void describe(Binder& b, CircleReference& c);
void describe(Binder& b, HelixReference& h);
void describe(Binder& b, FigureEightReference& f);
void describe(Binder& b, MinSnapPoint& p);
void describe(Binder& b, MinSnapReference& m);

// What its fields' ranges cannot say: a ramp that ends after it starts, at least one
// waypoint, two minimum-snap points. Throws ConfigError naming the field (relative to the reference).
void validate(const ReferenceSpec& spec);

Reference reference_at(const ReferenceSpec& spec, double t_s);

// The same as a function of time, with what can be computed once (a minimum-snap
// trajectory's polynomials) computed once: what a run follows.
std::function<Reference(double t_s)> reference_function(const ReferenceSpec& spec);

}  // namespace quadsim
