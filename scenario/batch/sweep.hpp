#pragma once
// Monte Carlo sweeps (docs/sweeps.md): one or more base scenarios, values varied by key
// path from seeded distributions, every sample run like a scenario and judged by its
// expectations; then the pass rate with its Wilson interval, the metrics' percentiles
// and the worst samples. Sample k depends only on (spec, k): its seed and its draws come
// from the sweep seed and k alone, so results are the same bytes for any thread count
// or shard, and any sample can be written out as a scenario and replayed.

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "quadsim/scenario/batch/shard.hpp"
#include "quadsim/scenario/config/scenario.hpp"
#include "quadsim/scenario/run/run.hpp"

namespace quadsim {

// A sweep's distributions, and how a drawn number becomes the value: itself, the base
// value times it, or plus it.
enum class Distribution { normal, uniform, choice, list, grid };
template <>
struct EnumNames<Distribution> {
  static constexpr std::array<std::string_view, 5> names{"normal", "uniform", "choice", "list", "grid"};
};
enum class VaryMode { set, scale, offset };
template <>
struct EnumNames<VaryMode> {
  static constexpr std::array<std::string_view, 3> names{"set", "scale", "offset"};
};

// One varied key path.
struct Variable {
  std::string key_path;  // e.g. "airframe.mass_kg", "initial.p_W_m[0]"
  Distribution distribution = Distribution::uniform;
  VaryMode mode = VaryMode::set;
  double mean = 0.0, std = 0.0;          // normal, in the key's unit (scale: [-])
  double low = 0.0, high = 0.0;          // uniform on [low, high); normal's clip if clipped
  bool clipped = false;                  // normal: clamped to [low, high]
  std::vector<std::string> values;       // choice, list, grid: each as YAML
  std::vector<double> weights;           // choice: relative, one per value (empty: equal)
  std::string origin;                    // the entry's position, "spec.yaml:12:5", for messages
  std::vector<std::vector<double>> base_values;  // scale, offset: per base, the number(s) at key_path
  bool numeric() const { return distribution == Distribution::normal || distribution == Distribution::uniform; }
};

// A scenario every sample starts from: a file, or the spec's inline `scenario:`.
struct SweepBase {
  std::string label;  // the file as written in the spec, or "inline"
  Scenario scenario;  // loaded with the spec's `set:` applied; each sample edits a copy of its spec
  std::string text;   // its YAML as read (the spec's own for an inline one), for the fingerprint
};

// What samples.csv and the summary hold per sample, the same for every sample: the
// metrics of every base (the union, in order of first appearance) and the labels of the
// expectations.
struct SweepColumns {
  std::vector<std::string> metrics;       // "z.rms_error", "NAME.z.rms_error", "contacts"
  std::vector<std::string> expectations;  // expectation labels
};

SweepColumns sweep_columns(const std::vector<SweepBase>& bases);

struct SweepSpec {
  std::filesystem::path file;        // absolute
  std::string name;                   // default: the file's stem
  std::vector<SweepBase> bases;       // `scenario:` or `scenarios:`
  std::vector<Variable> vary;
  std::uint64_t samples = 1;          // per base and grid point
  std::uint64_t seed = 1;
  std::optional<double> min_pass_rate;  // the Wilson lower bound must reach it, else exit 1
  SweepColumns columns;
  // 16 hex digits of FNV-1a over the spec's text, the sample count and every base
  // scenario's text: shards of one sweep have the same one.
  std::string fingerprint;

