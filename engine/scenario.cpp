// Scenario loader. yaml-cpp stays inside this file. Every mapping is read through Map,
// which rejects unknown and duplicate keys up front; every value read is remembered by
// its dotted path, so that validation errors raised later by the engine or the models
// (which name fields, e.g. "airframe.mass_kg must be > 0") point at the file's line.

#include "engine/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "controllers/fuzzy_controller.hpp"
#include "controllers/pd.hpp"

namespace quadsim {

namespace {

namespace fs = std::filesystem;
using Keys = std::vector<std::string_view>;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDegToRad = std::numbers::pi / 180.0;

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitute = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      diagonal = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitute});
    }
  }
  return row[b.size()];
}

// The candidate nearest to `word` by edit distance (the first of equals).
std::string_view closest(std::string_view word, const Keys& candidates) {
  std::string_view best;
  std::size_t best_distance = std::numeric_limits<std::size_t>::max();
  for (std::string_view c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_distance) best = c, best_distance = d;
  }
  return best;
}

std::string in_quotes(std::string_view s) { return "'" + std::string(s) + "'"; }

std::string format_number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

// Allowed values: lo (<, or <= when lo_open is false) value <= hi.
struct Range {
  double lo = -kInf;
  double hi = kInf;
  bool lo_open = false;

  bool contains(double v) const { return (lo_open ? v > lo : v >= lo) && v <= hi; }
  std::string describe() const {
    const std::string low = (lo_open ? "> " : ">= ") + format_number(lo);
    if (hi == kInf) return low;
    if (lo == -kInf) return "<= " + format_number(hi);
    return std::string("in ") + (lo_open ? "(" : "[") + format_number(lo) + ", " + format_number(hi) + "]";
  }
};
constexpr Range kAny{};
constexpr Range kPositive{0.0, kInf, true};
constexpr Range kNonNegative{0.0, kInf, false};

std::string read_file(const fs::path& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) throw ScenarioError(file.string() + ": scenario file not found");
  if (!fs::is_regular_file(file, ec)) throw ScenarioError(file.string() + ": not a regular file");
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw ScenarioError(file.string() + ": cannot read the scenario file");
  return text.str();
}

// The file being read: its text, the marks of every value read, and the error format.
class Parser {
 public:
  Parser(fs::path file, std::string text) : file_(std::move(file)), text_(std::move(text)) {}

  const fs::path& file() const { return file_; }
  const std::string& text() const { return text_; }

  [[noreturn]] void fail(const YAML::Mark& at, const std::string& what) const {
    if (at.is_null()) throw ScenarioError(file_.string() + ": " + what);
    throw ScenarioError(file_.string() + ":" + std::to_string(at.line + 1) + ":" + std::to_string(at.column + 1) +
                        ": " + what);
  }

  void remember(const std::string& path, const YAML::Mark& mark) { marks_.emplace(path, mark); }

  // The mark of `path`, else of its longest remembered prefix ("a.b[2].c" -> "a.b[2]" -> "a.b").
  YAML::Mark where(std::string path) const {
    while (!path.empty()) {
      if (const auto it = marks_.find(path); it != marks_.end()) return it->second;
      const std::size_t cut = path.find_last_of(".[");
      path.resize(cut == std::string::npos ? 0 : cut);
    }
    return YAML::Mark::null_mark();
  }

  // Type conversions; `path` names the value in messages.
  double number(const YAML::Node& n, const std::string& path, Range range = kAny) {
    const std::string s = scalar(n, path, "a number");
    double v = 0.0;
    if (!YAML::convert<double>::decode(n, v) || !std::isfinite(v)) {
      fail(n.Mark(), in_quotes(path) + " must be a finite number, got " + in_quotes(s));
    }
    check_range(n, path, v, range);
    return v;
  }

  long long integer(const YAML::Node& n, const std::string& path, Range range) {
    const std::string s = scalar(n, path, "an integer");
    long long v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size()) {
      fail(n.Mark(), in_quotes(path) + " must be an integer, got " + in_quotes(s));
    }
    check_range(n, path, static_cast<double>(v), range);
    return v;
  }

  bool boolean(const YAML::Node& n, const std::string& path) {
    const std::string s = scalar(n, path, "true or false");
    bool v = false;
    if (!YAML::convert<bool>::decode(n, v))
      fail(n.Mark(), in_quotes(path) + " must be true or false, got " + in_quotes(s));
    return v;
  }

  std::string text(const YAML::Node& n, const std::string& path) { return scalar(n, path, "a string"); }

  // One of `choices`, with a suggestion otherwise.
  std::string choice(const YAML::Node& n, const std::string& path, const Keys& choices) {
    const std::string s = text(n, path);
    if (std::find(choices.begin(), choices.end(), s) == choices.end()) {
      fail(n.Mark(), in_quotes(path) + " must be one of " + join(choices) + ", got " + in_quotes(s) +
                         "; did you mean " + in_quotes(closest(s, choices)) + "?");
    }
    return s;
  }

  std::vector<double> numbers(const YAML::Node& n, const std::string& path, std::size_t count, Range range = kAny) {
    if (!n.IsSequence() || n.size() != count) {
      fail(n.Mark(), in_quotes(path) + " must be a list of " + std::to_string(count) + " numbers");
    }
    std::vector<double> v;
    for (std::size_t i = 0; i < count; ++i) v.push_back(number(n[i], path + "[" + std::to_string(i) + "]", range));
    return v;
  }

  Eigen::Vector3d vector3(const YAML::Node& n, const std::string& path, Range range = kAny) {
    const std::vector<double> v = numbers(n, path, 3, range);
    return {v[0], v[1], v[2]};
  }

  std::vector<std::string> names(const YAML::Node& n, const std::string& path) {
    if (!n.IsSequence()) fail(n.Mark(), in_quotes(path) + " must be a list of names");
    std::vector<std::string> v;
    for (std::size_t i = 0; i < n.size(); ++i) v.push_back(text(n[i], path + "[" + std::to_string(i) + "]"));
    return v;
  }

  static std::string join(const Keys& words) {
    std::string s;
    for (std::string_view w : words) s += (s.empty() ? "" : ", ") + in_quotes(w);
    return s;
  }

 private:
  std::string scalar(const YAML::Node& n, const std::string& path, const char* expected) {
    remember(path, n.Mark());
    if (n.IsNull()) fail(n.Mark(), in_quotes(path) + " has no value; expected " + expected);
    if (!n.IsScalar())
      fail(n.Mark(), in_quotes(path) + " must be " + expected + ", got a " + (n.IsMap() ? "mapping" : "list"));
    return n.Scalar();
  }

  void check_range(const YAML::Node& n, const std::string& path, double v, Range range) const {
    if (!range.contains(v))
      fail(n.Mark(), in_quotes(path) + " must be " + range.describe() + " (got " + format_number(v) + ")");
  }

  fs::path file_;
  std::string text_;
  std::map<std::string, YAML::Mark> marks_;
};

