// The controller configs as files (docs/controllers.md): a PD design (assets/rules/pd.yaml)
// and a T-S fuzzy controller (assets/rules/fuzzy.yaml), read through their fields; and the
// fuzzy design made into the controller, its rule tables read.

#include <algorithm>

#include "quadsim/scenario/config/config_files.hpp"
#include "quadsim/scenario/config/detail/schema.hpp"
#include "quadsim/scenario/config/detail/spec_io.hpp"
#include "quadsim/scenario/config/spec.hpp"

namespace quadsim {

namespace {

using schema::in_quotes;

MembershipFunction membership(const FuzzyTermSpec& t, const FieldPath& at) {
  const int given = !t.triangular.empty() + !t.trapezoidal.empty() + !t.gaussian.empty();
  if (given != 1) throw ConfigError(at, "needs exactly one of 'triangular', 'trapezoidal', 'gaussian'");
  if (!t.gaussian.empty()) {
    const std::vector<double>& g = t.gaussian;
    if (g.size() != 2 || !(g[1] > 0.0)) throw ConfigError(at / "gaussian", "must be [mean, sigma] with sigma > 0");
    return Gaussian{g[0], g[1]};
  }
  const bool triangle = !t.triangular.empty();
  const std::vector<double>& p = triangle ? t.triangular : t.trapezoidal;
  const FieldPath shape = at / (triangle ? "triangular" : "trapezoidal");
  if (p.size() != (triangle ? 3u : 4u)) {
    throw ConfigError(shape, std::string("must be a list of ") + (triangle ? "3" : "4") + " numbers");
  }
  if (!std::is_sorted(p.begin(), p.end())) throw ConfigError(shape, "must be non-decreasing");
  if (triangle) return Triangular{p[0], p[1], p[2]};
  return Trapezoidal{p[0], p[1], p[2], p[3]};
}

FuzzyInput fuzzy_input(const FuzzyInputSpec& in, const FieldPath& at) {
  if (!in.terms.empty()) {
    FuzzyInput out;
    out.scale = in.scale;
    for (std::size_t i = 0; i < in.terms.size(); ++i) {
      out.terms.push_back({in.terms[i].name, membership(in.terms[i], (at / "terms")[i])});
    }
    return out;
  }
  // Without explicit terms: seven triangles, at the given peaks or uniform on [-1, 1].
  const std::vector<double> uniform{-1.0, -2.0 / 3.0, -1.0 / 3.0, 0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0};
  const std::vector<double>& p = in.peaks.empty() ? uniform : in.peaks;
  if (p.size() != 7) throw ConfigError(at / "peaks", "must be a list of 7 numbers");
  if (!std::is_sorted(p.begin(), p.end()) || std::adjacent_find(p.begin(), p.end()) != p.end()) {
    throw ConfigError(at / "peaks", "must be strictly increasing");
  }
  return seven_term_partition(in.scale, p);
}

FuzzyChannel fuzzy_channel(const FuzzyChannelSpec& c, TNorm t_norm, const FieldPath& at) {
  const FuzzyInput error = fuzzy_input(c.error, at / "error");
  const FuzzyInput rate = fuzzy_input(c.rate, at / "rate");
  FuzzyChannel ch;
  ch.system.rules = load_rule_table(c.rules, error, rate);
  ch.system.inputs = {error, rate};
  ch.system.t_norm = t_norm;
  ch.output = c.output;
  ch.system.fallback_output = c.output.neutral;  // no rule fired: command nothing
  return ch;
}

}  // namespace

FuzzyConfig fuzzy_config(const FuzzyDesign& d, const AirframeParams& believed, double g) {
  const FieldPath channels = FieldPath() / "channels";
  FuzzyConfig c;
  c.x = fuzzy_channel(d.channels.x, d.t_norm, channels / "x");
  c.y = fuzzy_channel(d.channels.y, d.t_norm, channels / "y");
  c.z = fuzzy_channel(d.channels.z, d.t_norm, channels / "z");
  c.phi = fuzzy_channel(d.channels.phi, d.t_norm, channels / "phi");
  c.theta = fuzzy_channel(d.channels.theta, d.t_norm, channels / "theta");
  c.psi = fuzzy_channel(d.channels.psi, d.t_norm, channels / "psi");
  c.limits = d.limits;
  c.model = {believed.mass_kg, g};
  return c;
}

PdDesign load_pd_design(const std::filesystem::path& file) {
  PdDesign d;
  detail::read_fields_file(file, "PD design", group_of(d), [&] { validate(d); });
  return d;
}

FuzzyDesign load_fuzzy_design(const std::filesystem::path& file) {
  FuzzyDesign d;
  const AirframeParams any;
  // Checked as a controller is: its inputs and its rule tables.
  detail::read_fields_file(file, "fuzzy config", group_of(d), [&] {
    check_fields(d);
    fuzzy_config(d, any, 9.81);
  });
  return d;
}

FuzzyConfig load_fuzzy_config(const std::filesystem::path& file, const AirframeParams& believed, double g) {
  return fuzzy_config(load_fuzzy_design(file), believed, g);
}

}  // namespace quadsim
