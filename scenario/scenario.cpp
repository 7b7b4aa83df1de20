// Scenario files, read through the schema reader (scenario/detail/schema.hpp): every
// mapping names its keys, every value is read by its key path, and problems found later
// by the engine or the models (a ConfigError names a field) point at the field's line.

#include "quadsim/scenario/scenario.hpp"

#include <algorithm>
#include <cctype>
#include <numbers>

#include "quadsim/models/config_error.hpp"
#include "quadsim/scenario/config_files.hpp"
#include "quadsim/scenario/detail/readers.hpp"
#include "quadsim/scenario/detail/schema.hpp"

namespace quadsim {

namespace {

namespace fs = std::filesystem;
using namespace schema;

constexpr double kDegToRad = std::numbers::pi / 180.0;
// Beyond 2^53 ticks, tick * dt no longer tells consecutive ticks apart.
constexpr double kMaxTicks = 9007199254740992.0;
// A steady-state window holds its samples: at most this many logged rows (64 MiB).
constexpr double kMaxWindowRows = 4194304.0;
// Meshes are single precision: a scale stays well inside float's range.
constexpr Range kMeshScale{0.0, 1e6, true};

const Keys kRootKeys{"name",     "duration_s", "seed",       "physics_rate_hz",       "control_rate_hz",
                     "backend",  "airframe",   "vehicle",    "initial",               "world",
                     "sensors",  "limits",     "vehicles",   "stop_on_first_contact", "controller",
                     "reference", "outputs",   "expectations"};
// What describes one vehicle: at the root of a one-vehicle file, or in each entry of
// `vehicles:` (with its name).
const Keys kVehicleKeys{"airframe", "vehicle", "initial", "sensors", "controller", "reference"};

// What the reader learnt besides the scenario: which key named each mesh file, so that a
// MeshError (which names its file) points at that key.
struct ReadContext {
  std::vector<std::pair<fs::path, std::string>> mesh_keys;
};

// --- airframe, vehicle, world ------------------------------------------------------------

const Keys kAirframeKeys{"preset",
                         "mass_kg",
                         "arm_length_m",
                         "thrust_coeff_N_s2",
                         "drag_torque_coeff_Nm_s2",
                         "rotor_inertia_kg_m2",
                         "rotor_radius_m",
                         "rotor_height_m",
                         "rotor_drag_coeff_kg",
                         "inertia_kg_m2",
                         "linear_drag_kg_s",
                         "motor"};
const Keys kPresets{"luukkonen2011"};

// The only preset so far; a name keeps scenarios readable and leaves room for more.
AirframeParams preset(const std::string&) { return luukkonen2011(); }

// Ranges are the models' validate(); it runs with make_model and names the field.
AirframeParams read_airframe(const Value& v) {
  if (v.is_scalar()) return preset(v.choice(kPresets));
  const Map m(v, kAirframeKeys);
  AirframeParams a = preset(m.choice("preset", "luukkonen2011", kPresets));
  a.mass_kg = m.number("mass_kg", a.mass_kg);
  a.arm_length_m = m.number("arm_length_m", a.arm_length_m);
  a.thrust_coeff_N_s2 = m.number("thrust_coeff_N_s2", a.thrust_coeff_N_s2);
  a.drag_torque_coeff_Nm_s2 = m.number("drag_torque_coeff_Nm_s2", a.drag_torque_coeff_Nm_s2);
  a.rotor_inertia_kg_m2 = m.number("rotor_inertia_kg_m2", a.rotor_inertia_kg_m2);
  a.rotor_radius_m = m.number("rotor_radius_m", a.rotor_radius_m);
  a.rotor_height_m = m.number("rotor_height_m", a.rotor_height_m);
  a.rotor_drag_coeff_kg = m.number("rotor_drag_coeff_kg", a.rotor_drag_coeff_kg);
  a.inertia_kg_m2 = m.vector3("inertia_kg_m2", a.inertia_kg_m2);
  a.linear_drag_kg_s = m.vector3("linear_drag_kg_s", a.linear_drag_kg_s);
  const Map motor = m.map("motor", {"w_max_rad_s", "time_constant_s", "idle_throttle"});
  a.motor.w_max_rad_s = motor.number("w_max_rad_s", a.motor.w_max_rad_s);
  a.motor.time_constant_s = motor.number("time_constant_s", a.motor.time_constant_s);
  a.motor.idle_throttle = motor.number("idle_throttle", a.motor.idle_throttle);
  return a;
}

Material read_material(const Map& parent, const Material& fallback) {
  const Map m = parent.map("material", {"friction", "restitution"});
  return {m.number("friction", fallback.friction), m.number("restitution", fallback.restitution)};
}

Eigen::Quaterniond read_euler_deg(const Map& m) {
  return quaternion_from_euler(m.vector3("euler_deg", Eigen::Vector3d::Zero()) * kDegToRad);
}

fs::path mesh_file(const Map& m, std::string_view key, ReadContext& ctx) {
  const fs::path file = m.require(key).existing_file();
  ctx.mesh_keys.emplace_back(file, m.path(key));
  return file;
}

VehicleDesc read_vehicle(const Map& root, ReadContext& ctx) {
  VehicleDesc v;
  const Map m = root.map("vehicle", {"mesh", "mesh_scale", "collision_margin_m", "material"});
  if (m.has("mesh")) v.mesh_file = mesh_file(m, "mesh", ctx);
  v.mesh_scale = m.number("mesh_scale", v.mesh_scale, kMeshScale);
  v.collision_margin_m = m.number("collision_margin_m", v.collision_margin_m);
  v.material = read_material(m, v.material);
  return v;
}

const Keys kShapes{"box", "sphere", "cylinder", "capsule", "mesh"};

Keys obstacle_keys(std::string_view shape) {
  Keys keys{"name", "shape", "p_W_m", "euler_deg", "material"};
  const auto add = [&](std::initializer_list<std::string_view> more) { keys.insert(keys.end(), more); };
  if (shape == "box") add({"half_extents_m"});
  if (shape == "sphere") add({"radius_m"});
  if (shape == "cylinder" || shape == "capsule") add({"radius_m", "half_height_m"});
  if (shape == "mesh") add({"file", "scale"});
  return keys;
}

// Sizes are checked here (make_model would too, but names the field "shape.<key>").
ObstacleShape read_shape(const Map& m, const std::string& shape, ReadContext& ctx) {
  const auto size = [&](std::string_view key, double fallback) { return m.number(key, fallback, kPositive); };
  if (shape == "box") return BoxShape{m.vector3("half_extents_m", BoxShape{}.half_extents_m, kPositive)};
  if (shape == "sphere") return SphereShape{size("radius_m", SphereShape{}.radius_m)};
  if (shape == "cylinder") {
    return CylinderShape{size("radius_m", CylinderShape{}.radius_m),
                         size("half_height_m", CylinderShape{}.half_height_m)};
  }
  if (shape == "capsule") {
    return CapsuleShape{size("radius_m", CapsuleShape{}.radius_m), size("half_height_m", CapsuleShape{}.half_height_m)};
  }
  return MeshShape{mesh_file(m, "file", ctx), m.number("scale", 1.0, kMeshScale)};
}

Obstacle read_obstacle(const Value& v, ReadContext& ctx) {
  std::string shape;
  const Map m = tagged_map(v, "shape", kShapes, obstacle_keys, shape);
  Obstacle o;
  o.name = m.text("name");
  o.shape = read_shape(m, shape, ctx);
  o.p_W_m = m.vector3("p_W_m", o.p_W_m);
  o.q_WO = read_euler_deg(m);
  o.material = read_material(m, o.material);
  return o;
}

DownwashParams read_downwash(const Map& world) {
  DownwashParams d;
  const Map m = world.map("downwash", {"enabled", "air_density_kg_m3", "range_m", "spreading_rate"});
  d.enabled = m.boolean("enabled", d.enabled);
  d.air_density_kg_m3 = m.number("air_density_kg_m3", d.air_density_kg_m3, kPositive);
  d.range_m = m.number("range_m", d.range_m, kPositive);
  d.spreading_rate = m.number("spreading_rate", d.spreading_rate, kPositive);
  return d;
}

Keys shear_keys(std::string_view law) {
  if (law == "power") return {"law", "exponent", "reference_height_m"};
  if (law == "log") return {"law", "roughness_m", "reference_height_m"};
  return {"law"};
}

WindShear read_shear(const Map& wind) {
  WindShear s;
  if (!wind.has("shear")) return s;
  const auto& laws = EnumNames<ShearLaw>::names;
  std::string law;
  const Map m = tagged_map(wind.at("shear"), "law", Keys(laws.begin(), laws.end()), shear_keys, law);
  s.law = enum_named<ShearLaw>(law);
  s.reference_height_m = m.number("reference_height_m", s.reference_height_m, kPositive);
  s.exponent = m.number("exponent", s.exponent, Range{0.0, 1.0});
  s.roughness_m = m.number("roughness_m", s.roughness_m, kPositive);
  return s;
}

// A table written inline: a non-empty list of rows of `width` numbers in `range`, time
// first and strictly increasing; `shape` names a row in messages.
std::vector<std::vector<double>> timed_rows(const Value& v, std::size_t width, Range range, const char* shape) {
  if (!v.is_sequence() || v.size() == 0) {
    v.fail(in_quotes(v.path()) + " must be a list of " + shape + " rows or {file: CSV}");
  }
  std::vector<std::vector<double>> rows;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Value row = v.element(i);
    std::vector<double> r = row.numbers(width, range);
    if (!rows.empty() && !(r[0] > rows.back()[0])) row.fail(in_quotes(row.path()) + ": times must increase");
    rows.push_back(std::move(r));
  }
  return rows;
}

// Inline rows [t_s, wx, wy, wz], or {file: a CSV table}.
std::vector<WindRow> read_wind_table(const Map& wind) {
  const Value v = wind.at("table");
  if (!v.present()) return {};
  if (v.is_map()) return load_wind_table(Map(v, {"file"}).require("file").existing_file());
  std::vector<WindRow> rows;
  for (const std::vector<double>& r : timed_rows(v, 4, kAny, "[t_s, wx, wy, wz]")) {
    rows.push_back({r[0], Eigen::Vector3d(r[1], r[2], r[3])});
  }
  return rows;
}

DiscreteGust read_gust(const Value& v) {
  const Map m(v, {"amplitude_m_s", "length_m", "start_s", "speed_m_s"});
  DiscreteGust g;
  g.amplitude_W_m_s = m.require("amplitude_m_s").vector3();
  g.length_m = m.require("length_m").vector3(kPositive);
  g.start_s = m.vector3("start_s", g.start_s);
  g.speed_m_s = m.required_number("speed_m_s", kPositive);
  return g;
}

DrydenParams read_turbulence(const Map& wind) {
  DrydenParams d;
  if (!wind.has("turbulence")) return d;
  const Map m = wind.map("turbulence", {"intensity", "w20_m_s", "airspeed_floor_m_s"});
  d.enabled = true;
  if (m.has("intensity") == m.has("w20_m_s")) {
    m.value().fail(in_quotes(m.path()) + " needs one of 'intensity' (light, moderate, severe) and 'w20_m_s'");
  }
  d.w20_m_s = m.has("w20_m_s") ? m.required_number("w20_m_s", kNonNegative)
                               : w20_m_s(read_enum<TurbulenceIntensity>(m.at("intensity")));
  d.airspeed_floor_m_s = m.number("airspeed_floor_m_s", d.airspeed_floor_m_s, kPositive);
  return d;
}

WindParams read_wind(const Map& world) {
  WindParams w;
  const Map m = world.map("wind", {"mean_W_m_s", "shear", "table", "gusts", "turbulence"});
  w.mean_W_m_s = m.vector3("mean_W_m_s", w.mean_W_m_s);
  w.shear = read_shear(m);
  w.table = read_wind_table(m);
  if (m.has("gusts")) {
    const Value list = m.at("gusts");
    if (!list.is_sequence()) list.fail(in_quotes(list.path()) + " must be a list");
    for (std::size_t i = 0; i < list.size(); ++i) w.gusts.push_back(read_gust(list.element(i)));
  }
  w.turbulence = read_turbulence(m);
  return w;
}

GroundEffectParams read_ground_effect(const Map& world) {
  GroundEffectParams g;
  const Map m = world.map("ground_effect", {"enabled", "min_height_ratio", "max_height_ratio"});
  g.enabled = m.boolean("enabled", g.enabled);
  g.min_height_ratio = m.number("min_height_ratio", g.min_height_ratio, Range{0.3, kInf});
  g.max_height_ratio = m.number("max_height_ratio", g.max_height_ratio, kPositive);
  return g;
}

// The world, the downwash between the vehicles in it, its wind and its ground effect.
void read_world(const Map& root, ReadContext& ctx, SimConfig& c) {
  WorldDesc& w = c.world;
  const Map m = root.map("world", {"g_W_m_s2", "ground", "obstacles", "downwash", "wind", "ground_effect"});
  c.downwash = read_downwash(m);
  c.wind = read_wind(m);
  c.ground_effect = read_ground_effect(m);
  w.g_W_m_s2 = m.vector3("g_W_m_s2", w.g_W_m_s2);
  const Map g = m.map("ground", {"enabled", "height_m", "half_size_m", "material"});
  w.ground.enabled = g.boolean("enabled", w.ground.enabled);
  w.ground.height_m = g.number("height_m", w.ground.height_m);
  w.ground.half_size_m = g.number("half_size_m", w.ground.half_size_m);
  w.ground.material = read_material(g, w.ground.material);
  if (!m.has("obstacles")) return;
  const Value list = m.at("obstacles");
  if (!list.is_sequence()) list.fail(in_quotes(list.path()) + " must be a list");
  for (std::size_t i = 0; i < list.size(); ++i) w.obstacles.push_back(read_obstacle(list.element(i), ctx));
}

// --- initial state, sensors, limits --------------------------------------------------------

RotorVector read_rotor_speeds(const Value& v, double hover_rad_s) {
  if (v.is_sequence()) {
    const std::vector<double> w = v.numbers(4, kNonNegative);
    return {w[0], w[1], w[2], w[3]};
  }
  if (v.is_scalar() && v.text() == "hover") return RotorVector::Constant(hover_rad_s);
  return RotorVector::Constant(v.number(kNonNegative));
}

// Rotor speeds start at `w_default` (hover, or an open-loop table's first speeds) unless
// the file says otherwise.
InitialCondition read_initial(const Map& root, const AirframeParams& airframe, double g_m_s2,
                              const RotorVector& w_default) {
  InitialCondition ic;
  ic.w_rad_s = w_default;
  const Map m = root.map("initial", {"p_W_m", "v_W_m_s", "euler_deg", "w_B_rad_s", "rotor_speeds_rad_s"});
  ic.state.p_W = m.vector3("p_W_m", ic.state.p_W);
  ic.state.v_W = m.vector3("v_W_m_s", ic.state.v_W);
  ic.state.q_WB = read_euler_deg(m);
  ic.state.w_B = m.vector3("w_B_rad_s", ic.state.w_B);
  if (m.has("rotor_speeds_rad_s")) {
    ic.w_rad_s = read_rotor_speeds(m.at("rotor_speeds_rad_s"), hover_rotor_speed_rad_s(airframe, g_m_s2));
  }
  return ic;
}

void read_sensors(const Map& root, VehicleConfig& v) {
  const Map m = root.map("sensors", {"noise", "measurement", "truth", "imu", "pose", "rangefinder"});
  SensorsConfig& s = v.sensors;
  s.noise = m.boolean("noise", s.noise);
  if (m.has("measurement")) v.measurement = read_enum<MeasurementSource>(m.at("measurement"));
  s.truth.rate_hz = m.map("truth", {"rate_hz"}).number("rate_hz", s.truth.rate_hz);
  const Map i = m.map("imu", {"rate_hz", "gyro_noise_density_rad_s_rthz", "gyro_bias_walk_rad_s2_rthz",
                              "accel_noise_density_m_s2_rthz", "accel_bias_walk_m_s3_rthz"});
  s.imu.rate_hz = i.number("rate_hz", s.imu.rate_hz);
  s.imu.gyro_noise_density_rad_s_rthz =
      i.number("gyro_noise_density_rad_s_rthz", s.imu.gyro_noise_density_rad_s_rthz, kNonNegative);
  s.imu.gyro_bias_walk_rad_s2_rthz =
      i.number("gyro_bias_walk_rad_s2_rthz", s.imu.gyro_bias_walk_rad_s2_rthz, kNonNegative);
  s.imu.accel_noise_density_m_s2_rthz =
      i.number("accel_noise_density_m_s2_rthz", s.imu.accel_noise_density_m_s2_rthz, kNonNegative);
  s.imu.accel_bias_walk_m_s3_rthz =
      i.number("accel_bias_walk_m_s3_rthz", s.imu.accel_bias_walk_m_s3_rthz, kNonNegative);
  const Map p = m.map("pose", {"rate_hz", "position_noise_m", "velocity_noise_m_s", "attitude_noise_rad"});
  s.pose.rate_hz = p.number("rate_hz", s.pose.rate_hz);
  s.pose.position_noise_m = p.number("position_noise_m", s.pose.position_noise_m, kNonNegative);
  s.pose.velocity_noise_m_s = p.number("velocity_noise_m_s", s.pose.velocity_noise_m_s, kNonNegative);
  s.pose.attitude_noise_rad = p.number("attitude_noise_rad", s.pose.attitude_noise_rad, kNonNegative);
  const Map r = m.map("rangefinder", {"rate_hz", "p_B_m", "max_range_m", "noise_m"});
  s.rangefinder.rate_hz = r.number("rate_hz", s.rangefinder.rate_hz);
  s.rangefinder.p_B_m = r.vector3("p_B_m", s.rangefinder.p_B_m);
  s.rangefinder.max_range_m = r.number("max_range_m", s.rangefinder.max_range_m);
  s.rangefinder.noise_m = r.number("noise_m", s.rangefinder.noise_m, kNonNegative);
}

DivergenceLimits read_limits(const Map& root) {
  DivergenceLimits l;
  const Map m = root.map("limits", {"max_position_m", "max_body_rate_rad_s"});
  l.max_position_m = m.number("max_position_m", l.max_position_m);
  l.max_body_rate_rad_s = m.number("max_body_rate_rad_s", l.max_body_rate_rad_s);
  return l;
}

// --- controller and reference ------------------------------------------------------------

const Keys kControllerKinds{EnumNames<ControllerKind>::names.begin(), EnumNames<ControllerKind>::names.end()};

Keys controller_keys(std::string_view kind) {
  if (kind == "open_loop") return {"type", "rotor_speeds_rad_s"};
  return {"type", "config", "mass_error"};
}

RotorSpeedTable read_rotor_table(const Value& v) {
  if (v.is_map()) return load_rotor_speed_table(Map(v, {"file"}).require("file").existing_file());
  std::vector<RotorSpeedRow> rows;
  for (const std::vector<double>& w : timed_rows(v, 5, kNonNegative, "[t_s, w1, w2, w3, w4]")) {
    rows.push_back({w[0], RotorVector(w[1], w[2], w[3], w[4])});
  }
  return RotorSpeedTable(std::move(rows));
}

ControllerSpec read_controller(const Map& root, const AirframeParams& airframe, double g_m_s2) {
  ControllerSpec c;
  std::string kind = "pd";
  const Value v = root.at("controller");
  const Map m = root.has("controller") ? tagged_map(v, "type", kControllerKinds, controller_keys, kind)
                                       : Map(v, controller_keys(kind));
  c.kind = enum_named<ControllerKind>(kind);
  if (c.kind == ControllerKind::open_loop) {
    c.law = read_rotor_table(m.require("rotor_speeds_rad_s"));
    return c;
  }
  c.mass_error = m.number("mass_error", 0.0, Range{-1.0, kInf, true});
  AirframeParams believed = airframe;
  believed.mass_kg *= 1.0 + c.mass_error;
  // `config`: a file, or the design itself inline (a mapping, read at the scenario's lines).
  const Value config = m.at("config");
  const bool inline_config = config.is_map();
  if (!inline_config) {
    c.config_file = config.present() ? config.existing_file()
                                     : asset_path(c.kind == ControllerKind::pd ? "rules/pd.yaml" : "rules/fuzzy.yaml");
  }
  if (c.kind == ControllerKind::pd) {
    const PdDesign design = inline_config ? read_pd_design(config) : load_pd_design(c.config_file);
    c.law = std::make_shared<const PdConfig>(pd_config_from_design(design, believed, g_m_s2));
  } else {
    c.law = std::make_shared<const FuzzyConfig>(inline_config ? read_fuzzy_config(config, believed, g_m_s2)
                                                              : load_fuzzy_config(c.config_file, believed, g_m_s2));
  }
  return c;
}

AxisReference hold(const InitialCondition& ic) {
  AxisReference a;
  a.x = ic.state.p_W.x();
  a.y = ic.state.p_W.y();
  a.z = ic.state.p_W.z();
  a.psi = euler_from_rotation(ic.state.q_WB.toRotationMatrix()).z();
  return a;
}

// --- the whole file ------------------------------------------------------------------------

struct Read {
  Scenario scenario;
  SimConfig sim;
};

// One vehicle from `m`: the root of a one-vehicle file, or an entry of `vehicles:`.
void read_vehicle_entry(const Map& m, const WorldDesc& world, ReadContext& ctx, VehicleConfig& v, Pilot& pilot) {
  v.airframe = read_airframe(m.at("airframe"));  // absent: the preset, its values still read (numbers_at)
  v.vehicle = read_vehicle(m, ctx);
  const double g_m_s2 = world.g_W_m_s2.norm();
  pilot.controller = read_controller(m, v.airframe, g_m_s2);
  const auto* table = std::get_if<RotorSpeedTable>(&pilot.controller.law);
  const RotorVector w_default =
      table ? table->at(0.0) : RotorVector::Constant(hover_rotor_speed_rad_s(v.airframe, g_m_s2));
  v.initial = read_initial(m, v.airframe, g_m_s2, w_default);
  read_sensors(m, v);
  pilot.reference = m.has("reference") ? read_reference(m.at("reference")) : ReferenceSpec{hold(v.initial)};
}

// A vehicle's name names its telemetry file too: letters, digits, '_', '-' and '.'.
std::string read_vehicle_name(const Map& m) {
  const std::string name = m.text("name");
  const bool plain = !name.empty() && std::all_of(name.begin(), name.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.';
  });
  if (!plain || name == "." || name == "..") {
    m.at("name").fail(in_quotes(m.path("name")) + " must be letters, digits, '_', '-' or '.' (got " + in_quotes(name) +
                      ")");
  }
  return name;
}