// A mapping with a fixed set of keys. Construction rejects anything else, and duplicates.
class Map {
 public:
  Map(Parser& p, const YAML::Node& node, std::string path, Keys keys)
      : p_(p), node_(node), path_(std::move(path)), keys_(std::move(keys)) {
    const std::string what = path_.empty() ? "the scenario" : in_quotes(path_);
    if (!node_.IsMap()) p_.fail(node_.Mark(), what + " must be a mapping with keys " + Parser::join(keys_));
    p_.remember(path_, node_.Mark());
    std::vector<std::string> seen;
    for (const auto& kv : node_) {
      if (!kv.first.IsScalar()) p_.fail(kv.first.Mark(), "keys in " + what + " must be plain names");
      const std::string& key = kv.first.Scalar();
      if (std::find(keys_.begin(), keys_.end(), key) == keys_.end()) {
        p_.fail(kv.first.Mark(), "unknown key " + in_quotes(key) + " in " + what + "; did you mean " +
                                     in_quotes(closest(key, keys_)) + "?");
      }
      if (std::find(seen.begin(), seen.end(), key) != seen.end()) {
        p_.fail(kv.first.Mark(), "duplicate key " + in_quotes(key) + " in " + what);
      }
      seen.push_back(key);
    }
  }

  Parser& parser() const { return p_; }
  const YAML::Node& node() const { return node_; }
  bool has(std::string_view key) const { return static_cast<bool>(node_[std::string(key)]); }
  YAML::Node at(std::string_view key) const { return node_[std::string(key)]; }
  std::string path(std::string_view key) const {
    return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
  }

  YAML::Node require(std::string_view key) const {
    if (!has(key)) p_.fail(node_.Mark(), "missing key " + in_quotes(path(key)));
    return at(key);
  }
  Map map(std::string_view key, Keys keys) const { return Map(p_, require(key), path(key), std::move(keys)); }

  double number(std::string_view key, double fallback, Range range = kAny) const {
    return has(key) ? p_.number(at(key), path(key), range) : fallback;
  }
  double required_number(std::string_view key, Range range = kAny) const {
    return p_.number(require(key), path(key), range);
  }
  bool boolean(std::string_view key, bool fallback) const {
    return has(key) ? p_.boolean(at(key), path(key)) : fallback;
  }
  std::string text(std::string_view key) const { return p_.text(require(key), path(key)); }
  std::string choice(std::string_view key, std::string fallback, const Keys& choices) const {
    return has(key) ? p_.choice(at(key), path(key), choices) : fallback;
  }
  Eigen::Vector3d vector3(std::string_view key, const Eigen::Vector3d& fallback, Range range = kAny) const {
    return has(key) ? p_.vector3(at(key), path(key), range) : fallback;
  }

 private:
  Parser& p_;
  YAML::Node node_;
  std::string path_;
  Keys keys_;
};

// --- airframe, vehicle, world ----------------------------------------------------------

const Keys kAirframeKeys{"preset",
                         "mass_kg",
                         "arm_length_m",
                         "thrust_coeff_N_s2",
                         "drag_torque_coeff_Nm_s2",
                         "rotor_inertia_kg_m2",
                         "inertia_kg_m2",
                         "linear_drag_kg_s",
                         "motor"};
const Keys kPresets{"luukkonen2011"};

// The only preset so far; a name keeps scenarios readable and leaves room for more.
AirframeParams preset(const std::string&) { return luukkonen2011(); }

