// Sweep samples (docs/sweeps.md): the draws of sample k from (spec, k) alone, the sample
// as a scenario, and running samples on a thread pool.

#include "quadsim/scenario/batch/sweep.hpp"

#include <cmath>
#include <iomanip>
#include <limits>
#include <mutex>
#include <sstream>

#include "quadsim/engine/random.hpp"
#include "quadsim/scenario/run/detail/parallel.hpp"
#include "quadsim/scenario/run/monitors.hpp"
#include "quadsim/scenario/config/kinds.hpp"
#include "quadsim/scenario/batch/suite.hpp"
#include "quadsim/scenario/run/telemetry.hpp"

namespace quadsim {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Uniform in [0, 1) from the top 53 bits.
double unit_uniform(Xoshiro256pp& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

std::string number_text(double v) {
  std::string s;
  append_number(s, v);
  return s;
}

double draw_number(const Variable& var, std::uint64_t stream_seed) {
  if (var.distribution == Distribution::uniform) {
    Xoshiro256pp g(stream_seed);
    return var.low + (var.high - var.low) * unit_uniform(g);
  }
  NormalRng normal(stream_seed);
  const double x = var.mean + var.std * normal();
  return var.clipped ? std::clamp(x, var.low, var.high) : x;
}

// The drawn number applied to the base value(s): a number, or a list for a list key.
FieldValue numeric_value(const Variable& var, std::size_t base, double x) {
  if (var.mode == VaryMode::set) return x;
  const std::vector<double>& b = var.base_values[base];
  std::vector<double> out;
  for (double v : b) out.push_back(var.mode == VaryMode::scale ? v * x : v + x);
  if (out.size() == 1) return out.front();
  return out;
}

// As samples.csv and messages show it.
std::string value_text(const FieldValue& v) {
  if (const auto* x = std::get_if<double>(&v)) return number_text(*x);
  const std::vector<double>& list = std::get<std::vector<double>>(v);
  std::string text = "[";
  for (std::size_t i = 0; i < list.size(); ++i) text += (i == 0 ? "" : ", ") + number_text(list[i]);
  return text + "]";
}

std::size_t choose(const Variable& var, std::uint64_t stream_seed) {
  Xoshiro256pp g(stream_seed);
  const double u = unit_uniform(g);
  if (var.weights.empty()) return std::min(var.values.size() - 1, static_cast<std::size_t>(u * double(var.values.size())));
  double total = 0.0;
  for (double w : var.weights) total += w;
  double cumulative = 0.0;
  for (std::size_t i = 0; i + 1 < var.weights.size(); ++i) {
    cumulative += var.weights[i];
    if (u * total < cumulative) return i;
  }
  return var.weights.size() - 1;
}

}  // namespace

SampleDraw draw_sample(const SweepSpec& spec, std::uint64_t k, std::optional<std::uint64_t> sample_seed) {
  const std::uint64_t points = spec.grid_points();
  SampleDraw d;
  d.index = k;
  d.base = static_cast<std::size_t>(k / (points * spec.samples));
  d.seed = sample_seed ? *sample_seed : splitmix64(spec.seed, k);
  d.label = sample_seed ? "episode seed " + std::to_string(d.seed) : "sample " + std::to_string(k);
  const std::uint64_t replicate = k % spec.samples;
  std::uint64_t point = (k / spec.samples) % points;
  std::vector<std::size_t> grid_index(spec.vary.size(), 0);
  for (std::size_t j = spec.vary.size(); j-- > 0;) {
    if (spec.vary[j].distribution != Distribution::grid) continue;
    grid_index[j] = static_cast<std::size_t>(point % spec.vary[j].values.size());
    point /= spec.vary[j].values.size();
  }
  for (std::size_t j = 0; j < spec.vary.size(); ++j) {
    const Variable& var = spec.vary[j];
    const std::uint64_t stream = splitmix64(d.seed, 1 + j);
    std::string value;
    FieldValue set;
    switch (var.distribution) {
      case Distribution::normal:
      case Distribution::uniform:
        set = numeric_value(var, d.base, draw_number(var, stream));
        value = value_text(set);
        break;
      case Distribution::choice:
        value = var.values[choose(var, stream)];
        break;
      case Distribution::list:
        value = var.values[replicate % var.values.size()];
        break;
      case Distribution::grid:
        value = var.values[grid_index[j]];
        break;
    }
    d.values.push_back(std::move(value));
    d.set.push_back(std::move(set));
  }
  return d;
}

ScenarioSpec sample_spec(const SweepSpec& spec, const SampleDraw& draw) {
  const Scenario& base = spec.bases[draw.base].scenario;
  ScenarioSpec s = *base.spec;
  for (std::size_t j = 0; j < spec.vary.size(); ++j) {
    const Variable& var = spec.vary[j];
    const std::string origin = var.origin + ": " + draw.label + " sets " + var.key_path + " = " + draw.values[j];
    if (var.numeric()) {
      set_value(s, var.key_path, draw.set[j], origin);
    } else {
      apply_override(s, {var.key_path, draw.values[j], origin});
    }
  }
  s.seed = draw.seed;
  s.name = base.name + "_" + std::to_string(draw.index);
  return s;
}

Scenario sample_scenario(const SweepSpec& spec, const SampleDraw& draw) { return compile(sample_spec(spec, draw)); }

std::string sample_scenario_yaml(const SweepSpec& spec, std::uint64_t k) {
  return scenario_yaml(sample_spec(spec, draw_sample(spec, k)));
}

namespace {

// Calls put(column, value) for each metric of a run's vehicle: "z.rms_error", with
// several vehicles "NAME.z.rms_error"; the step's time is the scenario's, not a metric.
template <class Put>
void for_each_metric(const std::string& prefix, const std::vector<SignalMetrics>& metrics, Put&& put) {
  for (const SignalMetrics& m : metrics) {
    for (const auto& [name, value] : metric_fields(m)) {
      if (name != "t_step_s") put(prefix + std::string(name_of(m.signal)) + "." + std::string(name), value);
    }
  }
}

// Metric columns of a vehicle start with its name when there are several.
std::string vehicle_prefix(std::size_t vehicles, const std::string& name) { return vehicles == 1 ? "" : name + "."; }

void append_new(std::vector<std::string>& to, const std::string& s) {
  if (std::find(to.begin(), to.end(), s) == to.end()) to.push_back(s);
}

}  // namespace

SweepColumns sweep_columns(const std::vector<SweepBase>& bases) {
  SweepColumns c;
  for (const SweepBase& b : bases) {
    const FlightMetrics metrics(b.scenario);
    for (int v = 0; v < b.scenario.model->vehicle_count(); ++v) {
      const std::vector<VehicleConfig>& vehicles = b.scenario.model->config.vehicles;
      for_each_metric(vehicle_prefix(vehicles.size(), vehicles[static_cast<std::size_t>(v)].name), metrics.layout(v),
                      [&](const std::string& name, double) { append_new(c.metrics, name); });
    }
    for (const Expectation& e : b.scenario.expectations) append_new(c.expectations, e.label);
  }
  append_new(c.metrics, "contacts");
  return c;
}

namespace {

// The sample's row: its metrics by column (NaN where it has none), its expectations.
SampleResult result_of(const SweepSpec& spec, RunReport r) {
  SampleResult out;
  out.ran = true;
  out.outcome = r.outcome;
  out.metrics.assign(spec.columns.metrics.size(), kNaN);
  const auto put = [&](const std::string& name, double v) {
    const auto it = std::find(spec.columns.metrics.begin(), spec.columns.metrics.end(), name);
    if (it != spec.columns.metrics.end()) out.metrics[static_cast<std::size_t>(it - spec.columns.metrics.begin())] = v;
  };
  for (std::size_t v = 0; v < r.vehicles.size(); ++v) {
    for_each_metric(vehicle_prefix(r.vehicles.size(), r.vehicles[v].name), r.vehicles[v].metrics, put);
  }
  double contacts = 0.0;
  for (const ContactEvent& c : r.contacts) contacts += c.phase == ContactPhase::begin ? 1.0 : 0.0;
  put("contacts", contacts + static_cast<double>(r.contacts_dropped));
  out.expectations.assign(spec.columns.expectations.size(), -1);
  for (const ExpectationResult& e : r.expectations) {
    const auto it = std::find(spec.columns.expectations.begin(), spec.columns.expectations.end(), e.label);
    out.expectations[static_cast<std::size_t>(it - spec.columns.expectations.begin())] = e.passed ? 1 : 0;
  }
  const std::filesystem::path file = r.file;
  out.problem = first_problem(SuiteEntry{file, std::move(r), ""});
  std::replace(out.problem.begin(), out.problem.end(), '\n', ' ');  // one line of samples.csv
  return out;
}

// A sample's folder under SweepRunOptions::telemetry_dir: its index in 6 digits.
std::string sample_folder(std::uint64_t k) {
  std::ostringstream folder;
  folder << std::setw(6) << std::setfill('0') << k;
  return folder.str();
}

}  // namespace

SampleResult run_sample(const SweepSpec& spec, std::uint64_t k, const SweepRunOptions& options) {
  const Scenario s = sample_scenario(spec, draw_sample(spec, k));
  RunRequest request;
  request.stop_flag = options.stop_flag;
  if (options.telemetry_dir) request.out_dir = *options.telemetry_dir / sample_folder(k);
  return result_of(spec, run_scenario(s, request));
}

std::vector<PlannedOutput> planned_sample_outputs(const SweepSpec& spec, const Shard& shard,
                                                  const std::filesystem::path& telemetry_dir) {
  const std::uint64_t per_base = spec.sample_count() / spec.bases.size();
  std::vector<PlannedOutput> out;
  for (std::size_t b = 0; b < spec.bases.size(); ++b) {
    const std::uint64_t first = b * per_base;
    const std::uint64_t owned = shard.owned_of(first + per_base) - shard.owned_of(first);
    for (PlannedOutput o : planned_outputs(spec.bases[b].scenario, telemetry_dir / sample_folder(first))) {
      o.copies = owned;
      out.push_back(std::move(o));
    }
  }
  return out;
}

std::vector<SampleResult> run_sweep(const SweepSpec& spec, const SweepRunOptions& options) {
  const std::uint64_t count = spec.sample_count();
  const Shard& shard = options.shard;
  const std::uint64_t mine = shard.owned_of(count);
  std::vector<SampleResult> results(count);
  std::mutex progress;
  std::uint64_t done = 0;
  detail::for_each_index(mine, options.jobs, [&](std::uint64_t i) {
    const std::uint64_t k = shard.index + i * shard.count;
    if (options.stop_flag && options.stop_flag->load() != 0) return;
    SampleResult r = run_sample(spec, k, options);
    if (r.outcome == Outcome::interrupted) return;  // not a result: it did not run to its end
    results[k] = std::move(r);
    const std::lock_guard lock(progress);
    ++done;
    if (options.on_progress) options.on_progress(done, mine);
  });
  return results;
}

}  // namespace quadsim