// `vehicles:`, a list of named vehicles; the root then describes none itself.
void read_vehicle_list(const Map& root, const WorldDesc& world, ReadContext& ctx, SimConfig& c, Scenario& s) {
  for (std::string_view key : kVehicleKeys) {
    if (root.has(key)) {
      root.at(key).fail(in_quotes(key) + " belongs in each entry of 'vehicles' (this scenario lists its vehicles)");
    }
  }
  const Value list = root.at("vehicles");
  if (!list.is_sequence() || list.size() == 0) list.fail(in_quotes(list.path()) + " must be a list of vehicles");
  Keys keys = kVehicleKeys;
  keys.insert(keys.begin(), "name");
  c.vehicles.clear();
  for (std::size_t i = 0; i < list.size(); ++i) {
    const Map m(list.element(i), keys);
    VehicleConfig& v = c.vehicles.emplace_back();
    v.name = read_vehicle_name(m);
    read_vehicle_entry(m, world, ctx, v, s.pilots.emplace_back());
  }
}

Read read_root(const Document& doc, ReadContext& ctx) {
  const Map root(doc.root(), kRootKeys);
  Read r;
  Scenario& s = r.scenario;
  SimConfig& c = r.sim;
  s.file = doc.file();
  s.name = root.has("name") ? root.text("name") : doc.file().stem().string();
  s.duration_s = root.number("duration_s", s.duration_s, kPositive);
  c.seed = root.has("seed") ? root.at("seed").unsigned_integer() : c.seed;
  c.physics_rate_hz = root.number("physics_rate_hz", c.physics_rate_hz);
  c.control_rate_hz = root.number("control_rate_hz", c.control_rate_hz);
  if (root.has("backend")) c.backend = read_enum<Backend>(root.at("backend"));
  c.stop_on_first_contact = root.boolean("stop_on_first_contact", c.stop_on_first_contact);
  read_world(root, ctx, c);
  if (root.has("vehicles")) {
    read_vehicle_list(root, c.world, ctx, c, s);
  } else {
    read_vehicle_entry(root, c.world, ctx, c.vehicles.front(), s.pilots.emplace_back());
  }
  c.limits = read_limits(root);
  const Map outputs = root.map("outputs", {"telemetry_decimation"});
  if (outputs.has("telemetry_decimation")) {
    s.telemetry_decimation = static_cast<int>(outputs.at("telemetry_decimation").integer(Range{1.0, 1e6, false}));
  }
  std::vector<std::string> names;
  for (const VehicleConfig& v : c.vehicles) names.push_back(v.name);
  s.expectations = read_expectations(root, c.world, names);
  return r;
}