// Ranges are the models' validate(); it runs afterwards and names the field, which
// where() maps back to the line.
AirframeParams parse_airframe(Parser& p, const YAML::Node& n) {
  if (n.IsScalar()) return preset(p.choice(n, "airframe", kPresets));
  const Map m(p, n, "airframe", kAirframeKeys);
  AirframeParams a = preset(m.choice("preset", "luukkonen2011", kPresets));
  a.mass_kg = m.number("mass_kg", a.mass_kg);
  a.arm_length_m = m.number("arm_length_m", a.arm_length_m);
  a.thrust_coeff_N_s2 = m.number("thrust_coeff_N_s2", a.thrust_coeff_N_s2);
  a.drag_torque_coeff_Nm_s2 = m.number("drag_torque_coeff_Nm_s2", a.drag_torque_coeff_Nm_s2);
  a.rotor_inertia_kg_m2 = m.number("rotor_inertia_kg_m2", a.rotor_inertia_kg_m2);
  a.inertia_kg_m2 = m.vector3("inertia_kg_m2", a.inertia_kg_m2);
  a.linear_drag_kg_s = m.vector3("linear_drag_kg_s", a.linear_drag_kg_s);
  if (m.has("motor")) {
    const Map motor = m.map("motor", {"w_max_rad_s", "time_constant_s", "idle_throttle"});
    a.motor.w_max_rad_s = motor.number("w_max_rad_s", a.motor.w_max_rad_s);
    a.motor.time_constant_s = motor.number("time_constant_s", a.motor.time_constant_s);
    a.motor.idle_throttle = motor.number("idle_throttle", a.motor.idle_throttle);
  }
  return a;
}

Material parse_material(const Map& parent, const Material& fallback) {
  if (!parent.has("material")) return fallback;
  const Map m = parent.map("material", {"friction", "restitution"});
  return {m.number("friction", fallback.friction), m.number("restitution", fallback.restitution)};
}

Eigen::Quaterniond parse_euler_deg(const Map& m) {
  return quaternion_from_euler(m.vector3("euler_deg", Eigen::Vector3d::Zero()) * kDegToRad);
}

// Relative paths are tried next to the scenario file, then under the asset directory.
fs::path resolve(const Parser& p, const fs::path& relative) {
  if (relative.is_absolute()) return relative;
  const fs::path beside = p.file().parent_path() / relative;
  std::error_code ec;
  return fs::exists(beside, ec) ? beside : asset_path(relative.string());
}

fs::path existing_file(const Map& m, std::string_view key) {
  const fs::path file = resolve(m.parser(), m.text(key));
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) {
    m.parser().fail(m.at(key).Mark(),
                    "file not found: " + in_quotes(m.text(key)) + " (looked for " + file.string() + ")");
  }
  return file;
}

VehicleDesc parse_vehicle(const Map& root) {
  VehicleDesc v;
  if (!root.has("vehicle")) return v;
  const Map m = root.map("vehicle", {"mesh", "mesh_scale", "collision_margin_m", "material"});
  if (m.has("mesh")) v.mesh_file = existing_file(m, "mesh");
  v.mesh_scale = m.number("mesh_scale", v.mesh_scale);
  v.collision_margin_m = m.number("collision_margin_m", v.collision_margin_m);
  v.material = parse_material(m, v.material);
  return v;
}

const Keys kShapes{"box", "sphere", "cylinder", "capsule", "mesh"};

Keys obstacle_keys(const std::string& shape) {
  Keys keys{"name", "shape", "p_W_m", "euler_deg", "material"};
  const auto add = [&](std::initializer_list<std::string_view> more) { keys.insert(keys.end(), more); };
  if (shape == "box") add({"half_extents_m"});
  if (shape == "sphere") add({"radius_m"});
  if (shape == "cylinder" || shape == "capsule") add({"radius_m", "half_height_m"});
  if (shape == "mesh") add({"file", "scale"});
  return keys;
}

// Sizes are checked here (make_model would too, but names the field "shape.<key>").
ObstacleShape parse_shape(const Map& m, const std::string& shape) {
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
  return MeshShape{existing_file(m, "file"), size("scale", 1.0)};
}

Obstacle parse_obstacle(Parser& p, const YAML::Node& n, const std::string& path) {
  if (!n.IsMap()) p.fail(n.Mark(), in_quotes(path) + " must be a mapping with 'name' and 'shape'");
  if (!n["shape"])
    p.fail(n.Mark(), "missing key " + in_quotes(path + ".shape") + " (one of " + Parser::join(kShapes) + ")");
  const std::string shape = p.choice(n["shape"], path + ".shape", kShapes);
  const Map m(p, n, path, obstacle_keys(shape));
  Obstacle o;
  o.name = m.text("name");
  o.shape = parse_shape(m, shape);
  o.p_W_m = m.vector3("p_W_m", o.p_W_m);
  o.q_WO = parse_euler_deg(m);
  o.material = parse_material(m, o.material);
  return o;
}

WorldDesc parse_world(const Map& root) {
  WorldDesc w;
  if (!root.has("world")) return w;
  const Map m = root.map("world", {"g_W_m_s2", "ground", "obstacles"});
  w.g_W_m_s2 = m.vector3("g_W_m_s2", w.g_W_m_s2);
  if (m.has("ground")) {
    const Map g = m.map("ground", {"enabled", "height_m", "half_size_m", "material"});
    w.ground.enabled = g.boolean("enabled", w.ground.enabled);
    w.ground.height_m = g.number("height_m", w.ground.height_m);
    w.ground.half_size_m = g.number("half_size_m", w.ground.half_size_m);
    w.ground.material = parse_material(g, w.ground.material);
  }
  if (m.has("obstacles")) {
    const YAML::Node list = m.at("obstacles");
    if (!list.IsSequence()) m.parser().fail(list.Mark(), "'world.obstacles' must be a list");
    for (std::size_t i = 0; i < list.size(); ++i) {
      w.obstacles.push_back(parse_obstacle(m.parser(), list[i], m.path("obstacles") + "[" + std::to_string(i) + "]"));
    }
  }
  return w;
}

