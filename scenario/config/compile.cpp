// A spec made into a runnable Scenario (scenario/config/scenario.hpp): every field's range, the
// checks that span fields, the controllers compiled by their registry, the expectations
// resolved against the world's names, and the engine's model built. Every problem is one
// ScenarioError at the position of the field it names (scenario/config/spec.hpp fail_at).

#include <algorithm>
#include <cctype>
#include <numbers>
#include <sstream>

#include "quadsim/fields/config_error.hpp"
#include "quadsim/scenario/config/detail/schema.hpp"
#include "quadsim/scenario/config/kinds.hpp"
#include "quadsim/scenario/config/scenario.hpp"

namespace quadsim {

namespace {

namespace fs = std::filesystem;
using schema::format_number;
using schema::in_quotes;
using schema::join;
using schema::Keys;

// Beyond 2^53 ticks, tick * dt no longer tells consecutive ticks apart.
constexpr double kMaxTicks = 9007199254740992.0;
// A steady-state window holds its samples: at most this many logged rows (64 MiB).
constexpr double kMaxWindowRows = 4194304.0;

FieldPath key(std::string_view k) { return FieldPath() / k; }

// Where vehicle i's keys are: at the root of a one-vehicle file, else in its entry.
FieldPath vehicle_at(const ScenarioSpec& s, std::size_t i) { return s.listed ? key("vehicles")[i] : FieldPath(); }

[[noreturn]] void fail(const ScenarioSpec& s, const ConfigError& e) {
  fail_at(s, e.fields(), in_quotes(e.field().str()) + " " + e.reason());
}

// Runs `check`; a ConfigError it throws names a field below `at`.
template <class Check>
void below(const FieldPath& at, Check&& check) {
  try {
    check();
  } catch (const ConfigError& e) {
    throw e.prefixed(at);
  }
}

// --- the spec's own checks -----------------------------------------------------------------

// A vehicle's name names its telemetry file too: letters, digits, '_', '-' and '.'.
void check_vehicle_name(const std::string& name, const FieldPath& at) {
  const bool plain = !name.empty() && std::all_of(name.begin(), name.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.';
  });
  if (!plain || name == "." || name == "..") {
    throw ConfigError(at, "must be letters, digits, '_', '-' or '.' (got " + in_quotes(name) + ")");
  }
}

void check_turbulence(const std::optional<TurbulenceSpec>& t, const FieldPath& at) {
  if (t && t->intensity.has_value() == t->w20_m_s.has_value()) {
    throw ConfigError(at, "needs one of 'intensity' (light, moderate, severe) and 'w20_m_s'");
  }
}

void check_spec(const ScenarioSpec& s) {
  const double ticks = s.duration_s * s.physics_rate_hz;
  if (ticks > kMaxTicks) {
    throw ConfigError(key("duration_s"), "is " + format_number(ticks) +
                                             " physics ticks; at most 2^53 = 9.0072e+15 can be told apart",
                      {key("physics_rate_hz")});
  }
  if (s.vehicles.empty()) throw ConfigError(key("vehicles"), "must be a list of vehicles");
  for (std::size_t i = 0; i < s.vehicles.size(); ++i) {
    const VehicleSpec& v = s.vehicles[i];
    if (s.listed) check_vehicle_name(v.name, vehicle_at(s, i) / "name");
    if (v.reference) below(vehicle_at(s, i) / "reference", [&] { validate(*v.reference); });
  }
  check_turbulence(s.world.wind.turbulence, key("world") / "wind" / "turbulence");
}

// --- the pilots --------------------------------------------------------------------------

AxisReference hold(const InitialCondition& ic) {
  AxisReference a;
  a.x = ic.state.p_W.x();
  a.y = ic.state.p_W.y();
  a.z = ic.state.p_W.z();
  a.psi = euler_from_rotation(ic.state.q_WB.toRotationMatrix()).z();
  return a;
}

std::shared_ptr<const ControllerDesign> compile_controller(const ScenarioSpec& s, std::size_t i) {
  const ControllerSpec& c = s.vehicles[i].controller;
  const ControllerType* type = s.controllers->find(c.type);
  const FieldPath at = vehicle_at(s, i) / "controller";
  if (!type) throw ConfigError(at / "type", "names no registered controller type (got " + in_quotes(c.type) + ")");
  const ControllerContext context{s.vehicles[i].airframe.params, s.world.g_W_m_s2.norm(), 1.0 / s.control_rate_hz,
                                  static_cast<int>(i), site_origin(s.world.site)};
  std::shared_ptr<const ControllerDesign> design;
  below(at, [&] { design = type->compile(c.params, context); });
  return design;
}

// --- the model -----------------------------------------------------------------------------

InitialCondition initial_condition(const VehicleSpec& v, const ControllerDesign& design, double g_m_s2) {
  const InitialSpec& i = v.initial;
  InitialCondition ic;
  ic.state.p_W = i.p_W_m;
  ic.state.v_W = i.v_W_m_s;
  ic.state.q_WB = quaternion_from_euler(i.euler_deg * kDegToRad);
  ic.state.w_B = i.w_B_rad_s;
  const std::optional<RotorVector> table = design.initial_rotor_speeds_rad_s();
  if (!i.hover) {
    ic.rotor_speeds_rad_s = i.rotor_speeds_rad_s;
  } else {
    ic.rotor_speeds_rad_s = table ? *table : RotorVector::Constant(hover_rotor_speed_rad_s(v.airframe.params, g_m_s2));
  }
  return ic;
}

Obstacle obstacle(const ObstacleSpec& o) {
  Obstacle out;
  out.name = o.name;
  out.shape = o.shape;
  out.p_W_m = o.p_W_m;
  out.q_WO = quaternion_from_euler(o.euler_deg * kDegToRad);
  out.material = o.material;
  return out;
}

WindParams wind(const WindSpec& w) {
  WindParams out;
  out.mean_W_m_s = w.mean_W_m_s;
  out.shear = w.shear;
  for (const std::vector<double>& r : w.table_W_m_s.rows) out.table_W_m_s.push_back({r[0], Eigen::Vector3d(r[1], r[2], r[3])});
  out.gusts = w.gusts;
  if (w.turbulence) {
    const TurbulenceSpec& t = *w.turbulence;
    out.turbulence.enabled = true;
    out.turbulence.w20_m_s = t.intensity ? w20_m_s(*t.intensity) : *t.w20_m_s;
    out.turbulence.airspeed_floor_m_s = t.airspeed_floor_m_s;
  }
  return out;
}

// The default mesh follows the airframe (docs/airframes.md): its layout's file
// (meshes/quadcopter_x.glb for "x"), scaled by l / 0.225 m so that its rotors sit at the
// arm length. A mesh the scenario names, or scales, is its own.
VehicleDesc vehicle_for_airframe(VehicleDesc vehicle, const AirframeParams& airframe) {
  const VehicleDesc default_vehicle;
  if (vehicle.mesh_file != default_vehicle.mesh_file || vehicle.mesh_scale != default_vehicle.mesh_scale) {
    return vehicle;
  }
  if (airframe.layout == RotorLayout::x) vehicle.mesh_file = asset_path("meshes/quadcopter_x.glb");
  vehicle.mesh_scale = airframe.arm_length_m / kDefaultMeshArm_m;
  return vehicle;
}

SimConfig sim_config(const ScenarioSpec& s, const std::vector<Pilot>& pilots) {
  SimConfig c;
  c.world.g_W_m_s2 = s.world.g_W_m_s2;
  c.world.ground = s.world.ground;
  for (const ObstacleSpec& o : s.world.obstacles) c.world.obstacles.push_back(obstacle(o));
  c.downwash = s.world.downwash;
  c.wind = wind(s.world.wind);
  c.ground_effect = s.world.ground_effect;
  c.site = s.world.site;
  c.backend = s.backend;
  c.physics_rate_hz = s.physics_rate_hz;
  c.control_rate_hz = s.control_rate_hz;
  c.seed = s.seed;
  c.stop_on_first_contact = s.stop_on_first_contact;
  c.limits = s.limits;
  c.vehicles.clear();
  for (std::size_t i = 0; i < s.vehicles.size(); ++i) {
    const VehicleSpec& v = s.vehicles[i];
    VehicleConfig& vc = c.vehicles.emplace_back();
    if (s.listed) vc.name = v.name;
    vc.airframe = v.airframe.params;
    vc.vehicle = vehicle_for_airframe(v.vehicle, vc.airframe);
    vc.sensors = v.sensors.config;
    vc.measurement = v.sensors.measurement;
    vc.initial = initial_condition(v, *pilots[i].design, s.world.g_W_m_s2.norm());
  }
  return c;
}

// The engine names a vehicle's fields "vehicles[i].<field>", as a file that lists its
// vehicles does; a one-vehicle file has them at its root. Below that, the engine's names
// are the keys.
FieldPath spec_field(const ScenarioSpec& s, const FieldPath& engine_field) {
  std::vector<FieldPath::Part> parts = engine_field.parts();
  FieldPath out;
  std::size_t first = 0;
  if (!s.listed && parts.size() >= 2 && parts[0].key == "vehicles" && parts[1].is_index()) first = 2;
  for (std::size_t i = first; i < parts.size(); ++i) out = parts[i].is_index() ? out[parts[i].index] : out / parts[i].key;
  return out;
}

// The key that named a mesh file.
FieldPath mesh_key(const ScenarioSpec& s, const fs::path& file) {
  for (std::size_t j = 0; j < s.world.obstacles.size(); ++j) {
    const auto* mesh = std::get_if<MeshShape>(&s.world.obstacles[j].shape);
    if (mesh && mesh->file == file) return (key("world") / "obstacles")[j] / "file";
  }
  for (std::size_t i = 0; i < s.vehicles.size(); ++i) {
    if (s.vehicles[i].vehicle.mesh_file == file) return vehicle_at(s, i) / "vehicle" / "mesh";
  }
  return key("vehicle") / "mesh";
}

std::shared_ptr<const SimModel> build_model(const ScenarioSpec& s, const SimConfig& config) {
  try {
    return std::make_shared<const SimModel>(make_model(config));
  } catch (const ConfigError& e) {
    std::vector<FieldPath> fields;
    for (const FieldPath& f : e.fields()) fields.push_back(spec_field(s, f));
    fail_at(s, fields, in_quotes(fields.front().str()) + " " + e.reason());
  } catch (const MeshError& e) {
    fail_at(s, {mesh_key(s, e.file())}, e.what());
  }
}

// --- the expectations --------------------------------------------------------------------

// What an expectation may name: the world's bodies and the vehicles. A name that names
// nothing is reported as such, at the name.
struct Names {
  const ScenarioSpec& spec;
  const WorldDesc& world;
  std::vector<std::string> vehicles;
  bool several() const { return vehicles.size() > 1; }
  [[noreturn]] void fail(const FieldPath& at, const std::string& message) const { fail_at(spec, {at}, message); }
};

std::string closest_of(const std::string& name, const std::vector<std::string>& list) {
  return std::string(schema::closest(name, Keys(list.begin(), list.end())));
}

std::string describe(const TimeWindow& w) {
  if (w.after_s == 0.0 && w.before_s == kInf) return "";
  if (w.before_s == kInf) return " after " + format_number(w.after_s) + " s";
  return " in [" + format_number(w.after_s) + ", " + format_number(w.before_s) + "] s";
}

void check_window(const TimeWindow& w, const FieldPath& at) {
  if (!(w.before_s >= w.after_s)) {
    throw ConfigError(at / "before_s", "must be >= " + format_number(w.after_s) + " (got " + format_number(w.before_s) + ")");
  }
}

// A body a vehicle can touch: an obstacle, the ground, or another vehicle.
void check_body_name(const std::string& name, const Names& names, const FieldPath& at) {
  std::vector<std::string> bodies{kGroundName};
  for (const Obstacle& o : names.world.obstacles) bodies.push_back(o.name);
  if (names.several()) bodies.insert(bodies.end(), names.vehicles.begin(), names.vehicles.end());
  if (std::find(bodies.begin(), bodies.end(), name) == bodies.end()) {
    const char* what = names.several() ? "no obstacle or vehicle named " : "no obstacle named ";
    names.fail(at, what + in_quotes(name) + "; did you mean " + in_quotes(closest_of(name, bodies)) + "?");
  }
}

// The vehicle an expectation or a fault names at `at`/vehicle, else every vehicle (or the
// only one); `required` with several vehicles when all of them has no meaning.
int named_vehicle(const std::string& vehicle, const Names& names, bool required, const FieldPath& at) {
  if (!names.several()) {
    if (!vehicle.empty()) throw ConfigError(at / "vehicle", "names a vehicle, but the scenario has only one");
    return 0;
  }
  if (vehicle.empty()) {
    if (required) throw ConfigError(at, "needs a 'vehicle' with several vehicles");
    return kAllVehicles;
  }
  const auto it = std::find(names.vehicles.begin(), names.vehicles.end(), vehicle);
  if (it == names.vehicles.end()) {
    names.fail(at / "vehicle", "no vehicle named " + in_quotes(vehicle) + "; did you mean " +
                                   in_quotes(closest_of(vehicle, names.vehicles)) + "?");
  }
  return static_cast<int>(it - names.vehicles.begin());
}


struct Compiled {
  ExpectationKind kind;
  std::string label;
  int vehicle;
};

Compiled compile_one(const ExpectationSpec& e, const NoCollision& k, const Names& names, const FieldPath& at) {
  if (!e.enabled) throw ConfigError(at, "must be true or a mapping (leave it out to allow contacts)");
  for (std::size_t i = 0; i < k.ignore.size(); ++i) check_body_name(k.ignore[i], names, (at / "ignore")[i]);
  check_window(k.window, at);
  std::string label = "no_collision" + describe(k.window);
  if (!k.ignore.empty()) label += " (ignoring " + join(Keys(k.ignore.begin(), k.ignore.end())) + ")";
  return {k, label, named_vehicle(e.vehicle, names, false, at)};
}

Compiled compile_one(const ExpectationSpec& e, const CollidesWith& k, const Names& names, const FieldPath& at) {
  check_body_name(k.name, names, at / "name");
  check_window(k.window, at);
  const int vehicle = named_vehicle(e.vehicle, names, false, at);
  if (vehicle >= 0 && names.vehicles[static_cast<std::size_t>(vehicle)] == k.name) {
    names.fail(at / "name", "a vehicle cannot collide with itself");
  }
  return {k, "collides_with " + k.name + (k.part.empty() ? "" : " (" + k.part + ")") + describe(k.window), vehicle};
}

Compiled compile_one(const ExpectationSpec& e, const FinalPosition& k, const Names& names, const FieldPath& at) {
  std::ostringstream label;
  label << "final_position (" << k.p_W_m.x() << ", " << k.p_W_m.y() << ", " << k.p_W_m.z() << ") +- " << k.tolerance_m
        << " m";
  return {k, label.str(), named_vehicle(e.vehicle, names, true, at)};
}

Compiled compile_one(const ExpectationSpec& e, const MaxTilt& k, const Names& names, const FieldPath& at) {
  check_window(k.window, at);
  return {k, "max_tilt " + format_number(k.max_deg) + " deg" + describe(k.window), named_vehicle(e.vehicle, names, false, at)};
}

// Clearance is analytic, so only primitive obstacles qualify.
Compiled compile_one(const ExpectationSpec& e, const MinClearance& k, const Names& names, const FieldPath& at) {
  std::vector<std::string> primitives;
  for (const Obstacle& o : names.world.obstacles) {
    if (!std::holds_alternative<MeshShape>(o.shape)) primitives.push_back(o.name);
  }
  MinClearance out = k;
  for (std::size_t i = 0; i < k.obstacles.size(); ++i) {
    if (std::find(primitives.begin(), primitives.end(), k.obstacles[i]) != primitives.end()) continue;
    const FieldPath named = (at / "obstacles")[i];
    if (primitives.empty()) names.fail(named, "min_clearance needs primitive obstacles (mesh obstacles have no analytic distance)");
    names.fail(named, "no primitive obstacle named " + in_quotes(k.obstacles[i]) +
                          " (mesh obstacles have no analytic distance); did you mean " +
                          in_quotes(closest_of(k.obstacles[i], primitives)) + "?");
  }
  if (out.obstacles.empty()) out.obstacles = primitives;
  if (out.obstacles.empty()) names.fail(at, "min_clearance: the world has no primitive obstacles");
  return {out, "min_clearance " + format_number(k.min_m) + " m to " + join(Keys(out.obstacles.begin(), out.obstacles.end())),
          named_vehicle(e.vehicle, names, false, at)};
}

Compiled compile_one(const ExpectationSpec& e, const MetricBound& k, const Names& names, const FieldPath& at) {
  const bool has_max = k.max != kInf, has_min = k.min != -kInf;
  if (!has_max && !has_min) throw ConfigError(at, "needs 'max', 'min' or both");
  if (has_min && !(k.min >= 0.0 && k.min <= k.max)) {
    throw ConfigError(at / "min", "must be in [0, " + format_number(k.max) + "] (got " + format_number(k.min) + ")");
  }
  check_window(k.window, at);
  const std::string metric = std::string(name_of(k.signal)) + "." + std::string(name_of(k.metric));
  std::string label = metric + " <= " + format_number(k.max);
  if (!has_max) label = metric + " >= " + format_number(k.min);
  if (has_max && has_min) label = format_number(k.min) + " <= " + label;
  return {k, label + describe(k.window), named_vehicle(e.vehicle, names, true, at)};
}

// Every judged vehicle has a battery.
Compiled compile_one(const ExpectationSpec& e, const MinBatteryVoltage& k, const Names& names, const FieldPath& at) {
  check_window(k.window, at);
  const int vehicle = named_vehicle(e.vehicle, names, false, at);
  for (std::size_t v = 0; v < names.vehicles.size(); ++v) {
    if (vehicle != kAllVehicles && static_cast<int>(v) != vehicle) continue;
    if (names.spec.vehicles[v].airframe.params.battery) continue;
    names.fail(at, "min_battery_voltage needs airframe.battery" +
                       (names.several() ? " (vehicle " + in_quotes(names.vehicles[v]) + " has none)" : std::string()));
  }
  return {k, "min_battery_voltage " + format_number(k.min_V) + " V" + describe(k.window), vehicle};
}

// Whether a fault of the spec breaks vehicle v (or, for kAllVehicles, each vehicle).
bool faulted(const Names& names, int vehicle) {
  const auto breaks = [&](std::size_t v) {
    return std::any_of(names.spec.faults.begin(), names.spec.faults.end(), [&](const FaultSpec& f) {
      return !names.several() || f.vehicle == names.vehicles[v];
    });
  };
  if (vehicle != kAllVehicles) return breaks(static_cast<std::size_t>(vehicle));
  for (std::size_t v = 0; v < names.vehicles.size(); ++v) {
    if (!breaks(v)) return false;
  }
  return true;
}

// "Where the fault began" needs a fault of each judged vehicle.
void require_fault(const Names& names, int vehicle, const FieldPath& at, const std::string& what) {
  if (!faulted(names, vehicle)) names.fail(at, what + " needs a fault of its vehicle (`faults:`), where it is measured from");
}

Compiled compile_one(const ExpectationSpec& e, const Landed& k, const Names& names, const FieldPath& at) {
  check_window(k.window, at);
  const int vehicle = named_vehicle(e.vehicle, names, false, at);
  std::string from = "of where the fault began";
  if (k.p_W_m.empty()) {
    require_fault(names, vehicle, at, "landed without p_W_m");
  } else if (k.p_W_m.size() != 3) {
    throw ConfigError(at / "p_W_m", "must be 3 numbers, x, y, z (got " + std::to_string(k.p_W_m.size()) + ")");
  } else {
    from = "of (" + format_number(k.p_W_m[0]) + ", " + format_number(k.p_W_m[1]) + ")";
  }
  std::string label = "landed within " + format_number(k.within_m) + " m " + from;
  if (k.max_vertical_speed_m_s != kInf) label += " at <= " + format_number(k.max_vertical_speed_m_s) + " m/s";
  return {k, label + describe(k.window), vehicle};
}

Compiled compile_one(const ExpectationSpec& e, const NoFlyAway& k, const Names& names, const FieldPath& at) {
  const int vehicle = named_vehicle(e.vehicle, names, false, at);
  require_fault(names, vehicle, at, "no_fly_away");
  return {k, "no_fly_away " + format_number(k.max_m) + " m from where the fault began", vehicle};
}

Compiled compile_one(const ExpectationSpec& e, const MinAltitude& k, const Names& names, const FieldPath& at) {
  check_window(k.window, at);
  return {k, "min_altitude " + format_number(k.min_m) + " m" + describe(k.window),
          named_vehicle(e.vehicle, names, false, at)};
}

// Between the listed vehicles, else between every pair.
Compiled compile_one(const ExpectationSpec&, const MinSeparationSpec& k, const Names& names, const FieldPath& at) {
  if (!names.several()) names.fail(at, "min_separation needs at least two vehicles");
  MinSeparation out;
  out.min_m = k.min_m;
  std::string which = "all pairs";
  if (!k.vehicles.empty()) {
    if (k.vehicles.size() < 2) throw ConfigError(at / "vehicles", "must name at least two vehicles");
    for (std::size_t i = 0; i < k.vehicles.size(); ++i) {
      const auto it = std::find(names.vehicles.begin(), names.vehicles.end(), k.vehicles[i]);
      if (it == names.vehicles.end()) {
        names.fail((at / "vehicles")[i], "no vehicle named " + in_quotes(k.vehicles[i]) + "; did you mean " +
                                             in_quotes(closest_of(k.vehicles[i], names.vehicles)) + "?");
      }
      out.vehicles.push_back(static_cast<int>(it - names.vehicles.begin()));
    }
    which = join(Keys(k.vehicles.begin(), k.vehicles.end()));
  } else {
    for (std::size_t i = 0; i < names.vehicles.size(); ++i) out.vehicles.push_back(static_cast<int>(i));
  }
  return {out, "min_separation " + format_number(k.min_m) + " m (" + which + ")", kAllVehicles};
}

Names names_of(const ScenarioSpec& s, const SimConfig& config) {
  Names names{s, config.world, {}};
  for (const VehicleConfig& v : config.vehicles) names.vehicles.push_back(v.name);
  return names;
}

// --- the faults ----------------------------------------------------------------------------

// A sensor fault reaches the controller only if it reads that sensor from quadsim.
void check_reaches(const ScenarioSpec& s, const FaultSpec& f, int vehicle, const FieldPath& at) {
  const std::optional<std::string_view> sensor = fault_sensor(f.kind);
  const ControllerSpec& c = s.vehicles[static_cast<std::size_t>(vehicle)].controller;
  const ControllerType* type = s.controllers->find(c.type);
  if (!sensor || !type || !type->simulated_sensors) return;
  const SimulatedSensors simulated = type->simulated_sensors(c.params);
  if (std::find(simulated.sensors.begin(), simulated.sensors.end(), *sensor) == simulated.sensors.end()) return;
  throw ConfigError(at / "kind", std::string(VariantNames<FaultKind>::names[f.kind.index()]) + " cannot reach " +
                                     simulated.by + ", which makes its own " + std::string(*sensor) +
                                     " from the state quadsim sends (docs/faults.md)");
}

std::vector<Fault> compile_faults(const ScenarioSpec& s, const SimConfig& config) {
  const Names names = names_of(s, config);
  std::vector<Fault> out;
  for (std::size_t i = 0; i < s.faults.size(); ++i) {
    const FaultSpec& f = s.faults[i];
    const int vehicle = named_vehicle(f.vehicle, names, true, key("faults")[i]);
    check_reaches(s, f, vehicle, key("faults")[i]);
    out.push_back({f.kind, vehicle, f.timing});
  }
  return out;
}

std::vector<Expectation> compile_expectations(const ScenarioSpec& s, const SimConfig& config) {
  const Names names = names_of(s, config);
  std::vector<Expectation> out;
  for (std::size_t i = 0; i < s.expectations.size(); ++i) {
    const ExpectationSpec& e = s.expectations[i];
    const FieldPath at = key("expectations")[i] / VariantNames<ExpectationKindSpec>::names[e.kind.index()];
    const Compiled c = std::visit([&](const auto& kind) { return compile_one(e, kind, names, at); }, e.kind);
    std::string label = c.label;
    if (names.several() && c.vehicle >= 0) label = names.vehicles[static_cast<std::size_t>(c.vehicle)] + ": " + label;
    out.push_back({c.kind, label, c.vehicle});
  }
  return out;
}

void check_windows(const Scenario& s) {
  const double rows_per_s = 1.0 / (s.model->dt_s * s.telemetry_decimation);
  for (std::size_t i = 0; i < s.expectations.size(); ++i) {
    const auto* bound = std::get_if<MetricBound>(&s.expectations[i].kind);
    if (!bound || bound->metric != MetricKind::steady_state_error) continue;
    const double rows = std::min(bound->window_s, s.duration_s) * rows_per_s;
    if (rows > kMaxWindowRows) {
      throw ConfigError(key("expectations")[i] / "metric" / "window_s",
                        "holds " + format_number(rows) + " logged rows; at most " + format_number(kMaxWindowRows) +
                            " (shorten window_s or raise outputs.telemetry_decimation)");
    }
  }
}

}  // namespace

