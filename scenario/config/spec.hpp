#pragma once
// A scenario as data (quadsim's mjSpec; docs/architecture.md, "The typed spec"): plain
// structs for everything a scenario file holds, each listing its fields once in a
// describe() (fields/fields.hpp). A spec is read from YAML, overridden by key path,
// edited by sweeps and Python as typed values, written back as YAML, and compiled
// (scenario/config/scenario.hpp) into a runnable Scenario. It holds what a file says, not what
// follows from it: a PD's poles, not its gains; "hover", not a rotor speed.
//
// The model's own structs are used where the file writes them as they are (the airframe,
// a material, the sensors); the structs here are those the file writes otherwise.

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "quadsim/controllers/fuzzy_controller.hpp"
#include "quadsim/controllers/pd.hpp"
#include "quadsim/controllers/reference.hpp"
#include "quadsim/engine/sim.hpp"
#include "quadsim/fields/fields.hpp"
#include "quadsim/scenario/config/controller_registry.hpp"
#include "quadsim/scenario/config/error.hpp"
#include "quadsim/scenario/config/expectations.hpp"

namespace quadsim {

// Where a value of a spec came from: a file's line and column (0: the file as a whole),
// or an override's origin ("command line --set x=1") with no position.
struct SourcePosition {
  std::string file;
  int line = 0;
  int column = 0;
};

// The positions of a spec's values, by path, for messages about them: the file's, read
// once and shared by every copy of the spec, then what overrides and typed edits set.
class SourceMap {
 public:
  // The file's positions, as read.
  void set_read(std::map<FieldPath, SourcePosition> positions);
  // `path` was set by `origin` (an override, a sweep's draw): it and everything below it
  // are named by the origin from now on.
  void set_by(const FieldPath& path, const std::string& origin);
  // Where `path`, or the nearest value above it that has a position, came from.
  std::optional<SourcePosition> nearest(const FieldPath& path) const;
  // The origins of every override applied, for messages at the file's positions.
  const std::vector<std::string>& origins() const { return origins_; }