// --- initial state, sensors, limits ------------------------------------------------------

InitialCondition parse_initial(const Map& root, const AirframeParams& airframe, double g_m_s2) {
  InitialCondition ic;
  const double hover = hover_rotor_speed_rad_s(airframe, g_m_s2);
  ic.w_rad_s.setConstant(hover);
  if (!root.has("initial")) return ic;
  const Map m = root.map("initial", {"p_W_m", "v_W_m_s", "euler_deg", "w_B_rad_s", "rotor_speeds_rad_s"});
  ic.state.p_W = m.vector3("p_W_m", ic.state.p_W);
  ic.state.v_W = m.vector3("v_W_m_s", ic.state.v_W);
  ic.state.q_WB = parse_euler_deg(m);
  ic.state.w_B = m.vector3("w_B_rad_s", ic.state.w_B);
  if (m.has("rotor_speeds_rad_s")) {
    Parser& p = m.parser();
    const YAML::Node n = m.at("rotor_speeds_rad_s");
    const std::string path = m.path("rotor_speeds_rad_s");
    p.remember("initial.w_rad_s", n.Mark());
    if (n.IsSequence()) {
      const std::vector<double> w = p.numbers(n, path, 4, kNonNegative);
      ic.w_rad_s = RotorVector(w[0], w[1], w[2], w[3]);
    } else if (n.IsScalar() && n.Scalar() == "hover") {
      ic.w_rad_s.setConstant(hover);
    } else {
      ic.w_rad_s.setConstant(p.number(n, path, kNonNegative));
    }
  }
  return ic;
}

void parse_sensors(const Map& root, SimConfig& c) {
  if (!root.has("sensors")) return;
  const Map m = root.map("sensors", {"noise", "measurement", "truth", "imu", "pose", "rangefinder"});
  SensorsConfig& s = c.sensors;
  s.noise = m.boolean("noise", s.noise);
  const std::string source = m.choice("measurement", "truth", {"truth", "sensors"});
  c.measurement = source == "truth" ? MeasurementSource::truth : MeasurementSource::sensors;
  if (m.has("truth")) s.truth.rate_hz = m.map("truth", {"rate_hz"}).number("rate_hz", s.truth.rate_hz);
  if (m.has("imu")) {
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
  }
  if (m.has("pose")) {
    const Map ps = m.map("pose", {"rate_hz", "position_noise_m", "velocity_noise_m_s", "attitude_noise_rad"});
    s.pose.rate_hz = ps.number("rate_hz", s.pose.rate_hz);
    s.pose.position_noise_m = ps.number("position_noise_m", s.pose.position_noise_m, kNonNegative);
    s.pose.velocity_noise_m_s = ps.number("velocity_noise_m_s", s.pose.velocity_noise_m_s, kNonNegative);
    s.pose.attitude_noise_rad = ps.number("attitude_noise_rad", s.pose.attitude_noise_rad, kNonNegative);
  }
  if (m.has("rangefinder")) {
    const Map r = m.map("rangefinder", {"rate_hz", "p_B_m", "max_range_m", "noise_m"});
    s.rangefinder.rate_hz = r.number("rate_hz", s.rangefinder.rate_hz);
    s.rangefinder.p_B_m = r.vector3("p_B_m", s.rangefinder.p_B_m);
    s.rangefinder.max_range_m = r.number("max_range_m", s.rangefinder.max_range_m);
    s.rangefinder.noise_m = r.number("noise_m", s.rangefinder.noise_m, kNonNegative);
  }
}

void parse_limits(const Map& root, DivergenceLimits& l) {
  if (!root.has("limits")) return;
  const Map m = root.map("limits", {"max_position_m", "max_body_rate_rad_s"});
  l.max_position_m = m.number("max_position_m", l.max_position_m);
  l.max_body_rate_rad_s = m.number("max_body_rate_rad_s", l.max_body_rate_rad_s);
}

// --- controller ---------------------------------------------------------------------------

const Keys kControllerKinds{"pd", "fuzzy", "open_loop"};

std::vector<RotorSpeedRow> parse_rotor_table(Parser& p, const YAML::Node& n, const std::string& path) {
  if (!n.IsSequence() || n.size() == 0)
    p.fail(n.Mark(), in_quotes(path) + " must be a list of [t_s, w1, w2, w3, w4] rows");
  std::vector<RotorSpeedRow> rows;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string row_path = path + "[" + std::to_string(i) + "]";
    const std::vector<double> v = p.numbers(n[i], row_path, 5, kNonNegative);
    if (!rows.empty() && v[0] <= rows.back().t_s) p.fail(n[i].Mark(), in_quotes(row_path) + ": times must increase");
    rows.push_back({v[0], RotorVector(v[1], v[2], v[3], v[4])});
  }
  return rows;
}