// The engine names a vehicle's fields "vehicles[i].<field>", as a file that lists its
// vehicles does; a one-vehicle file has them at its root. A few are named by the engine's
// own structs.
std::string file_field(std::string field, bool listed) {
  const std::string vehicle0 = "vehicles[0].";
  if (!listed && field.rfind(vehicle0, 0) == 0) field.erase(0, vehicle0.size());
  const std::string rotor_speeds = "initial.w_rad_s";
  if (field.ends_with(rotor_speeds)) field.replace(field.size() - rotor_speeds.size(), rotor_speeds.size(), "initial.rotor_speeds_rad_s");
  return field;
}

// What the engine would reject, and what a run could not hold in memory, before anything runs.
std::shared_ptr<const SimModel> build_model(const Document& doc, const Read& r, const ReadContext& ctx) {
  const double ticks = r.scenario.duration_s * r.sim.physics_rate_hz;
  if (ticks > kMaxTicks) {
    doc.fail_at({"duration_s", "physics_rate_hz"}, in_quotes("duration_s") + " is " + format_number(ticks) +
                                                       " physics ticks; at most 2^53 = 9.0072e+15 can be told apart");
  }
  try {
    return std::make_shared<const SimModel>(make_model(r.sim));
  } catch (const ConfigError& e) {
    std::vector<std::string> fields;
    for (const std::string& f : e.fields()) fields.push_back(file_field(f, doc.root().child("vehicles").present()));
    doc.fail_at(fields, in_quotes(fields.front()) + " " + e.reason());
  } catch (const MeshError& e) {
    std::string key = "vehicle.mesh";
    for (const auto& [file, path] : ctx.mesh_keys) {
      if (file == e.file()) key = path;
    }
    doc.fail_at({key}, e.what());
  }
}