 private:
  std::shared_ptr<const std::map<FieldPath, SourcePosition>> read_;
  std::vector<std::pair<FieldPath, std::string>> set_;  // in the order set
  std::vector<std::string> origins_;
};

// A controller config kept as the file it was read from, so that an override reaches
// inside it and a writer names the file while nothing in it changed.
template <class T>
struct FileBacked {
  std::filesystem::path file;  // empty: written inline
  T value;
  T as_read;  // the value when the file was read
};
template <class T>
GroupRef make_group(FileBacked<T>& f) {
  GroupRef g = group_of(f.value);
  g.file = &f.file;
  g.unchanged_since_read = [&f] { return f.value == f.as_read; };
  g.mark_read = [&f] { f.as_read = f.value; };
  g.reset = [&f] { f = FileBacked<T>{}; };
  return g;
}

// The fuzzy controller's file (assets/rules/fuzzy.yaml), as written.
struct FuzzyTermSpec {
  std::string name;
  std::vector<double> triangular;   // [a, b, c], or
  std::vector<double> trapezoidal;  // [a, b, c, d], or
  std::vector<double> gaussian;     // [mean, sigma]: exactly one
  friend bool operator==(const FuzzyTermSpec&, const FuzzyTermSpec&) = default;
};
struct FuzzyInputSpec {
  double scale = 1.0;                  // the input's normalisation, in its unit
  std::vector<double> peaks;           // seven increasing peaks; empty: uniform on [-1, 1]
  std::vector<FuzzyTermSpec> terms;    // instead of peaks: terms of any shape
  friend bool operator==(const FuzzyInputSpec&, const FuzzyInputSpec&) = default;
};
struct FuzzyChannelSpec {
  std::filesystem::path rules;  // the CSV rule table, named relative to the config
  FuzzyInputSpec error, rate;
  OutputScale output;
  friend bool operator==(const FuzzyChannelSpec&, const FuzzyChannelSpec&) = default;
};
struct FuzzyChannelsSpec {
  FuzzyChannelSpec x, y, z, phi, theta, psi;
  friend bool operator==(const FuzzyChannelsSpec&, const FuzzyChannelsSpec&) = default;
};
struct FuzzyDesign {
  TNorm t_norm = TNorm::product;
  CascadeLimits limits;
  FuzzyChannelsSpec channels;
  friend bool operator==(const FuzzyDesign&, const FuzzyDesign&) = default;
};

// Who flies a vehicle: a controller type of the registry and its parameters.
struct ControllerSpec {
  ControllerSpec();  // pd, with the shipped design
  std::string type;
  ControllerParams params;
  // The registry that knows `type`: the scenario's (set whenever the spec is bound).
  const ControllerRegistry* registry = nullptr;
};

// An open_loop controller flying `table` (rows [t_s, w1, w2, w3, w4]).
ControllerSpec open_loop_controller(TimedTable table);

struct AirframeSpec {
  std::string preset = "luukkonen2011";  // the values the others start from (models/airframe.hpp)
  AirframeParams params;
};

struct InitialSpec {
  Eigen::Vector3d p_W_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_W_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d euler_deg = Eigen::Vector3d::Zero();  // [phi, theta, psi], ZYX [deg]
  Eigen::Vector3d w_B_rad_s = Eigen::Vector3d::Zero();
  RotorVector rotor_speeds_rad_s = RotorVector::Zero();
  bool hover = true;  // rotor speeds left to the controller: hover, or an open-loop table's first
};

struct SensorsSpec {
  SensorsConfig config;
  MeasurementSource measurement = MeasurementSource::truth;
};

struct VehicleSpec {
  std::string name = "vehicle";  // in a list of vehicles: unique, letters, digits, '_', '-', '.'
  AirframeSpec airframe;
  VehicleDesc vehicle;
  InitialSpec initial;
  SensorsSpec sensors;
  ControllerSpec controller;
  std::optional<ReferenceSpec> reference;  // none: hold the initial position and yaw
};

struct ObstacleSpec {
  std::string name;
  ObstacleShape shape = BoxShape{};
  Eigen::Vector3d p_W_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d euler_deg = Eigen::Vector3d::Zero();  // orientation of O, ZYX [deg]
  Material material;
};

struct TurbulenceSpec {
  std::optional<TurbulenceIntensity> intensity;  // exactly one of this
  std::optional<double> w20_m_s;                 // and this [m/s]
  double airspeed_floor_m_s = DrydenParams{}.airspeed_floor_m_s;
};

struct WindSpec {
  Eigen::Vector3d mean_W_m_s = Eigen::Vector3d::Zero();
  WindShear shear;
  TimedTable table_W_m_s;  // [t_s, wx, wy, wz]
  std::vector<DiscreteGust> gusts;
  std::optional<TurbulenceSpec> turbulence;
};

struct WorldSpec {
  Eigen::Vector3d g_W_m_s2{0.0, 0.0, -9.81};
  GroundDesc ground;
  std::vector<ObstacleSpec> obstacles;
  DownwashParams downwash;
  WindSpec wind;
  GroundEffectParams ground_effect;
  SiteParams site;
};

struct OutputsSpec {
  std::int64_t telemetry_decimation = 1;  // log every n-th physics tick (and t = 0) [ticks]
};

// An expectation, with the vehicle it judges (with several vehicles).
struct MinSeparationSpec {
  double min_m = 1.0;                  // [m]
  std::vector<std::string> vehicles;   // empty: every vehicle
};
using ExpectationKindSpec = std::variant<NoCollision, CollidesWith, FinalPosition, MaxTilt, MinClearance, MetricBound,
                                         MinSeparationSpec, MinBatteryVoltage, Landed, NoFlyAway, MinAltitude>;
template <>
struct VariantNames<ExpectationKindSpec> {
  static constexpr std::string_view tag = "";
  static constexpr std::string_view doc = "";
  static constexpr std::array<std::string_view, 11> names{
      "no_collision",   "collides_with",       "final_position", "max_tilt",     "min_clearance", "metric",
      "min_separation", "min_battery_voltage", "landed",         "no_fly_away", "min_altitude"};
};
struct ExpectationSpec {
  ExpectationKindSpec kind;
  std::string vehicle;  // with several vehicles: the one judged ("": every one, where that has a meaning)
  bool enabled = true;  // `no_collision: true` (false is no expectation: an error)
};

// A fault (engine/faults.hpp), with the vehicle it breaks.
struct FaultSpec {
  FaultKind kind = RotorStop{};
  std::string vehicle;  // with several vehicles: the one it breaks
  FaultTiming timing;
};

struct ScenarioSpec {
  ScenarioSpec();

  std::filesystem::path file;  // what relative paths are relative to; named in messages
  std::string name;            // default: the file's stem
  double duration_s = 10.0;
  std::uint64_t seed = 1;
  double physics_rate_hz = 1000.0;
  double control_rate_hz = 500.0;
  Backend backend = Backend::bullet;
  bool stop_on_first_contact = false;
  bool listed = false;                // the vehicles are listed under `vehicles:` (else one, at the root)
  std::vector<VehicleSpec> vehicles;  // at least one
  WorldSpec world;
  DivergenceLimits limits;
  OutputsSpec outputs;
  std::vector<ExpectationSpec> expectations;
  std::vector<FaultSpec> faults;

