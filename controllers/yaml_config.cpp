// YAML readers for the controller configs and references. yaml-cpp stays inside this
// file; every error is rethrown as std::runtime_error "<file>:<line>: <what>".

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "controllers/fuzzy_controller.hpp"
#include "controllers/pd.hpp"
#include "controllers/reference.hpp"
#include "controllers/rule_table.hpp"

namespace quadsim {

namespace {

class Source {
 public:
  explicit Source(std::string name) : name_(std::move(name)) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& what) const {
    const YAML::Mark mark = at.Mark();
    std::string where = name_;
    if (!mark.is_null()) (where += ':') += std::to_string(mark.line + 1);
    throw std::runtime_error(where + ": " + what);
  }

  YAML::Node require(const YAML::Node& map, const std::string& key) const {
    if (!map.IsMap()) fail(map, "expected a mapping with key '" + key + "'");
    const YAML::Node v = map[key];
    if (!v) fail(map, "missing key '" + key + "'");
    return v;
  }

  template <class T>
  T as(const YAML::Node& node, const std::string& what) const {
    try {
      return node.as<T>();
    } catch (const YAML::Exception&) {
      fail(node, "bad value for '" + what + "'");
    }
  }

  template <class T>
  T get(const YAML::Node& map, const std::string& key) const {
    return as<T>(require(map, key), key);
  }

  template <class T>
  T get_or(const YAML::Node& map, const std::string& key, T fallback) const {
    return map[key] ? as<T>(map[key], key) : fallback;
  }