void check_windows(const Document& doc, const Scenario& s, const SimModel& model) {
  const double rows_per_s = 1.0 / (model.dt_s * s.telemetry_decimation);
  for (std::size_t i = 0; i < s.expectations.size(); ++i) {
    const auto* bound = std::get_if<MetricBound>(&s.expectations[i].kind);
    if (!bound || bound->metric != MetricKind::steady_state_error) continue;
    const double rows = std::min(bound->window_s, s.duration_s) * rows_per_s;
    if (rows > kMaxWindowRows) {
      doc.fail_at({"expectations[" + std::to_string(i) + "].metric.window_s"},
                  "the steady-state window holds " + format_number(rows) + " logged rows; at most " +
                      format_number(kMaxWindowRows) + " (shorten window_s or raise outputs.telemetry_decimation)");
    }
  }
}

Scenario read_scenario(const Document& doc) {
  ReadContext ctx;
  Read r = read_root(doc, ctx);
  doc.check_overrides_used();
  r.scenario.model = build_model(doc, r, ctx);
  check_windows(doc, r.scenario, *r.scenario.model);
  return std::move(r.scenario);
}

}  // namespace

Scenario load_scenario(const fs::path& file, const LoadOptions& options) {
  return parse_scenario(Document::read(file, "scenario file"), file, options);
}