Scenario compile(const ScenarioSpec& spec) {
  auto owned = std::make_shared<ScenarioSpec>(spec);
  const ScenarioSpec& s = *owned;
  Scenario out;
  try {
    check_fields(scenario_group(*owned));
    check_spec(s);
    for (std::size_t i = 0; i < s.vehicles.size(); ++i) {
      const VehicleSpec& v = s.vehicles[i];
      std::shared_ptr<const ControllerDesign> design = compile_controller(s, i);  // first: it checks the type
      out.pilots.push_back({v.controller.type, display_name(*s.controllers->find(v.controller.type)),
                            std::move(design), ReferenceSpec{}});
    }
    SimConfig config = sim_config(s, out.pilots);
    config.faults = compile_faults(s, config);
    for (std::size_t i = 0; i < s.vehicles.size(); ++i) {
      const std::optional<ReferenceSpec>& r = s.vehicles[i].reference;
      out.pilots[i].reference = r ? *r : ReferenceSpec{hold(config.vehicles[i].initial)};
    }
    out.expectations = compile_expectations(s, config);
    out.file = s.file;
    out.name = s.name;
    out.duration_s = s.duration_s;
    out.telemetry_decimation = static_cast<int>(s.outputs.telemetry_decimation);
    out.model = build_model(s, config);
    check_windows(out);
  } catch (const ConfigError& e) {
    fail(s, e);
  }
  out.spec = std::move(owned);
  return out;
}