ControllerSpec parse_controller(const Map& root) {
  ControllerSpec c;
  if (!root.has("controller")) return c;
  Parser& p = root.parser();
  const YAML::Node n = root.at("controller");
  if (!n.IsMap() || !n["type"]) p.fail(n.Mark(), "'controller' must be a mapping with 'type' (pd, fuzzy, open_loop)");
  const std::string type = p.choice(n["type"], "controller.type", kControllerKinds);
  if (type == "open_loop") {
    const Map m(p, n, "controller", {"type", "rotor_speeds_rad_s"});
    c.kind = ControllerKind::open_loop;
    c.rotor_speeds = parse_rotor_table(p, m.require("rotor_speeds_rad_s"), m.path("rotor_speeds_rad_s"));
    return c;
  }
  const Map m(p, n, "controller", {"type", "config", "mass_error"});
  c.kind = type == "pd" ? ControllerKind::pd : ControllerKind::fuzzy;
  if (m.has("config")) c.config_file = existing_file(m, "config");
  c.mass_error = m.number("mass_error", 0.0, Range{-1.0, kInf, true});
  return c;
}

// --- reference ------------------------------------------------------------------------------

const Keys kReferenceTypes{"axes", "waypoints", "circle", "helix", "figure_eight"};
const Keys kSignalTypes{"step", "sine", "ramp"};
const Keys kAxes{"x", "y", "z", "psi", "phi", "theta"};

Keys reference_keys(const std::string& type) {
  if (type == "axes") return {"type", "x", "y", "z", "psi", "phi", "theta", "attitude_direct"};
  if (type == "waypoints") return {"type", "waypoints", "travel_speed_m_s", "t_start_s"};
  if (type == "figure_eight") return {"type", "center_W", "half_width_m", "angular_rate_rad_s", "t_start_s", "psi_rad"};
  Keys keys{"type", "center_W", "radius_m", "angular_rate_rad_s", "phase_rad", "t_start_s", "psi_rad"};
  if (type == "helix") keys.push_back("climb_rate_m_s");
  return keys;
}

Keys signal_keys(const std::string& type) {
  if (type == "step") return {"type", "t_s", "initial", "final"};
  if (type == "sine") return {"type", "amplitude", "frequency_rad_s", "phase_rad", "offset"};
  return {"type", "t_start_s", "t_end_s", "initial", "final"};
}

// A mapping whose allowed keys depend on its 'type'.
Map typed_map(Parser& p, const YAML::Node& n, const std::string& path, const Keys& types,
              Keys (*keys_of)(const std::string&)) {
  if (!n.IsMap() || !n["type"])
    p.fail(n.Mark(), in_quotes(path) + " must be a mapping with 'type' (" + Parser::join(types) + ")");
  return Map(p, n, path, keys_of(p.choice(n["type"], path + ".type", types)));
}

// Only the schema (key names) is checked here; parse_reference reads the values.
void check_reference_keys(Parser& p, const YAML::Node& n) {
  const Map m = typed_map(p, n, "reference", kReferenceTypes, reference_keys);
  for (std::string_view axis : kAxes) {
    if (m.has(axis) && m.at(axis).IsMap()) typed_map(p, m.at(axis), m.path(axis), kSignalTypes, signal_keys);
  }
  if (!m.has("waypoints")) return;
  const YAML::Node list = m.at("waypoints");
  if (!list.IsSequence()) p.fail(list.Mark(), "'reference.waypoints' must be a list");
  for (std::size_t i = 0; i < list.size(); ++i) {
    Map(p, list[i], "reference.waypoints[" + std::to_string(i) + "]", {"p_W", "psi_rad", "dwell_s"});
  }
}

// The column of the first node of `n`'s subtree on `line` (0-based), else 0.
int column_on_line(const YAML::Node& n, int line) {
  if (n.Mark().line == line) return n.Mark().column;
  if (n.IsMap()) {
    for (const auto& kv : n) {
      if (kv.first.Mark().line == line) return kv.first.Mark().column;
      if (const int c = column_on_line(kv.second, line)) return c;
    }
  } else if (n.IsSequence()) {
    for (const auto& item : n) {
      if (const int c = column_on_line(item, line)) return c;
    }
  }
  return 0;
}

// The file's text with everything before `begin` and from `end_line` (0-based) on
// blanked, line breaks kept, so that line numbers stay the file's.
std::string isolate(const std::string& text, const YAML::Mark& begin, int end_line) {
  std::istringstream in(text);
  std::string isolated, line;
  const auto column = static_cast<std::size_t>(begin.column);
  for (int i = 0; std::getline(in, line); ++i) {
    if (i == begin.line) isolated += std::string(column, ' ') + line.substr(std::min(column, line.size()));
    if (i > begin.line && i < end_line) isolated += line;
    isolated += '\n';
  }
  return isolated;
}

// parse_reference (controllers/) reads YAML text and reports "<source>:<line>: <what>".
// It gets the reference node's lines of the file, so its line is the file's; the column
// is recovered from the node tree.
ReferenceSpec parse_reference_node(Parser& p, const YAML::Node& n, int end_line) {
  check_reference_keys(p, n);
  const std::string source = p.file().string();
  try {
    return parse_reference(isolate(p.text(), n.Mark(), end_line), source);
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    if (what.rfind(source + ":", 0) != 0) p.fail(n.Mark(), "reference: " + what);
    const std::string rest = what.substr(source.size() + 1);
    int line_1 = 0;
    std::from_chars(rest.data(), rest.data() + rest.size(), line_1);
    const std::size_t colon = rest.find(": ");
    if (line_1 < 1 || colon == std::string::npos) p.fail(n.Mark(), "reference: " + rest);
    YAML::Mark at = n.Mark();
    at.line = line_1 - 1;
    at.column = column_on_line(n, at.line);
    p.fail(at, "reference: " + rest.substr(colon + 2));
  }
}

