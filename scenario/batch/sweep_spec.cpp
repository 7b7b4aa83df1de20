// Sweep specs (docs/sweeps.md), read through the schema reader, then every sample
// validated as a scenario before anything runs.
//
//   name: gap_dispersion
//   scenario: ../scenarios/collision/gap.yaml   # or an inline mapping; or scenarios: [...]
//   samples: 500                                # per base scenario and grid point
//   seed: 7
//   set: [sensors.noise=true]                   # like --set, for every sample
//   vary:
//     - {key: initial.p_W_m[1], mode: offset, normal: {mean: 0, std: 0.2, clip: [-0.6, 0.6]}}
//     - {key: airframe.mass_kg, mode: scale, uniform: {low: 0.8, high: 1.2}}
//     - {key: controller.type, grid: [pd, fuzzy]}

#include <algorithm>
#include <cstdio>
#include <set>

#include "quadsim/scenario/run/detail/parallel.hpp"
#include "quadsim/scenario/config/detail/schema.hpp"
#include "quadsim/scenario/config/kinds.hpp"
#include "quadsim/scenario/batch/sweep.hpp"

namespace quadsim {

namespace {

using namespace schema;

const Keys kSpecKeys{"name", "scenario", "scenarios", "samples", "seed", "set", "vary", "min_pass_rate"};
const Keys kVaryKeys{"key", "mode", "normal", "uniform", "choice", "weights", "list", "grid"};

Keys names_of_distributions() { return Keys(EnumNames<Distribution>::names.begin(), EnumNames<Distribution>::names.end()); }

// `set:` entries, KEY=VALUE like the command line's --set.
std::vector<Override> read_set(const Map& m) {
  std::vector<Override> out;
  const Value list = m.at("set");
  if (!list.present()) return out;
  if (!list.is_sequence()) list.fail("'set' must be a list of KEY=VALUE strings, like --set");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const Value e = list.element(i);
    const std::string s = e.text();
    const std::size_t eq = s.find('=');
    if (eq == std::string::npos || eq == 0) e.fail(in_quotes(e.path()) + " must be KEY=VALUE, got " + in_quotes(s));
    out.push_back({s.substr(0, eq), s.substr(eq + 1), e.position() + ": set " + s});
  }
  return out;
}

std::vector<std::string> read_values(const Value& v) {
  if (!v.is_sequence() || v.size() == 0) v.fail(in_quotes(v.path()) + " must be a non-empty list of values");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < v.size(); ++i) out.push_back(v.element(i).yaml());
  return out;
}

void read_normal(const Map& m, Variable& var) {
  var.mean = m.required_number("mean");
  var.std = m.required_number("std", kNonNegative);
  if (!m.has("clip")) return;
  const std::vector<double> clip = m.at("clip").numbers(2);
  if (clip[1] < clip[0]) m.at("clip").fail(in_quotes(m.path("clip")) + " must be [low, high] with low <= high");
  var.clipped = true;
  var.low = clip[0];
  var.high = clip[1];
}

void read_distribution(const Map& m, std::string_view name, Variable& var) {
  var.distribution = enum_named<Distribution>(name);
  const Value v = m.at(name);
  if (var.distribution == Distribution::normal) return read_normal(v.map({"mean", "std", "clip"}), var);
  if (var.distribution == Distribution::uniform) {
    const Map u = v.map({"low", "high"});
    var.low = u.required_number("low");
    var.high = u.required_number("high", Range{var.low, kInf});
    return;
  }
  var.values = read_values(v);
  if (!m.has("weights")) return;
  if (var.distribution != Distribution::choice) m.at("weights").fail("'weights' goes with 'choice' only");
  var.weights = m.at("weights").numbers(var.values.size(), kNonNegative);
  double total = 0.0;
  for (double w : var.weights) total += w;
  if (total <= 0.0) m.at("weights").fail(in_quotes(m.path("weights")) + " must not all be 0");
}

Variable read_variable(const Value& entry) {
  const Map m = entry.map(kVaryKeys);
  Variable var;
  var.key_path = m.text("key");
  var.origin = m.require("key").position();
  if (var.key_path == "seed") {
    m.at("key").fail("'seed' is the sweep's own: each sample's seed derives from the spec's 'seed' (docs/sweeps.md)");
  }
  std::vector<std::string_view> given;
  for (std::string_view d : EnumNames<Distribution>::names) {
    if (m.has(d)) given.push_back(d);
  }
  if (given.size() != 1) {
    entry.fail(in_quotes(entry.path()) + " needs exactly one distribution of " + join(names_of_distributions()));
  }
  read_distribution(m, given.front(), var);
  var.mode = enum_named<VaryMode>(
      m.choice("mode", "set", Keys(EnumNames<VaryMode>::names.begin(), EnumNames<VaryMode>::names.end())));
  if (var.mode != VaryMode::set && !var.numeric()) {
    m.at("mode").fail(in_quotes(m.path("mode")) + " " + std::string(name_of(var.mode)) +
                      " needs a number drawn: 'normal' or 'uniform'");
  }
  return var;
}

// The scenarios every sample starts from, with `set:` applied.
std::vector<SweepBase> read_bases(const Map& m, const std::vector<Override>& set,
                                  const std::shared_ptr<const ControllerRegistry>& controllers) {
  if (m.has("scenario") == m.has("scenarios")) {
    m.value().fail("a sweep names its base: 'scenario' (a file or a mapping) or 'scenarios' (a list of files)");
  }
  std::vector<SweepBase> bases;
  const auto load = [&](const Value& v) {
    const std::filesystem::path file = v.is_map() ? m.value().document().file() : v.existing_file();
    const std::string text = Document::read(file, v.is_map() ? "sweep spec" : "scenario file");
    const std::string root_key = v.is_map() ? "scenario" : "";
    bases.push_back({v.is_map() ? "inline" : v.text(), parse_scenario(text, file, {set, root_key, controllers}), text});
  };
  if (m.has("scenario")) {
    load(m.at("scenario"));
    return bases;
  }
  const Value list = m.at("scenarios");
  if (!list.is_sequence() || list.size() == 0) list.fail("'scenarios' must be a non-empty list of scenario files");
  for (std::size_t i = 0; i < list.size(); ++i) load(list.element(i));
  return bases;
}