  std::shared_ptr<const ControllerRegistry> controllers;  // what `controller.type` names
  SourceMap sources;
};

// The fields (fields/fields.hpp); the spec's root is scenario_group().
void describe(Binder& b, FuzzyTermSpec& t);
void describe(Binder& b, FuzzyInputSpec& i);
void describe(Binder& b, FuzzyChannelSpec& c);
void describe(Binder& b, FuzzyChannelsSpec& c);
void describe(Binder& b, FuzzyDesign& d);
void describe(Binder& b, ControllerSpec& c);
GroupRef make_group(AirframeSpec& a);
void describe(Binder& b, InitialSpec& i);
void describe(Binder& b, SensorsSpec& s);
void describe(Binder& b, VehicleSpec& v);  // all but the name
void describe(Binder& b, ObstacleSpec& o);
void describe(Binder& b, TurbulenceSpec& t);
void describe(Binder& b, WindSpec& w);
void describe(Binder& b, WorldSpec& w);
void describe(Binder& b, OutputsSpec& o);
void describe(Binder& b, TimeWindow& w);
void describe(Binder& b, NoCollision& e);
void describe(Binder& b, CollidesWith& e);
void describe(Binder& b, FinalPosition& e);
void describe(Binder& b, MaxTilt& e);
void describe(Binder& b, MinClearance& e);
void describe(Binder& b, MinBatteryVoltage& e);
void describe(Binder& b, MetricBound& e);
void describe(Binder& b, MinSeparationSpec& e);
void describe(Binder& b, Landed& e);
void describe(Binder& b, NoFlyAway& e);
void describe(Binder& b, MinAltitude& e);
GroupRef make_group(ExpectationSpec& e);
void describe(Binder& b, FaultSpec& f);
void describe(Binder& b, ScenarioSpec& s);

// The whole spec as one mapping: the root of every path ("airframe.mass_kg").
GroupRef scenario_group(ScenarioSpec& spec);

// What reading a scenario takes besides its text.
struct LoadOptions {
  // Values replaced after the file is read, e.g. from the command line: read like the
  // file's own, in order of depth (a mapping before the keys below it), each named by
  // its origin in messages.
  std::vector<Override> overrides;
  // Read the scenario from the value at this key of the text's top mapping (a sweep
  // spec's inline scenario), its messages at the file's lines; "" reads the whole text.
  std::string root_key = "";
  // The controller types `controller.type` may name; default: default_controllers().
  std::shared_ptr<const ControllerRegistry> controllers = nullptr;
};

// Reads a scenario file as a spec (types, keys and files checked; ranges are compile's).
// Throws ScenarioError.
ScenarioSpec read_scenario_spec(const std::filesystem::path& file, const LoadOptions& options = {});
// The same from YAML text; `file` names it in messages and anchors its relative paths.
ScenarioSpec parse_scenario_spec(const std::string& yaml, const std::filesystem::path& file,
                                 const LoadOptions& options = {});

// Replaces the value at the override's key path, read from its YAML like a file's value.
// Throws ScenarioError at the override's origin (an unknown key path says the nearest key).
void apply_override(ScenarioSpec& spec, const Override& override);

// Sets the value at `key_path` from code (a sweep's draw, Python), named by `origin` in
// messages. Throws ScenarioError at the origin for an unknown path or a value of the wrong
// kind; its range is checked when the spec compiles.
void set_value(ScenarioSpec& spec, const std::string& key_path, const FieldValue& value, const std::string& origin);
// What the spec holds at `key_path` (a mapping or a list: none). Throws ScenarioError for
// an unknown path.
std::optional<FieldValue> value_at(ScenarioSpec& spec, const std::string& key_path);

// The numbers at a key path, defaults included: one for a number ("airframe.mass_kg"),
// each element of a list of numbers ("airframe.inertia_kg_m2"), none if the path names no
// number or does not exist.
std::vector<double> numbers_at(const ScenarioSpec& spec, const std::string& key_path);

// The spec as a YAML file that reads back to the same spec from any folder: what differs
// from the defaults, every file path absolute, a controller config that nothing changed
// as its file's name.
std::string scenario_yaml(const ScenarioSpec& spec);

// An airframe as a scenario's `airframe:` block, YAML: its preset and what differs from it.
std::string airframe_yaml(const AirframeSpec& airframe);

// A ScenarioError about these fields (first the main one), at the first one's position or
// the nearest value above it that has one, with the overrides applied named.
[[noreturn]] void fail_at(const ScenarioSpec& spec, const std::vector<FieldPath>& fields, const std::string& message);
// The same for a file read on its own (a controller config), with its positions.
[[noreturn]] void fail_at(const SourceMap& sources, const std::filesystem::path& file,
                          const std::vector<FieldPath>& fields, const std::string& message);

}  // namespace quadsim