Scenario parse_scenario(const std::string& yaml, const fs::path& file, const LoadOptions& options) {
  const Document doc(file, yaml, "scenario", options.overrides, options.root_key);
  Scenario s = read_scenario(doc);
  s.source_yaml = yaml;
  s.overrides = options.overrides;
  s.root_key = options.root_key;
  return s;
}

std::string resolved_scenario_yaml(const Scenario& scenario, const std::vector<Override>& more) {
  std::vector<Override> overrides = scenario.overrides;
  overrides.insert(overrides.end(), more.begin(), more.end());
  const Document doc(scenario.file, scenario.source_yaml, "scenario", overrides, scenario.root_key);
  read_scenario(doc);
  return doc.resolved_yaml();
}

std::vector<double> numbers_at(const Scenario& scenario, const std::string& key_path) {
  const Document doc(scenario.file, scenario.source_yaml, "scenario", scenario.overrides, scenario.root_key);
  read_scenario(doc);
  if (const std::optional<double> v = doc.number_read(key_path)) return {*v};
  std::vector<double> list;
  while (const std::optional<double> v = doc.number_read(key_path + "[" + std::to_string(list.size()) + "]")) {
    list.push_back(*v);
  }
  return list;
}

std::vector<InputSource> make_inputs(const Scenario& s) {
  std::vector<InputSource> inputs;
  for (const Pilot& pilot : s.pilots) {
    const ControllerSpec& c = pilot.controller;
    if (const auto* table = std::get_if<RotorSpeedTable>(&c.law)) {
      inputs.emplace_back(*table);
      continue;
    }
    ReferenceFn reference = [spec = pilot.reference](double t_s) { return reference_at(spec, t_s); };
    if (const auto* pd = std::get_if<std::shared_ptr<const PdConfig>>(&c.law)) {
      inputs.emplace_back(ClosedLoop{
          reference,
          [config = *pd, state = PdState{}](const Reference& r, const FlightMeasurement& m, double dt_s) mutable {
            return pd_step(r, m, state, *config, dt_s);
          }});
      continue;
    }
    inputs.emplace_back(
        ClosedLoop{reference, [config = std::get<std::shared_ptr<const FuzzyConfig>>(c.law), state = FuzzyState{}](
                                  const Reference& r, const FlightMeasurement& m, double dt_s) mutable {
                     return fuzzy_step(r, m, state, *config, dt_s);
                   }});
  }
  return inputs;
}

Reference initial_reference(const Scenario& s, int vehicle) {
  const Pilot& pilot = s.pilots[static_cast<std::size_t>(vehicle)];
  if (pilot.controller.kind == ControllerKind::open_loop) return Reference{};
  return reference_at(pilot.reference, 0.0);
}

Reference final_reference(const Scenario& s, int vehicle) {
  const Pilot& pilot = s.pilots[static_cast<std::size_t>(vehicle)];
  if (pilot.controller.kind == ControllerKind::open_loop) return Reference{};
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