 private:
  std::string name_;
};

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

YAML::Node parse_yaml(const std::string& text, const std::string& source) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(source + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

YAML::Node load_file(const std::filesystem::path& path) { return parse_yaml(read_text(path), path.string()); }

CascadeLimits parse_limits(const Source& src, const YAML::Node& root) {
  CascadeLimits l;
  if (!root["limits"]) return l;
  const YAML::Node n = root["limits"];
  l.tilt_max_rad = src.get_or(n, "tilt_max_rad", l.tilt_max_rad);
  l.min_tilt_cos = src.get_or(n, "min_tilt_cos", l.min_tilt_cos);
  return l;
}

// --- PD ---------------------------------------------------------------------------

LoopDesign parse_loop(const Source& src, const YAML::Node& loops, const std::string& loop) {
  const YAML::Node n = src.require(loops, loop);
  const YAML::Node poles = src.require(n, "poles_rad_s");
  if (!poles.IsSequence() || poles.size() != 2)
    src.fail(poles, "poles of '" + loop + "' must be [slow, fast] in rad/s");
  const LoopDesign d{src.as<double>(poles[0], loop), src.as<double>(poles[1], loop),
                     src.get<double>(n, "derivative_filter_rad_s")};
  if (!(d.slow_rad_s > 0.0 && d.fast_rad_s >= d.slow_rad_s))
    src.fail(poles, "poles of '" + loop + "' need 0 < slow <= fast");
  if (!(d.derivative_filter_rad_s > 0.0)) src.fail(n, "derivative_filter_rad_s of '" + loop + "' must be > 0");
  return d;
}

// --- fuzzy ------------------------------------------------------------------------

MembershipFunction parse_membership(const Source& src, const YAML::Node& term) {
  const auto params = [&](const char* key, std::size_t n) {
    const std::vector<double> v = src.get<std::vector<double>>(term, key);
    if (v.size() != n) src.fail(term[key], std::string(key) + " needs " + std::to_string(n) + " numbers");
    return v;
  };
  if (term["triangular"]) {
    const auto v = params("triangular", 3);
    return Triangular{v[0], v[1], v[2]};
  }
  if (term["trapezoidal"]) {
    const auto v = params("trapezoidal", 4);
    return Trapezoidal{v[0], v[1], v[2], v[3]};
  }
  if (term["gaussian"]) {
    const auto v = params("gaussian", 2);
    return Gaussian{v[0], v[1]};
  }
  src.fail(term, "a term needs one of triangular, trapezoidal, gaussian");
}

FuzzyInput parse_input(const Source& src, const YAML::Node& n) {
  const double scale = src.get<double>(n, "scale");
  if (!(scale > 0.0)) src.fail(n["scale"], "scale must be > 0");
  if (n["terms"]) {
    FuzzyInput in;
    in.scale = scale;
    for (const YAML::Node& t : n["terms"])
      in.terms.push_back({src.get<std::string>(t, "name"), parse_membership(src, t)});
    return in;
  }
  // Without explicit terms: seven triangles, at the given peaks or uniform on [-1, 1].
  const std::vector<double> uniform{-1.0, -2.0 / 3.0, -1.0 / 3.0, 0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0};
  try {
    return seven_term_partition(scale, src.get_or(n, "peaks", uniform));
  } catch (const std::invalid_argument& e) {
    src.fail(n, e.what());
  }
}

FuzzyChannel parse_channel(const Source& src, const YAML::Node& n, const std::filesystem::path& dir, TNorm t_norm) {
  FuzzyChannel ch;
  const FuzzyInput error = parse_input(src, src.require(n, "error"));
  const FuzzyInput rate = parse_input(src, src.require(n, "rate"));
  ch.system.rules = load_rule_table(dir / src.get<std::string>(n, "rules"), error, rate);
  ch.system.inputs = {error, rate};
  ch.system.t_norm = t_norm;
  const YAML::Node out = src.require(n, "output");
  ch.output.neutral = src.get<double>(out, "neutral");
  ch.output.gain = src.get<double>(out, "gain");
  ch.system.fallback_output = ch.output.neutral;  // no rule fired: command nothing
  return ch;
}

TNorm parse_t_norm(const Source& src, const YAML::Node& root) {
  const std::string s = src.get_or<std::string>(root, "t_norm", "product");
  if (s == "product") return TNorm::product;
  if (s == "min") return TNorm::min;
  src.fail(root["t_norm"], "t_norm must be 'product' or 'min', got '" + s + "'");
}

// --- references ---------------------------------------------------------------------

ScalarSignal parse_signal(const Source& src, const YAML::Node& n, const std::string& axis) {
  if (n.IsScalar()) return src.as<double>(n, axis);
  const std::string type = src.get<std::string>(n, "type");
  if (type == "step")
    return StepSignal{src.get<double>(n, "t_s"), src.get_or(n, "initial", 0.0), src.get<double>(n, "final")};
  if (type == "sine")
    return SineSignal{src.get<double>(n, "amplitude"), src.get<double>(n, "frequency_rad_s"),
                      src.get_or(n, "phase_rad", 0.0), src.get_or(n, "offset", 0.0)};
  if (type == "ramp") {
    RampSignal r{src.get<double>(n, "t_start_s"), src.get<double>(n, "t_end_s"), src.get_or(n, "initial", 0.0),
                 src.get<double>(n, "final")};
    if (!(r.t_end_s > r.t_start_s)) src.fail(n, "ramp needs t_end_s > t_start_s");
    return r;
  }
  src.fail(n, "unknown signal type '" + type + "' (step, sine, ramp or a number)");
}

Eigen::Vector3d parse_vector3(const Source& src, const YAML::Node& map, const std::string& key) {
  const std::vector<double> v = src.get<std::vector<double>>(map, key);
  if (v.size() != 3) src.fail(map[key], "'" + key + "' needs 3 numbers");
  return {v[0], v[1], v[2]};
}

ReferenceSpec parse_reference_node(const Source& src, const YAML::Node& n) {
  const std::string type = src.get<std::string>(n, "type");
  if (type == "axes") {
    AxisReference a;
    const auto signal = [&](const char* key, ScalarSignal& out) {
      if (n[key]) out = parse_signal(src, n[key], key);
    };
    signal("x", a.x);
    signal("y", a.y);
    signal("z", a.z);
    signal("psi", a.psi);
    signal("phi", a.phi);
    signal("theta", a.theta);
    a.attitude_direct = src.get_or(n, "attitude_direct", false);
    return a;
  }
  if (type == "waypoints") {
    WaypointReference w;
    w.travel_speed_m_s = src.get_or(n, "travel_speed_m_s", 0.0);
    w.t_start_s = src.get_or(n, "t_start_s", 0.0);
    for (const YAML::Node& p : src.require(n, "waypoints"))
      w.waypoints.push_back(
          {parse_vector3(src, p, "p_W"), src.get_or(p, "psi_rad", 0.0), src.get<double>(p, "dwell_s")});
    if (w.waypoints.empty()) src.fail(n, "waypoints needs at least one waypoint");
    return w;
  }
  if (type == "circle" || type == "helix") {
    HelixReference h;
    h.center_W = parse_vector3(src, n, "center_W");
    h.radius_m = src.get<double>(n, "radius_m");
    h.angular_rate_rad_s = src.get<double>(n, "angular_rate_rad_s");
    h.phase_rad = src.get_or(n, "phase_rad", 0.0);
    h.climb_rate_m_s = type == "helix" ? src.get<double>(n, "climb_rate_m_s") : 0.0;
    h.t_start_s = src.get_or(n, "t_start_s", 0.0);
    h.psi_rad = src.get_or(n, "psi_rad", 0.0);
    return h;
  }
  if (type == "figure_eight") {
    FigureEightReference f;
    f.center_W = parse_vector3(src, n, "center_W");
    f.half_width_m = src.get<double>(n, "half_width_m");
    f.angular_rate_rad_s = src.get<double>(n, "angular_rate_rad_s");
    f.t_start_s = src.get_or(n, "t_start_s", 0.0);
    f.psi_rad = src.get_or(n, "psi_rad", 0.0);
    return f;
  }
  src.fail(n, "unknown reference type '" + type + "' (axes, waypoints, circle, helix, figure_eight)");
}

}  // namespace

PdDesign load_pd_design(const std::filesystem::path& path) {
  const Source src(path.string());
  const YAML::Node root = load_file(path);
  const YAML::Node loops = src.require(root, "loops");
  PdDesign d;
  d.x = parse_loop(src, loops, "x");
  d.y = parse_loop(src, loops, "y");
  d.z = parse_loop(src, loops, "z");
  d.phi = parse_loop(src, loops, "phi");
  d.theta = parse_loop(src, loops, "theta");
  d.psi = parse_loop(src, loops, "psi");
  d.limits = parse_limits(src, root);
  return d;
}

FuzzyConfig load_fuzzy_config(const std::filesystem::path& path, const AirframeParams& airframe, double g) {
  const Source src(path.string());
  const YAML::Node root = load_file(path);
  const TNorm t_norm = parse_t_norm(src, root);
  const YAML::Node ch = src.require(root, "channels");
  const std::filesystem::path dir = path.parent_path();
  FuzzyConfig c;
  c.x = parse_channel(src, src.require(ch, "x"), dir, t_norm);
  c.y = parse_channel(src, src.require(ch, "y"), dir, t_norm);
  c.z = parse_channel(src, src.require(ch, "z"), dir, t_norm);
  c.phi = parse_channel(src, src.require(ch, "phi"), dir, t_norm);
  c.theta = parse_channel(src, src.require(ch, "theta"), dir, t_norm);
  c.psi = parse_channel(src, src.require(ch, "psi"), dir, t_norm);
  c.limits = parse_limits(src, root);
  c.model = {airframe.mass_kg, g};
  return c;
}

ReferenceSpec parse_reference(const std::string& text, const std::string& source) {
  return parse_reference_node(Source(source), parse_yaml(text, source));
}

ReferenceSpec load_reference(const std::filesystem::path& path) {
  return parse_reference(read_text(path), path.string());
}

}  // namespace quadsim
