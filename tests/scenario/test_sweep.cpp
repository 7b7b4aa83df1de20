// Sweeps: the numbers a scenario read (defaults included), the distributions' sample
// moments against their closed forms, seeds from (sweep seed, index) alone, the Wilson
// interval and the quantiles against hand-computed values, results that do not depend on
// the thread count or the shards, a sample written out as a scenario that flies the same
// flight; shards from the option and the schedulers' variables; quoted CSV fields.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>

#include "quadsim/engine/random.hpp"
#include "quadsim/scenario/config/detail/csv_table.hpp"
#include "quadsim/scenario/run/run.hpp"
#include "quadsim/scenario/batch/sweep.hpp"
#include "quadsim/world/assets.hpp"
#include "apps/shard_source.hpp"
#include "scratch.hpp"

namespace quadsim {
namespace {

namespace fs = std::filesystem;

TEST(NumbersAt, GivesTheFilesValuesAndTheDefaultsTheReaderUsed) {
  const Scenario s = parse_scenario("initial: {p_W_m: [1, 2, 3]}\nairframe: {mass_kg: 0.5}\n", "n.yaml");
  EXPECT_EQ(numbers_at(s, "airframe.mass_kg"), std::vector<double>{0.5});
  EXPECT_EQ(numbers_at(s, "initial.p_W_m"), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(numbers_at(s, "initial.p_W_m[1]"), std::vector<double>{2});
  // Defaults: the airframe's inertia and motor time constant (luukkonen2011).
  EXPECT_EQ(numbers_at(s, "airframe.inertia_kg_m2"), (std::vector<double>{4.856e-3, 4.856e-3, 8.801e-3}));
  EXPECT_EQ(numbers_at(s, "airframe.motor.time_constant_s").size(), 1u);
  EXPECT_EQ(numbers_at(s, "controller.mass_error"), std::vector<double>{0.0});
  EXPECT_TRUE(numbers_at(s, "controller.type").empty());
}

// A spec by hand: hover for its draws (nothing is run or validated).
SweepSpec spec_of(std::vector<Variable> vary, std::uint64_t samples, std::uint64_t seed = 7) {
  SweepSpec spec;
  spec.file = "by_hand.yaml";
  spec.name = "by_hand";
  spec.bases.push_back({"hover", load_scenario(asset_path("scenarios/hover.yaml")), ""});
  spec.vary = std::move(vary);
  spec.samples = samples;
  spec.seed = seed;
  return spec;
}

std::vector<double> drawn(const SweepSpec& spec, std::size_t j) {
  std::vector<double> x;
  for (std::uint64_t k = 0; k < spec.sample_count(); ++k) x.push_back(std::stod(draw_sample(spec, k).values[j]));
  return x;
}

struct Moments {
  double mean = 0.0, variance = 0.0;
};
Moments moments(const std::vector<double>& x) {
  Moments m;
  for (double v : x) m.mean += v / double(x.size());
  for (double v : x) m.variance += (v - m.mean) * (v - m.mean) / double(x.size() - 1);
  return m;
}

constexpr std::uint64_t kDraws = 10000;

// A variable of `key`: normal(a = mean, b = std) or uniform(a = low, b = high).
Variable numeric(const char* key, Distribution d, double a, double b) {
  Variable v;
  v.key_path = key;
  v.distribution = d;
  (d == Distribution::normal ? v.mean : v.low) = a;
  (d == Distribution::normal ? v.std : v.high) = b;
  return v;
}

// A variable of `key` taking `values` as `d` (choice, list or grid).
Variable discrete(const char* key, Distribution d, std::vector<std::string> values) {
  Variable v;
  v.key_path = key;
  v.distribution = d;
  v.values = std::move(values);
  return v;
}

TEST(Distributions, NormalMomentsWithinThreeStandardErrors) {
  const Variable v = numeric("airframe.mass_kg", Distribution::normal, 0.468, 0.02);
  const Moments m = moments(drawn(spec_of({v}, kDraws), 0));
  const double n = double(kDraws);
  EXPECT_NEAR(m.mean, v.mean, 3.0 * v.std / std::sqrt(n));
  // The sample variance's standard error for a normal: sigma^2 sqrt(2 / (n - 1)).
  EXPECT_NEAR(m.variance, v.std * v.std, 3.0 * v.std * v.std * std::sqrt(2.0 / (n - 1.0)));
}

TEST(Distributions, UniformMomentsWithinThreeStandardErrors) {
  const Variable v = numeric("airframe.mass_kg", Distribution::uniform, 0.4, 0.6);
  const std::vector<double> x = drawn(spec_of({v}, kDraws), 0);
  const Moments m = moments(x);
  const double n = double(kDraws), w = v.high - v.low;
  const double variance = w * w / 12.0, mu4 = std::pow(w, 4) / 80.0;
  EXPECT_NEAR(m.mean, 0.5, 3.0 * std::sqrt(variance / n));
  EXPECT_NEAR(m.variance, variance, 3.0 * std::sqrt((mu4 - variance * variance) / n));
  for (double s : x) ASSERT_TRUE(s >= v.low && s < v.high) << s;
}

TEST(Distributions, ClippedNormalStaysInsideAndPilesUpAtTheBoundsAsTheTailsPredict) {
  Variable v = numeric("initial.p_W_m[0]", Distribution::normal, 0.0, 1.0);
  v.clipped = true;
  v.low = -1.0;
  v.high = 1.5;
  const std::vector<double> x = drawn(spec_of({v}, kDraws), 0);
  double at_low = 0, at_high = 0;
  for (double s : x) {
    ASSERT_TRUE(s >= v.low && s <= v.high) << s;
    at_low += s == v.low ? 1 : 0;
    at_high += s == v.high ? 1 : 0;
  }
  // P(z < -1) = 0.158655, P(z > 1.5) = 0.066807; binomial standard errors.
  const double n = double(kDraws), p_low = 0.5 * std::erfc(1.0 / std::sqrt(2.0)), p_high = 0.5 * std::erfc(1.5 / std::sqrt(2.0));
  EXPECT_NEAR(at_low / n, p_low, 3.0 * std::sqrt(p_low * (1 - p_low) / n));
  EXPECT_NEAR(at_high / n, p_high, 3.0 * std::sqrt(p_high * (1 - p_high) / n));
}

TEST(Distributions, ChoiceFrequenciesFollowTheWeights) {
  Variable v = discrete("airframe.mass_kg", Distribution::choice, {"0.4", "0.5", "0.6"});
  v.weights = {1.0, 2.0, 1.0};
  std::map<double, double> count;
  for (double s : drawn(spec_of({v}, kDraws), 0)) count[s] += 1.0;
  const double n = double(kDraws);
  for (const auto& [value, p] : std::map<double, double>{{0.4, 0.25}, {0.5, 0.5}, {0.6, 0.25}}) {
    EXPECT_NEAR(count[value] / n, p, 3.0 * std::sqrt(p * (1 - p) / n)) << value;
  }
}

TEST(Distributions, ListCyclesAndGridIsFullFactorialTimesTheSamples) {
  const Variable list = discrete("airframe.mass_kg", Distribution::list, {"0.4", "0.5", "0.6"});
  const Variable a = discrete("initial.p_W_m[0]", Distribution::grid, {"1", "2"});
  const Variable b = discrete("initial.p_W_m[1]", Distribution::grid, {"10", "20", "30"});
  const SweepSpec spec = spec_of({list, a, b}, 4);
  ASSERT_EQ(spec.sample_count(), 24u);
  std::map<std::pair<std::string, std::string>, int> points;
  for (std::uint64_t k = 0; k < 24; ++k) {
    const SampleDraw d = draw_sample(spec, k);
    EXPECT_EQ(d.values[0], list.values[(k % 4) % 3]);  // the replicate picks the list's value
    ++points[{d.values[1], d.values[2]}];
    EXPECT_EQ(d.values[2], b.values[(k / 4) % 3]);     // the last grid variable fastest
  }
  EXPECT_EQ(points.size(), 6u);
  for (const auto& [point, n] : points) EXPECT_EQ(n, 4) << point.first << "," << point.second;
}

TEST(Distributions, ScaleAndOffsetApplyToTheBaseValueOrEachElementOfAList) {
  Variable scale = numeric("airframe.inertia_kg_m2", Distribution::uniform, 2.0, 2.0);
  scale.mode = VaryMode::scale;
  scale.base_values = {{1.0, 2.0, 3.5}};
  Variable offset = numeric("initial.p_W_m[2]", Distribution::uniform, 0.25, 0.25);
  offset.mode = VaryMode::offset;
  offset.base_values = {{1.0}};
  const SampleDraw d = draw_sample(spec_of({scale, offset}, 1), 0);
  EXPECT_EQ(d.values[0], "[2, 4, 7]");
  EXPECT_EQ(d.values[1], "1.25");
}

TEST(Seeds, SampleKsSeedIsTheKthSplitMixOutputAndDrawsDependOnKAlone) {
  const Variable v = numeric("airframe.mass_kg", Distribution::uniform, 0.4, 0.6);
  const SweepSpec small = spec_of({v}, 10, 99), large = spec_of({v}, 1000, 99);
  for (std::uint64_t k = 0; k < 10; ++k) {
    EXPECT_EQ(draw_sample(small, k).seed, splitmix64(99, k));
    EXPECT_EQ(draw_sample(small, k).values, draw_sample(large, k).values);  // not on the sample count
  }
  EXPECT_NE(draw_sample(small, 0).values, draw_sample(spec_of({v}, 10, 100), 0).values);
}

TEST(Wilson, MatchesHandComputedIntervals) {
  // 8 of 10: p = 0.8, z^2 = 3.841459; centre 0.716740, half-width 0.226578.
  const Interval i = wilson_interval(8, 10);
  EXPECT_NEAR(i.low, 0.490162, 1e-6);
  EXPECT_NEAR(i.high, 0.943318, 1e-6);
  // None of n: [0, z^2 / (n + z^2)].
  const Interval zero = wilson_interval(0, 500);
  EXPECT_EQ(zero.low, 0.0);
  EXPECT_NEAR(zero.high, 3.841459 / 503.841459, 1e-9);
  EXPECT_NEAR(wilson_interval(500, 500).low, 1.0 - 3.841459 / 503.841459, 1e-9);
  EXPECT_EQ(wilson_interval(0, 0).high, 1.0);
}

TEST(Quantile, InterpolatesBetweenOrderStatisticsLikeNumPy) {
  const std::vector<double> x{1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(quantile(x, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile(x, 0.05), 1.15);
  EXPECT_DOUBLE_EQ(quantile(x, 1.0), 4.0);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(quantile({1, inf, inf}, 0.9), inf);
  EXPECT_TRUE(std::isnan(quantile({}, 0.5)));
}

// The tests' short hover sweep: 6 samples of each of PD and fuzzy.
const fs::path kSpec = fs::path(QUADSIM_TEST_DATA_DIR) / "sweeps" / "hover_small.yaml";

TEST(Sweep, OutputsAreTheSameBytesForOneAndTwoThreads) {
  const fs::path dir = test::scratch_dir("sweep_jobs");
  const SweepSpec spec = load_sweep(kSpec, {2});
  ASSERT_EQ(spec.sample_count(), 12u);
  for (int jobs : {1, 2}) {
    const std::vector<SampleResult> results = run_sweep(spec, {jobs, nullptr, std::nullopt, {}, {}});
    const fs::path out = dir / std::to_string(jobs);
    fs::create_directories(out);
    write_samples_csv(spec, results, out / "samples.csv");
    write_sweep_summary(spec, results, out / "summary.json");
    write_sweep_report(spec, results, out / "report.md");
    write_sweep_junit(spec, results, out / "junit.xml");
  }
  for (const char* f : {"samples.csv", "summary.json", "report.md", "junit.xml"}) {
    EXPECT_EQ(test::read_file(dir / "1" / f), test::read_file(dir / "2" / f)) << f;
  }
  // Some samples pass and some fail: the mass error matters at this bound.
  const std::string csv = test::read_file(dir / "1" / "samples.csv");
  EXPECT_NE(csv.find(",ok,1,"), std::string::npos);
  EXPECT_NE(csv.find(",failed_expectations,0,"), std::string::npos);
}

// A result's row (the form shards write and MPI ranks send) reads back as the result,
// bit for bit; a row of another shape is refused saying why.
TEST(Sweep, ASamplesRowReadsBackAsItsResult) {
  const SweepSpec spec = load_sweep(kSpec);
  SampleResult r;
  r.ran = true;
  r.outcome = Outcome::failed_expectations;
  r.metrics.assign(spec.columns.metrics.size(), 0.1 + 1e-17);
  r.metrics.front() = std::nan("");
  r.metrics.back() = 1.0 / 3.0;
  r.expectations.assign(spec.columns.expectations.size(), 1);
  r.expectations.front() = -1;
  r.expectations.back() = 0;
  r.problem = "z: \"settling\", 7.2 s > 5 s";
  const auto [k, back] = read_sample_row(spec, sample_row(spec, 11, r));
  EXPECT_EQ(k, 11u);
  EXPECT_TRUE(back.ran);
  EXPECT_EQ(back.outcome, r.outcome);
  ASSERT_EQ(back.metrics.size(), r.metrics.size());
  EXPECT_TRUE(std::isnan(back.metrics.front()));
  for (std::size_t i = 1; i < r.metrics.size(); ++i) EXPECT_EQ(back.metrics[i], r.metrics[i]) << i;
  EXPECT_EQ(back.expectations, r.expectations);
  EXPECT_EQ(back.problem, r.problem);
  const std::size_t fields = 5 + spec.vary.size() + spec.columns.metrics.size() + spec.columns.expectations.size();
  try {
    read_sample_row(spec, std::string_view("3,7,ok"));
    ADD_FAILURE() << "a short row was read";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "3 fields, not " + std::to_string(fields));
  }
}

TEST(Sweep, ASampleWrittenAsAScenarioFliesTheSameFlight) {
  const fs::path dir = test::scratch_dir("sweep_replay");
  const SweepSpec spec = load_sweep(kSpec);
  for (std::uint64_t k : {3u, 10u}) {
    const SampleResult in_sweep = run_sample(spec, k);
    const Scenario replay = parse_scenario(sample_scenario_yaml(spec, k), dir / "replay.yaml");
    EXPECT_EQ(replay.model->config.seed, draw_sample(spec, k).seed);
    const RunReport r = run_scenario(replay, {});
    ASSERT_EQ(r.vehicles.size(), 1u);
    const SignalMetrics& z = r.vehicles[0].metrics[2];
    ASSERT_EQ(z.signal, TrackedSignal::z);
    const auto& columns = spec.columns.metrics;
    const auto column = std::find(columns.begin(), columns.end(), "z.rms_error") - columns.begin();
    EXPECT_EQ(in_sweep.metrics[static_cast<std::size_t>(column)], z.tracking.rms_error) << k;  // bit for bit
    EXPECT_EQ(in_sweep.outcome, r.outcome);
  }
}

TEST(Shard, ParsesIOfNAndRefusesWhatIsNotOne) {
  const Shard s = parse_shard("2/5", "--shard 2/5");
  EXPECT_EQ(s.index, 2u);
  EXPECT_EQ(s.count, 5u);
  EXPECT_TRUE(s.owns(7));
  EXPECT_FALSE(s.owns(8));
  const auto message = [](const std::string& text) {
    try {
      parse_shard(text, "--shard " + text);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("5/5"), "--shard 5/5: shard 5/5 is not one of 0/N to (N-1)/N with N >= 1");
  EXPECT_EQ(message("0/0"), "--shard 0/0: shard 0/0 is not one of 0/N to (N-1)/N with N >= 1");
  EXPECT_EQ(message("1"), "--shard 1: expected I/N, e.g. 0/4 (the first of four shards)");
  EXPECT_EQ(message("-1/3"), "--shard -1/3: expected I/N, e.g. 0/4 (the first of four shards)");
}

// Sets the variables for one scope.
class Environment {
 public:
  explicit Environment(std::vector<std::pair<const char*, const char*>> vars) : vars_(std::move(vars)) {
    for (const auto& [name, value] : vars_) setenv(name, value, 1);
  }
  ~Environment() {
    for (const auto& [name, value] : vars_) unsetenv(name);
  }

 private:
  std::vector<std::pair<const char*, const char*>> vars_;
};

TEST(Shard, ComesFromSlurmArraysAndKubernetesIndexedJobs) {
  EXPECT_FALSE(shard_from_environment().has_value());
  {
    const Environment slurm({{"SLURM_ARRAY_TASK_ID", "12"}, {"SLURM_ARRAY_TASK_MIN", "10"}, {"SLURM_ARRAY_TASK_COUNT", "4"}});
    EXPECT_EQ(choose_shard(std::nullopt).describe(), "2/4");
    EXPECT_EQ(choose_shard("1/3").describe(), "1/3");  // the option wins
  }
  {
    const Environment k8s({{"JOB_COMPLETION_INDEX", "3"}, {"QUADSIM_SHARD_COUNT", "8"}});
    EXPECT_EQ(choose_shard(std::nullopt).describe(), "3/8");
  }
  const Environment half(std::vector<std::pair<const char*, const char*>>{{"JOB_COMPLETION_INDEX", "3"}});
  EXPECT_THROW(shard_from_environment(), std::invalid_argument);
}

TEST(Shard, ShardsRunEachSampleOnceAndMergeIntoTheWholeRunsBytes) {
  const fs::path dir = test::scratch_dir("sweep_shards");
  const SweepSpec spec = load_sweep(kSpec);
  const std::vector<SampleResult> whole = run_sweep(spec, {1, nullptr, std::nullopt, {}, {}});
  write_samples_csv(spec, whole, dir / "whole.csv");
  std::vector<fs::path> shards;
  for (std::uint64_t i = 0; i < 5; ++i) {  // 12 samples in 5 shards: 3, 3, 2, 2, 2
    const Shard shard{i, 5};
    const std::vector<SampleResult> part = run_sweep(spec, {1, nullptr, std::nullopt, {}, shard});
    for (std::uint64_t k = 0; k < part.size(); ++k) EXPECT_EQ(part[k].ran, shard.owns(k)) << k;
    EXPECT_TRUE(shard_complete(part, shard));
    EXPECT_EQ(sweep_exit_code(spec, part, shard), code(ExitCode::ok));
    shards.push_back(dir / std::to_string(i));
    fs::create_directories(shards.back());
    write_samples_csv(spec, part, shards.back() / "samples.csv");
    write_shard_manifest(spec, shard, part, shards.back() / "shard.json");
  }
  const MergedSweep merged = merge_shards(shards);
  write_samples_csv(merged.spec, merged.results, dir / "merged.csv");
  EXPECT_EQ(test::read_file(dir / "whole.csv"), test::read_file(dir / "merged.csv"));
  std::ofstream(shards[3] / "samples.csv", std::ios::app) << "3,1,0,0,pd,ok,1\n";
  EXPECT_THROW(merge_shards(shards), MergeError);
}

TEST(Shard, IsCompleteWhenEverySampleItOwnsRanAndInterruptedOtherwise) {
  const SweepSpec spec = load_sweep(kSpec);
  const Shard first{0, 5}, second{1, 5};  // sample 5 is the first shard's, not the second's
  std::vector<SampleResult> part = run_sweep(spec, {1, nullptr, std::nullopt, {}, first});
  part[5].ran = false;
  EXPECT_FALSE(shard_complete(part, first));
  EXPECT_EQ(sweep_exit_code(spec, part, first), 130);
  std::vector<SampleResult> other = run_sweep(spec, {1, nullptr, std::nullopt, {}, second});
  EXPECT_TRUE(shard_complete(other, second));
  EXPECT_FALSE(shard_complete(other, first));  // the first shard's samples did not run here
}

TEST(CsvTable, ReadsQuotedFieldsWithCommasAndQuotes) {
  const fs::path file = test::scratch_dir("csv_quotes") / "q.csv";
  std::ofstream(file) << "a, \"b, c\" ,\"say \"\"hi\"\"\",\n";
  const csv::Table table(file, "table");
  const std::vector<csv::Field>& f = table.lines().at(0).fields;
  ASSERT_EQ(f.size(), 4u);
  EXPECT_EQ(f[0].text, "a");
  EXPECT_EQ(f[1].text, "b, c");
  EXPECT_EQ(f[1].column, 4);
  EXPECT_EQ(f[2].text, "say \"hi\"");
  EXPECT_EQ(f[3].text, "");
}

}  // namespace
}  // namespace quadsim
