// The controller configs: a PD design (assets/rules/pd.yaml) and a T-S fuzzy controller
// (assets/rules/fuzzy.yaml), read through the schema reader.

#include <numbers>

#include "quadsim/scenario/config_files.hpp"
#include "quadsim/scenario/detail/readers.hpp"

namespace quadsim::schema {

namespace {

const Keys kChannels{"x", "y", "z", "phi", "theta", "psi"};

CascadeLimits read_limits(const Map& root) {
  CascadeLimits l;
  const Map m = root.map("limits", {"tilt_max_rad", "min_tilt_cos"});
  l.tilt_max_rad = m.number("tilt_max_rad", l.tilt_max_rad, Range{0.0, std::numbers::pi / 2.0, true});
  l.min_tilt_cos = m.number("min_tilt_cos", l.min_tilt_cos, Range{0.0, 1.0, true});
  return l;
}

// --- PD ------------------------------------------------------------------------------------

LoopDesign read_loop(const Map& loops, std::string_view loop) {
  const Map m = loops.required_map(loop, {"poles_rad_s", "derivative_filter_rad_s"});
  const Value poles = m.require("poles_rad_s");
  const std::vector<double> p = poles.numbers(2, kPositive);
  if (p[1] < p[0]) poles.fail(in_quotes(poles.path()) + " must be [slow, fast] with slow <= fast");
  return {p[0], p[1], m.required_number("derivative_filter_rad_s", kPositive)};
}

// --- fuzzy ---------------------------------------------------------------------------------

const Keys kMembershipShapes{"triangular", "trapezoidal", "gaussian"};

MembershipFunction read_membership(const Map& term) {
  for (std::string_view shape : kMembershipShapes) {
    if (!term.has(shape)) continue;
    const Value v = term.at(shape);
    if (shape == "gaussian") {
      const std::vector<double> g = v.numbers(2);
      if (!(g[1] > 0.0)) v.fail(in_quotes(v.path()) + " must be [mean, sigma] with sigma > 0");
      return Gaussian{g[0], g[1]};
    }
    const std::size_t n = shape == "triangular" ? 3 : 4;
    const std::vector<double> p = v.numbers(n);
    if (!std::is_sorted(p.begin(), p.end())) v.fail(in_quotes(v.path()) + " must be non-decreasing");
    if (n == 3) return Triangular{p[0], p[1], p[2]};
    return Trapezoidal{p[0], p[1], p[2], p[3]};
  }
  term.value().fail(in_quotes(term.path()) + " needs one of " + join(kMembershipShapes));
}

FuzzyInput read_input(const Map& channel, std::string_view key) {
  const Map m = channel.required_map(key, {"scale", "peaks", "terms"});
  const double scale = m.required_number("scale", kPositive);
  if (m.has("terms")) {
    FuzzyInput in;
    in.scale = scale;
    const Value terms = m.at("terms");
    if (!terms.is_sequence()) terms.fail(in_quotes(terms.path()) + " must be a list of terms");
    for (std::size_t i = 0; i < terms.size(); ++i) {
      const Map t = terms.element(i).map({"name", "triangular", "trapezoidal", "gaussian"});
      in.terms.push_back({t.text("name"), read_membership(t)});
    }
    return in;
  }
  // Without explicit terms: seven triangles, at the given peaks or uniform on [-1, 1].
  const std::vector<double> uniform{-1.0, -2.0 / 3.0, -1.0 / 3.0, 0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0};
  const Value peaks = m.at("peaks");
  const std::vector<double> p = peaks.numbers(7, kAny, &uniform);
  if (!std::is_sorted(p.begin(), p.end()) || std::adjacent_find(p.begin(), p.end()) != p.end()) {
    peaks.fail(in_quotes(peaks.path()) + " must be strictly increasing");
  }
  return seven_term_partition(scale, p);
}

FuzzyChannel read_channel(const Map& channels, std::string_view name, TNorm t_norm) {
  const Map m = channels.required_map(name, {"rules", "error", "rate", "output"});
  const FuzzyInput error = read_input(m, "error");
  const FuzzyInput rate = read_input(m, "rate");
  FuzzyChannel ch;
  ch.system.rules = load_rule_table(m.require("rules").existing_file(), error, rate);
  ch.system.inputs = {error, rate};
  ch.system.t_norm = t_norm;
  const Map out = m.required_map("output", {"neutral", "gain"});
  ch.output.neutral = out.required_number("neutral");
  ch.output.gain = out.required_number("gain");
  ch.system.fallback_output = ch.output.neutral;  // no rule fired: command nothing
  return ch;
}

}  // namespace

PdDesign read_pd_design(const Value& root) {
  const Map m = root.map({"loops", "limits"});
  const Map loops = m.required_map("loops", kChannels);
  PdDesign d;
  d.x = read_loop(loops, "x");
  d.y = read_loop(loops, "y");
  d.z = read_loop(loops, "z");
  d.phi = read_loop(loops, "phi");
  d.theta = read_loop(loops, "theta");
  d.psi = read_loop(loops, "psi");
  d.limits = read_limits(m);
  return d;
}

FuzzyConfig read_fuzzy_config(const Value& root, const AirframeParams& believed, double g) {
  const Map m = root.map({"t_norm", "limits", "channels"});
  const TNorm t_norm = m.has("t_norm") ? read_enum<TNorm>(m.at("t_norm")) : TNorm::product;
  const Map ch = m.required_map("channels", kChannels);
  FuzzyConfig c;
  c.x = read_channel(ch, "x", t_norm);
  c.y = read_channel(ch, "y", t_norm);
  c.z = read_channel(ch, "z", t_norm);
  c.phi = read_channel(ch, "phi", t_norm);
  c.theta = read_channel(ch, "theta", t_norm);
  c.psi = read_channel(ch, "psi", t_norm);
  c.limits = read_limits(m);
  c.model = {believed.mass_kg, g};
  return c;
}

}  // namespace quadsim::schema

namespace quadsim {

PdDesign load_pd_design(const std::filesystem::path& file) {
  return schema::read_file(file, "PD design", schema::read_pd_design);
}

FuzzyConfig load_fuzzy_config(const std::filesystem::path& file, const AirframeParams& believed, double g) {
  return schema::read_file(file, "fuzzy config",
                           [&](const schema::Value& root) { return schema::read_fuzzy_config(root, believed, g); });
}

}  // namespace quadsim