AxisReference hold(const InitialCondition& ic) {
  AxisReference a;
  a.x = ic.state.p_W.x();
  a.y = ic.state.p_W.y();
  a.z = ic.state.p_W.z();
  a.psi = euler_from_rotation(ic.state.q_WB.toRotationMatrix()).z();
  return a;
}

// --- expectations ------------------------------------------------------------------------------

const Keys kExpectations{"no_collision", "collides_with", "final_position", "max_tilt", "min_clearance", "metric"};
const Keys kSignals{"x", "y", "z", "phi", "theta", "psi"};
const Keys kMetrics{"overshoot_percent",  "settling_time_s", "rise_time_s",
                    "steady_state_error", "rms_error",       "max_error"};

std::string describe(const TimeWindow& w) {
  if (w.after_s == 0.0 && w.before_s == kInf) return "";
  if (w.before_s == kInf) return " after " + format_number(w.after_s) + " s";
  return " in [" + format_number(w.after_s) + ", " + format_number(w.before_s) + "] s";
}

TimeWindow parse_window(const Map& m) {
  TimeWindow w;
  w.after_s = m.number("after_s", w.after_s, kNonNegative);
  w.before_s = m.number("before_s", w.before_s, Range{w.after_s, kInf, false});
  return w;
}

// A body the vehicle can touch: an obstacle or the ground.
void check_body_name(Parser& p, const YAML::Node& n, const std::string& name, const WorldDesc& world) {
  Keys names{kGroundName};
  for (const Obstacle& o : world.obstacles) names.push_back(o.name);
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    p.fail(n.Mark(),
           "no obstacle named " + in_quotes(name) + "; did you mean " + in_quotes(closest(name, names)) + "?");
  }
}

Expectation parse_no_collision(Parser& p, const YAML::Node& n, const std::string& path, const WorldDesc& world) {
  NoCollision e;
  if (n.IsScalar()) {
    if (!p.boolean(n, path))
      p.fail(n.Mark(), in_quotes(path) + " must be true or a mapping (leave it out to allow contacts)");
  } else {
    const Map m(p, n, path, {"ignore", "after_s", "before_s"});
    if (m.has("ignore")) e.ignore = p.names(m.at("ignore"), m.path("ignore"));
    for (std::size_t i = 0; i < e.ignore.size(); ++i) check_body_name(p, m.at("ignore")[i], e.ignore[i], world);
    e.window = parse_window(m);
  }
  std::string label = "no_collision" + describe(e.window);
  if (!e.ignore.empty()) label += " (ignoring " + Parser::join(Keys(e.ignore.begin(), e.ignore.end())) + ")";
  return {e, label};
}

Expectation parse_collides_with(Parser& p, const YAML::Node& n, const std::string& path, const WorldDesc& world) {
  CollidesWith e;
  if (n.IsScalar()) {
    e.name = p.text(n, path);
    check_body_name(p, n, e.name, world);
  } else {
    const Map m(p, n, path, {"name", "part", "after_s", "before_s"});
    e.name = m.text("name");
    check_body_name(p, m.at("name"), e.name, world);
    if (m.has("part")) e.part = m.text("part");
    e.window = parse_window(m);
  }
  return {e, "collides_with " + e.name + (e.part.empty() ? "" : " (" + e.part + ")") + describe(e.window)};
}

Expectation parse_final_position(Parser& p, const YAML::Node& n, const std::string& path) {
  const Map m(p, n, path, {"p_W_m", "tolerance_m"});
  FinalPosition e;
  e.p_W_m = p.vector3(m.require("p_W_m"), m.path("p_W_m"));
  e.tolerance_m = m.number("tolerance_m", e.tolerance_m, kPositive);
  std::ostringstream label;
  label << "final_position (" << e.p_W_m.x() << ", " << e.p_W_m.y() << ", " << e.p_W_m.z() << ") +- " << e.tolerance_m
        << " m";
  return {e, label.str()};
}

Expectation parse_max_tilt(Parser& p, const YAML::Node& n, const std::string& path) {
  MaxTilt e;
  const Range range{0.0, 180.0, true};
  if (n.IsScalar()) {
    e.max_deg = p.number(n, path, range);
  } else {
    const Map m(p, n, path, {"max_deg", "after_s", "before_s"});
    e.max_deg = m.required_number("max_deg", range);
    e.window = parse_window(m);
  }
  return {e, "max_tilt " + format_number(e.max_deg) + " deg" + describe(e.window)};
}