// scale and offset need the base's number at the key.
void read_base_values(const Map& entry, SweepSpec& spec, Variable& var) {
  if (var.mode == VaryMode::set) return;
  for (const SweepBase& b : spec.bases) {
    var.base_values.push_back(numbers_at(b.scenario, var.key_path));
    if (var.base_values.back().empty()) {
      entry.at("mode").fail(in_quotes(entry.path("mode")) + " " + std::string(name_of(var.mode)) + " needs a number at " +
                            in_quotes(var.key_path) + " in " + b.label + ", which has none there");
    }
  }
}

void check_keys_unique(const Value& list, const std::vector<Override>& set, const std::vector<Variable>& vary) {
  std::set<std::string> keys;
  for (const Override& o : set) keys.insert(o.key_path);
  for (std::size_t j = 0; j < vary.size(); ++j) {
    if (!keys.insert(vary[j].key_path).second) {
      const Value key = list.element(j).child("key");
      key.fail(in_quotes(key.path()) + ": " + in_quotes(vary[j].key_path) + " is set or varied twice");
    }
  }
}

// FNV-1a, 64 bits: a fingerprint, not a defence against forgery.
void fnv1a(std::uint64_t& h, const std::string& text) {
  for (const unsigned char c : text) h = (h ^ c) * 0x100000001b3ull;
  h = (h ^ 0xff) * 0x100000001b3ull;  // a separator, so that ("ab", "c") differs from ("a", "bc")
}

std::string fingerprint(const std::string& spec_text, const SweepSpec& spec) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  fnv1a(h, spec_text);
  fnv1a(h, std::to_string(spec.samples));
  for (const SweepBase& b : spec.bases) fnv1a(h, b.text);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

// The variables of a `vary` list.
std::vector<Variable> read_vary(const Value& list, SweepSpec& spec, const std::vector<Override>& set) {
  if (!list.is_sequence()) list.fail("'vary' must be a list of {key, distribution}");
  std::vector<Variable> vary;
  for (std::size_t j = 0; j < list.size(); ++j) {
    vary.push_back(read_variable(list.element(j)));
    read_base_values(list.element(j).map(kVaryKeys), spec, vary.back());
  }
  check_keys_unique(list, set, vary);
  return vary;
}

}  // namespace

SweepSpec randomization_spec(const Scenario& base, const std::string& vary_yaml, const std::string& origin) {
  const Document doc(origin, vary_yaml, "randomization");
  SweepSpec spec;
  spec.name = base.name;
  spec.bases.push_back({base.name, base, ""});
  spec.vary = read_vary(doc.root(), spec, {});
  for (std::size_t j = 0; j < spec.vary.size(); ++j) {
    const Distribution d = spec.vary[j].distribution;
    if (d == Distribution::list || d == Distribution::grid) {
      doc.root().element(j).fail("entry " + std::to_string(j) +
                                 " draws per episode: normal, uniform or choice (a list or a grid indexes a sweep's "
                                 "samples)");
    }
  }
  spec.columns = sweep_columns(spec.bases);
  return spec;
}

std::uint64_t SweepSpec::grid_points() const {
  std::uint64_t points = 1;
  for (const Variable& v : vary) points *= v.distribution == Distribution::grid ? v.values.size() : 1;
  return points;
}

std::uint64_t SweepSpec::sample_count() const { return bases.size() * grid_points() * samples; }

SweepSpec load_sweep(const std::filesystem::path& given, const SweepLoadOptions& options) {
  const std::filesystem::path file = Document::locate(given, "sweep spec");
  const std::string text = Document::read(file, "sweep spec");
  const Document doc(file, text, "sweep spec");
  const Map m = doc.root().map(kSpecKeys);
  SweepSpec spec;
  spec.file = std::filesystem::absolute(file).lexically_normal();  // the same however it was named, for merges
  spec.name = m.has("name") ? m.text("name") : file.stem().string();
  spec.samples = static_cast<std::uint64_t>(m.require("samples").integer(Range{1.0, double(kMaxSweepSamples)}));
  if (options.samples) spec.samples = *options.samples;
  spec.seed = m.has("seed") ? m.at("seed").unsigned_integer() : 1;
  if (m.has("min_pass_rate")) spec.min_pass_rate = m.number("min_pass_rate", 0.0, Range{0.0, 1.0});
  const std::vector<Override> set = read_set(m);
  spec.bases = read_bases(m, set, options.controllers);
  const Value list = m.require("vary");
  spec.vary = read_vary(list, spec, set);
  if (spec.sample_count() > kMaxSweepSamples) {
    m.at("samples").fail("the sweep has " + std::to_string(spec.sample_count()) + " samples (bases x grid points x " +
                         "'samples'); at most " + std::to_string(kMaxSweepSamples) + " can run, their results kept");
  }
  spec.columns = sweep_columns(spec.bases);
  spec.fingerprint = fingerprint(text, spec);
  if (!options.validate_samples) return spec;
  detail::for_each_index(spec.sample_count(), options.jobs,
                         [&](std::uint64_t k) { sample_scenario(spec, draw_sample(spec, k)); });
  return spec;
}

}  // namespace quadsim