  // The grid's points: every combination of the grid variables' values (the last fastest
  // in the sample index); 1 without grids.
  std::uint64_t grid_points() const;
  // bases x grid points x samples: the number of runs.
  std::uint64_t sample_count() const;
};

// The most runs a sweep may have: their results are kept for the percentiles
// (a few hundred bytes each).
inline constexpr std::uint64_t kMaxSweepSamples = 1000000;

struct SweepLoadOptions {
  int jobs = 1;                          // threads validating the samples
  std::optional<std::uint64_t> samples = std::nullopt;  // replaces the spec's `samples` (--samples)
  bool validate_samples = true;          // false: the spec and its bases only (merging validated shards)
  // The controller types the bases may name; default: default_controllers().
  std::shared_ptr<const ControllerRegistry> controllers = nullptr;
};

// Reads and validates a spec and every one of its samples (loading each like a scenario),
// before anything runs. Throws ScenarioError: at the spec's key, or, for a sample that is
// not a valid scenario, at the varied key's origin naming the sample and the value.
SweepSpec load_sweep(const std::filesystem::path& file, const SweepLoadOptions& options = {});

// Per-episode draws inside a learning environment (docs/python.md): a `vary` list as a
// sweep spec's (docs/sweeps.md), YAML text named `origin` in messages, over one base
// scenario; normal, uniform and choice only (a list or a grid indexes samples, which an
// environment's episodes are not). The spec of a sweep of one sample. Throws
// ScenarioError at the entry.
SweepSpec randomization_spec(const Scenario& base, const std::string& vary_yaml, const std::string& origin);

// Sample k: splitmix64(seed, k) (engine/random.hpp) is its scenario seed; variable j
// draws from a generator seeded with splitmix64(sample seed, 1 + j). With sample_seed,
// that is the sample's seed instead (an environment's episode seed).
struct SampleDraw {
  std::uint64_t index = 0;
  std::string label;                 // in messages: "sample 12", or "episode seed 7" (a sample_seed given)
  std::size_t base = 0;              // into SweepSpec::bases
  std::uint64_t seed = 0;
  std::vector<std::string> values;   // per variable, the value given to its key, as samples.csv shows it
  std::vector<FieldValue> set;       // per variable, a drawn number's value (scale and offset applied)
};
SampleDraw draw_sample(const SweepSpec& spec, std::uint64_t k, std::optional<std::uint64_t> sample_seed = std::nullopt);

// Sample k as a spec: a copy of its base's with the drawn values set (numbers as typed
// values, a choice's value read like --set's) and its seed, each named in messages by its
// variable's position. Throws ScenarioError for a value of the wrong kind.
ScenarioSpec sample_spec(const SweepSpec& spec, const SampleDraw& draw);

// Sample k as a scenario (compiled). Throws ScenarioError.
Scenario sample_scenario(const SweepSpec& spec, const SampleDraw& draw);

// Sample k as a scenario file that `quadsim run` flies exactly as the sweep did: the base
// with the sample's values and seed, file paths absolute. Throws ScenarioError.
std::string sample_scenario_yaml(const SweepSpec& spec, std::uint64_t k);

struct SampleResult {
  bool ran = false;  // false: not run (interrupted before it)
  Outcome outcome = Outcome::ok;
  std::string problem;                      // the first thing that went wrong, "" if none
  std::vector<double> metrics;              // by SweepColumns::metrics; NaN: none
  std::vector<signed char> expectations;    // by SweepColumns::expectations: 1 passed, 0 failed, -1 not this sample's
  bool passed() const { return ran && outcome == Outcome::ok; }
};

struct SweepRunOptions {
  int jobs = 1;
  const StopFlag* stop_flag = nullptr;
  // Each sample's telemetry.csv and summary.json in DIR/<index, 6 digits>; none if empty.
  std::optional<std::filesystem::path> telemetry_dir;
  std::function<void(std::uint64_t done, std::uint64_t total)> on_progress;  // from one thread at a time
  Shard shard = {};  // run the samples this shard owns
};

// Runs sample k alone. Throws ScenarioError (a spec validated by load_sweep does not).
SampleResult run_sample(const SweepSpec& spec, std::uint64_t k, const SweepRunOptions& options = {});

// The telemetry the shard's samples stream into telemetry_dir/K/ (SweepRunOptions), each
// estimated from its base scenario (a varied duration or rate is not foreseen), for
// require_output_space.
std::vector<PlannedOutput> planned_sample_outputs(const SweepSpec& spec, const Shard& shard,
                                                  const std::filesystem::path& telemetry_dir);

// Runs every sample of the shard; results by index (the sweep's every sample). Samples of
// other shards, and those not reached when the stop flag is set, are left with ran = false.
std::vector<SampleResult> run_sweep(const SweepSpec& spec, const SweepRunOptions& options);

// The Wilson score interval for `passed` of `n` at z = 1.96 (95 %): [0, 1] for n = 0.
struct Interval {
  double low = 0.0, high = 1.0;
};
Interval wilson_interval(std::uint64_t passed, std::uint64_t n, double z = 1.959963984540054);

// The p-quantile (0..1) of sorted values by linear interpolation between order
// statistics (NumPy's default); NaN for none.
double quantile(const std::vector<double>& sorted, double p);

// Each variable's number in each sample that ran, [variable j][sample index]: the value
// its key was given if that is a number (a scale or offset applied: what samples.csv
// holds under the key's name), NaN otherwise. Each sample is drawn once.
using VariableNumbers = std::vector<std::vector<double>>;
VariableNumbers variable_numbers(const SweepSpec& spec, const std::vector<SampleResult>& results);

// How well each variable's values separate the passed samples from the failed:
// |mean(pass) - mean(fail)| / sqrt((var(pass) + var(fail)) / 2), Cohen's d; NaN for a
// variable that is not a number, or without both passes and failures.
std::vector<double> separation_scores(const std::vector<SampleResult>& results, const VariableNumbers& numbers);

// A sample's row of samples.csv (no newline): the one form of a result outside memory,
// which shards write, merge reads and quadsim-mpi's ranks send to the root.
std::string sample_row(const SweepSpec& spec, std::uint64_t k, const SampleResult& r);
// A row read back, as its fields or its text: (index, result). Throws
// std::invalid_argument saying what is wrong with it.
std::pair<std::uint64_t, SampleResult> read_sample_row(const SweepSpec& spec, const std::vector<std::string>& fields);
std::pair<std::uint64_t, SampleResult> read_sample_row(const SweepSpec& spec, std::string_view row);

// The outputs, every one the same bytes for any thread count (no wall times in them).
// Each throws OutputError naming its file.
void write_samples_csv(const SweepSpec& spec, const std::vector<SampleResult>& results,
                       const std::filesystem::path& file);
void write_sweep_summary(const SweepSpec& spec, const std::vector<SampleResult>& results,
                         const std::filesystem::path& file);
void write_sweep_report(const SweepSpec& spec, const std::vector<SampleResult>& results,
                        const std::filesystem::path& file);
void write_sweep_junit(const SweepSpec& spec, const std::vector<SampleResult>& results,
                       const std::filesystem::path& file);

// Whether every sample the shard owns ran (not interrupted).
bool shard_complete(const std::vector<SampleResult>& results, const Shard& shard = {});

// exit_codes.hpp: the stop's code (stopped_by(stop_signal)) if the shard is not complete;
// for the whole sweep, failed if the pass rate's Wilson lower bound is below
// min_pass_rate; else ok.
int sweep_exit_code(const SweepSpec& spec, const std::vector<SampleResult>& results, const Shard& shard = {},
                    int stop_signal = 0);

// A shard's DIR/shard.json: the spec (file, fingerprint), the build, the shard, and
// whether all of its samples ran. Throws OutputError.
void write_shard_manifest(const SweepSpec& spec, const Shard& shard, const std::vector<SampleResult>& results,
                          const std::filesystem::path& file);

class MergeError : public std::runtime_error {
 public:
  using runtime_error::runtime_error;
};

struct MergedSweep {
  SweepSpec spec;
  std::vector<SampleResult> results;  // every sample
};

// The shards' DIR/shard.json and DIR/samples.csv as one sweep, whose outputs are the bytes
// of the unsharded run. Throws MergeError naming the directory: shards of different specs
// or builds, a shard missing, given twice or incomplete, a samples.csv that is not its
// shard's.
MergedSweep merge_shards(const std::vector<std::filesystem::path>& dirs);

}  // namespace quadsim