// Clearance is analytic, so only primitive obstacles qualify.
Expectation parse_min_clearance(Parser& p, const YAML::Node& n, const std::string& path, const WorldDesc& world) {
  const Map m(p, n, path, {"obstacles", "min_m"});
  MinClearance e;
  e.min_m = m.required_number("min_m");
  Keys primitives;
  for (const Obstacle& o : world.obstacles) {
    if (!std::holds_alternative<MeshShape>(o.shape)) primitives.push_back(o.name);
  }
  if (m.has("obstacles")) e.obstacles = p.names(m.at("obstacles"), m.path("obstacles"));
  for (std::size_t i = 0; i < e.obstacles.size(); ++i) {
    if (std::find(primitives.begin(), primitives.end(), e.obstacles[i]) != primitives.end()) continue;
    const YAML::Node at = m.at("obstacles")[i];
    if (primitives.empty())
      p.fail(at.Mark(), "min_clearance needs primitive obstacles (mesh obstacles have no analytic distance)");
    p.fail(at.Mark(), "no primitive obstacle named " + in_quotes(e.obstacles[i]) +
                          " (mesh obstacles have no analytic " + "distance); did you mean " +
                          in_quotes(closest(e.obstacles[i], primitives)) + "?");
  }
  if (e.obstacles.empty()) e.obstacles.assign(primitives.begin(), primitives.end());
  if (e.obstacles.empty()) p.fail(n.Mark(), "min_clearance: the world has no primitive obstacles");
  return {e, "min_clearance " + format_number(e.min_m) + " m to " +
                 Parser::join(Keys(e.obstacles.begin(), e.obstacles.end()))};
}

template <class Enum>
Enum enum_at(const Keys& names, const std::string& name) {
  return static_cast<Enum>(std::find(names.begin(), names.end(), name) - names.begin());
}

Expectation parse_metric(Parser& p, const YAML::Node& n, const std::string& path) {
  const Map m(p, n, path, {"signal", "name", "max", "settling_band", "window_s", "after_s", "before_s"});
  MetricBound e;
  e.signal = enum_at<TrackedSignal>(kSignals, p.choice(m.require("signal"), m.path("signal"), kSignals));
  e.metric = enum_at<MetricKind>(kMetrics, p.choice(m.require("name"), m.path("name"), kMetrics));
  e.max = m.required_number("max", kNonNegative);
  e.settling_band = m.number("settling_band", e.settling_band, Range{0.0, 1.0, true});
  e.window_s = m.number("window_s", e.window_s, kPositive);
  e.window = parse_window(m);
  return {e, std::string(to_string(e.signal)) + "." + to_string(e.metric) + " <= " + format_number(e.max) +
                 describe(e.window)};
}

std::vector<Expectation> parse_expectations(const Map& root, const WorldDesc& world) {
  std::vector<Expectation> out;
  if (!root.has("expectations")) return out;
  Parser& p = root.parser();
  const YAML::Node list = root.at("expectations");
  if (!list.IsSequence()) p.fail(list.Mark(), "'expectations' must be a list");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string item_path = "expectations[" + std::to_string(i) + "]";
    if (!list[i].IsMap() || list[i].size() != 1) {
      p.fail(list[i].Mark(),
             in_quotes(item_path) + " must be a mapping with one key (" + Parser::join(kExpectations) + ")");
    }
    const Map item(p, list[i], item_path, kExpectations);
    const std::string kind = list[i].begin()->first.Scalar();
    const YAML::Node n = item.at(kind);
    const std::string path = item.path(kind);
    if (kind == "no_collision") out.push_back(parse_no_collision(p, n, path, world));
    if (kind == "collides_with") out.push_back(parse_collides_with(p, n, path, world));
    if (kind == "final_position") out.push_back(parse_final_position(p, n, path));
    if (kind == "max_tilt") out.push_back(parse_max_tilt(p, n, path));
    if (kind == "min_clearance") out.push_back(parse_min_clearance(p, n, path, world));
    if (kind == "metric") out.push_back(parse_metric(p, n, path));
  }
  return out;
}

// --- the whole file ------------------------------------------------------------------------------

const Keys kRootKeys{"name",
                     "duration_s",
                     "seed",
                     "physics_rate_hz",
                     "control_rate_hz",
                     "backend",
                     "airframe",
                     "vehicle",
                     "initial",
                     "world",
                     "sensors",
                     "limits",
                     "stop_on_first_contact",
                     "controller",
                     "reference",
                     "outputs",
                     "expectations"};

YAML::Node parse_yaml(const Parser& p) {
  try {
    return YAML::Load(p.text());
  } catch (const YAML::ParserException& e) {
    p.fail(e.mark, "YAML syntax error: " + e.msg);
  }
}

// The first line after `key`'s value: the line of the next top-level key, or the end.
int end_of_value(const YAML::Node& root, std::string_view key) {
  int value_line = -1, end = std::numeric_limits<int>::max();
  for (const auto& kv : root) {
    if (kv.first.Scalar() == key) value_line = kv.first.Mark().line;
  }
  for (const auto& kv : root) {
    if (kv.first.Mark().line > value_line) end = std::min(end, kv.first.Mark().line);
  }
  return end;
}

// make_model and validate() report "sim config: <field> ..." or "airframe.<field> ...".
// The error points at the field's key; if the file leaves the field at its default, at
// the first other field the message names that the file sets (e.g. a ground too small
// for "limits.max_position_m").
[[noreturn]] void fail_validation(const Parser& p, const std::string& message) {
  const std::string prefix = "sim config: ";
  const std::string what = message.rfind(prefix, 0) == 0 ? message.substr(prefix.size()) : message;
  std::istringstream words(what);
  for (std::string word; words >> word;) {
    const YAML::Mark at = p.where(word == "log_decimation" ? "outputs.telemetry_decimation" : word);
    if (!at.is_null()) p.fail(at, what);
  }
  p.fail(YAML::Mark::null_mark(), what);
}