Scenario load_scenario(const fs::path& file, const LoadOptions& options) {
  return compile(read_scenario_spec(file, options));
}

Scenario parse_scenario(const std::string& yaml, const fs::path& file, const LoadOptions& options) {
  return compile(parse_scenario_spec(yaml, file, options));
}

std::string resolved_scenario_yaml(const Scenario& scenario) { return scenario_yaml(*scenario.spec); }

std::vector<double> numbers_at(const Scenario& scenario, const std::string& key_path) {
  return numbers_at(*scenario.spec, key_path);
}

std::vector<InputSource> make_inputs(const Scenario& s, std::optional<std::uint64_t> seed) {
  std::vector<InputSource> inputs;
  for (const Pilot& pilot : s.pilots) {
    inputs.push_back(pilot.design->input(reference_function(pilot.reference), seed.value_or(s.model->config.seed)));
  }
  return inputs;
}

Reference initial_reference(const Scenario& s, int vehicle) {
  const Pilot& pilot = s.pilots[static_cast<std::size_t>(vehicle)];
  if (!pilot.design->follows_reference()) return Reference{};
  return reference_at(pilot.reference, 0.0);
}

Reference final_reference(const Scenario& s, int vehicle) {
  const Pilot& pilot = s.pilots[static_cast<std::size_t>(vehicle)];
  if (!pilot.design->follows_reference()) return Reference{};
  const SimModel& m = *s.model;
  // The last logged tick L; its row carries the set point of the last control tick
  // before it (the row follows the tick's integration), or the initial one at L = 0.
  const std::int64_t n = ticks_in(m, s.duration_s);
  const std::int64_t last_row = n / s.telemetry_decimation * s.telemetry_decimation;
  if (last_row == 0) return initial_reference(s, vehicle);
  const std::int64_t control_tick = (last_row - 1) / m.control_period_ticks * m.control_period_ticks;
  return reference_at(pilot.reference, static_cast<double>(control_tick) * m.dt_s);
}

}  // namespace quadsim