Scenario parse_root(Parser& p, const YAML::Node& doc) {
  if (!doc.IsMap() || doc.Style() == YAML::EmitterStyle::Flow) {
    p.fail(doc.Mark(), "a scenario must be a block mapping of keys (" + Parser::join(kRootKeys) + ")");
  }
  const Map root(p, doc, "", kRootKeys);
  Scenario s;
  s.file = p.file();
  s.name = root.has("name") ? root.text("name") : p.file().stem().string();
  s.duration_s = root.number("duration_s", s.duration_s, kPositive);
  SimConfig& c = s.sim;
  c.seed = static_cast<std::uint64_t>(root.has("seed") ? p.integer(root.at("seed"), "seed", kNonNegative) : 1);
  c.physics_rate_hz = root.number("physics_rate_hz", c.physics_rate_hz);
  c.control_rate_hz = root.number("control_rate_hz", c.control_rate_hz);
  c.backend =
      root.choice("backend", "bullet", {"bullet", "analytical"}) == "bullet" ? Backend::bullet : Backend::analytical;
  c.stop_on_first_contact = root.boolean("stop_on_first_contact", c.stop_on_first_contact);
  if (root.has("airframe")) c.airframe = parse_airframe(p, root.at("airframe"));
  c.vehicle = parse_vehicle(root);
  c.world = parse_world(root);
  c.initial = parse_initial(root, c.airframe, c.world.g_W_m_s2.norm());
  parse_sensors(root, c);
  parse_limits(root, c.limits);
  if (root.has("outputs")) {
    const Map out = root.map("outputs", {"telemetry_decimation"});
    if (out.has("telemetry_decimation")) {
      c.log_decimation = static_cast<int>(
          p.integer(out.at("telemetry_decimation"), out.path("telemetry_decimation"), Range{1.0, 1e6, false}));
    }
  }
  s.controller = parse_controller(root);
  s.reference = root.has("reference") ? parse_reference_node(p, root.at("reference"), end_of_value(doc, "reference"))
                                      : ReferenceSpec{hold(c.initial)};
  s.expectations = parse_expectations(root, c.world);
  return s;
}

// The key naming the mesh file that a MeshError message mentions.
std::string mesh_key(const SimConfig& c, const std::string& message) {
  for (std::size_t i = 0; i < c.world.obstacles.size(); ++i) {
    const auto* mesh = std::get_if<MeshShape>(&c.world.obstacles[i].shape);
    if (mesh && message.find(mesh->file.string()) != std::string::npos) {
      return "world.obstacles[" + std::to_string(i) + "].file";
    }
  }
  return "vehicle.mesh";
}

// Everything make_model and the controller would reject, before anything runs.
void validate_runnable(const Parser& p, const Scenario& s) {
  try {
    make_model(s.sim);
  } catch (const std::invalid_argument& e) {
    fail_validation(p, e.what());
  } catch (const MeshError& e) {
    p.fail(p.where(mesh_key(s.sim, e.what())), e.what());
  }
  try {
    make_input_source(s);
  } catch (const std::exception& e) {
    p.fail(p.where(s.controller.kind == ControllerKind::open_loop ? "controller.rotor_speeds_rad_s" : "controller"),
           std::string("controller: ") + e.what());
  }
}

fs::path default_config(ControllerKind kind) {
  return asset_path(kind == ControllerKind::pd ? "rules/pd.yaml" : "rules/fuzzy.yaml");
}

}  // namespace

Scenario load_scenario(const fs::path& file) {
  Parser p(file, read_file(file));
  const YAML::Node doc = parse_yaml(p);
  Scenario s = parse_root(p, doc);
  validate_runnable(p, s);
  return s;
}

InputSource make_input_source(const Scenario& s) {
  const ControllerSpec& c = s.controller;
  if (c.kind == ControllerKind::open_loop) return RotorSpeedTable(c.rotor_speeds);
  AirframeParams believed = s.sim.airframe;
  believed.mass_kg *= 1.0 + c.mass_error;
  const double g_m_s2 = s.sim.world.g_W_m_s2.norm();
  const fs::path config = c.config_file.empty() ? default_config(c.kind) : c.config_file;
  ReferenceFn reference = [spec = s.reference](double t_s) { return reference_at(spec, t_s); };
  if (c.kind == ControllerKind::pd) {
    const PdConfig pd = pd_config_from_design(load_pd_design(config), believed, g_m_s2);
    return ClosedLoop{reference,
                      [pd, state = PdState{}](const Reference& r, const FlightMeasurement& m, double dt_s) mutable {
                        return pd_step(r, m, state, pd, dt_s);
                      }};
  }
  const FuzzyConfig fuzzy = load_fuzzy_config(config, believed, g_m_s2);
  return ClosedLoop{reference,
                    [fuzzy, state = FuzzyState{}](const Reference& r, const FlightMeasurement& m, double dt_s) mutable {
                      return fuzzy_step(r, m, state, fuzzy, dt_s);
                    }};
}

const char* to_string(ControllerKind kind) {
  switch (kind) {
    case ControllerKind::pd:
      return "pd";
    case ControllerKind::fuzzy:
      return "fuzzy";
    case ControllerKind::open_loop:
      return "open_loop";
  }
  return "?";
}

const char* to_string(TrackedSignal signal) { return kSignals[static_cast<std::size_t>(signal)].data(); }
const char* to_string(MetricKind metric) { return kMetrics[static_cast<std::size_t>(metric)].data(); }

}  // namespace quadsim
