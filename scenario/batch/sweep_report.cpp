// A sweep's outputs (docs/sweeps.md): samples.csv, summary.json, report.md and JUnit,
// from the results by index alone, so that they are the same bytes however the samples
// were run.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <iomanip>
#include <map>
#include <optional>
#include <sstream>

#include "quadsim/scenario/config/detail/csv_table.hpp"
#include "quadsim/scenario/batch/detail/junit.hpp"
#include "quadsim/scenario/run/json_output.hpp"
#include "quadsim/scenario/config/kinds.hpp"
#include "quadsim/scenario/batch/sweep.hpp"
#include "quadsim/scenario/run/telemetry.hpp"

namespace quadsim {

namespace {

constexpr std::size_t kWorstListed = 5;

// A CSV field: quoted when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// ",field" at the end of a line (appended piecewise: GCC 12 warns falsely on "," + s).
void append_field(std::string& line, const std::string& field) {
  line += ',';
  line += field;
}

std::string number_cell(double v) {
  std::string s;
  if (!std::isnan(v)) append_number(s, v);
  return s;
}

const char* expectation_cell(signed char e) { return e < 0 ? "" : (e ? "pass" : "fail"); }

// One pass/fail count with its Wilson interval.
struct Rate {
  std::uint64_t n = 0, passed = 0;
  void add(bool pass) {
    ++n;
    passed += pass ? 1 : 0;
  }
  double rate() const { return n == 0 ? std::nan("") : double(passed) / double(n); }
  Interval interval() const { return wilson_interval(passed, n); }
};

Json rate_json(const Rate& r) {
  const Interval i = r.interval();
  return {{"samples", r.n}, {"passed", r.passed}, {"pass_rate", r.rate()}, {"interval_95", {i.low, i.high}}};
}

// An expectation's failure rate and interval: for no_collision, the collision probability.
Json failure_json(const Rate& r) {
  const Interval i = r.interval();
  return {{"fail_rate", 1.0 - r.rate()}, {"fail_interval_95", {1.0 - i.high, 1.0 - i.low}}};
}

// The pass rate per value of each discrete variable (and per base, with several).
struct Group {
  std::string by, value;
  Rate rate;
};

std::vector<Group> groups(const SweepSpec& spec, const std::vector<SampleResult>& results) {
  std::map<std::pair<std::string, std::string>, Rate> rates;
  std::vector<std::pair<std::string, std::string>> order;
  const auto add = [&](const std::string& by, const std::string& value, bool pass) {
    auto [it, fresh] = rates.try_emplace({by, value});
    if (fresh) order.push_back({by, value});
    it->second.add(pass);
  };
  for (std::uint64_t k = 0; k < results.size(); ++k) {
    if (!results[k].ran) continue;
    const SampleDraw d = draw_sample(spec, k);
    if (spec.bases.size() > 1) add("scenario", spec.bases[d.base].label, results[k].passed());
    for (std::size_t j = 0; j < spec.vary.size(); ++j) {
      if (!spec.vary[j].numeric()) add(spec.vary[j].key_path, d.values[j], results[k].passed());
    }
  }
  std::vector<Group> out;
  for (const auto& key : order) out.push_back({key.first, key.second, rates[key]});
  return out;
}

struct MetricStats {
  std::vector<double> sorted;                               // every value the samples have
  std::vector<std::pair<std::uint64_t, double>> worst;      // the largest, by value then index
  double mean() const {
    double sum = 0.0;
    for (double v : sorted) sum += v;
    return sorted.empty() ? std::nan("") : sum / double(sorted.size());
  }
};

MetricStats metric_stats(const std::vector<SampleResult>& results, std::size_t column) {
  MetricStats s;
  std::vector<std::pair<std::uint64_t, double>> all;
  for (std::uint64_t k = 0; k < results.size(); ++k) {
    if (!results[k].ran || std::isnan(results[k].metrics[column])) continue;
    s.sorted.push_back(results[k].metrics[column]);
    all.push_back({k, results[k].metrics[column]});
  }
  std::sort(s.sorted.begin(), s.sorted.end());
  std::stable_sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  // The worst are worth listing only where the samples differ.
  if (!s.sorted.empty() && s.sorted.front() != s.sorted.back()) {
    s.worst.assign(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(std::min(all.size(), kWorstListed)));
  }
  return s;
}

constexpr std::pair<const char*, double> kQuantiles[] = {{"p5", 0.05}, {"p25", 0.25}, {"p50", 0.5}, {"p75", 0.75},
                                                         {"p95", 0.95}};

Rate overall(const std::vector<SampleResult>& results) {
  Rate r;
  for (const SampleResult& s : results) {
    if (s.ran) r.add(s.passed());
  }
  return r;
}

Rate expectation_rate(const std::vector<SampleResult>& results, std::size_t column) {
  Rate r;
  for (const SampleResult& s : results) {
    if (s.ran && s.expectations[column] >= 0) r.add(s.expectations[column] == 1);
  }
  return r;
}

struct Moments {
  double n = 0.0, sum = 0.0, sum2 = 0.0;
  void add(double x) { n += 1.0, sum += x, sum2 += x * x; }
  double mean() const { return sum / n; }
  double variance() const { return n > 1.0 ? (sum2 - sum * sum / n) / (n - 1.0) : 0.0; }
};

Json summary_json(const SweepSpec& spec, const std::vector<SampleResult>& results) {
  const Rate all = overall(results);
  Json j = {{"sweep", spec.name}, {"spec", spec.file.string()}, {"seed", spec.seed},
            {"samples", spec.sample_count()}, {"completed", all.n}, {"complete", all.n == spec.sample_count()}};
  Json bases = Json::array();
  for (const SweepBase& b : spec.bases) bases.push_back(b.label);
  j["scenarios"] = bases;
  Json vary = Json::array();
  const std::vector<double> separation = separation_scores(results, variable_numbers(spec, results));
  for (std::size_t j = 0; j < spec.vary.size(); ++j) {
    const Variable& v = spec.vary[j];
    vary.push_back({{"key", v.key_path}, {"distribution", name_of(v.distribution)}, {"mode", name_of(v.mode)},
                    {"separation", separation[j]}});
  }
  j["vary"] = vary;
  j["pass"] = rate_json(all);
  j["min_pass_rate"] = spec.min_pass_rate ? Json(*spec.min_pass_rate) : Json(nullptr);
  j["requirement_met"] = sweep_exit_code(spec, results) == code(ExitCode::ok);
  Json outcomes = Json::object();
  for (std::string_view name : EnumNames<Outcome>::names) outcomes[std::string(name)] = 0;
  for (const SampleResult& s : results) {
    if (s.ran) outcomes[std::string(name_of(s.outcome))] = outcomes[std::string(name_of(s.outcome))].get<int>() + 1;
  }
  j["outcomes"] = outcomes;
  Json group_list = Json::array();
  for (const Group& g : groups(spec, results)) {
    Json r = rate_json(g.rate);
    r["by"] = g.by;
    r["value"] = g.value;
    group_list.push_back(std::move(r));
  }
  j["groups"] = group_list;
  Json expectations = Json::array();
  for (std::size_t e = 0; e < spec.columns.expectations.size(); ++e) {
    const Rate rate = expectation_rate(results, e);
    Json r = rate_json(rate);
    r.update(failure_json(rate));
    r["label"] = spec.columns.expectations[e];
    expectations.push_back(std::move(r));
  }
  j["expectations"] = expectations;
  Json metrics = Json::object();
  for (std::size_t m = 0; m < spec.columns.metrics.size(); ++m) {
    const MetricStats s = metric_stats(results, m);
    Json stats = {{"count", s.sorted.size()}, {"mean", s.mean()},
                  {"min", s.sorted.empty() ? std::nan("") : s.sorted.front()}};
    for (const auto& [name, p] : kQuantiles) stats[name] = quantile(s.sorted, p);
    stats["max"] = s.sorted.empty() ? std::nan("") : s.sorted.back();
    Json worst = Json::array();
    for (const auto& [k, v] : s.worst) worst.push_back({{"sample", k}, {"value", v}});
    stats["worst"] = worst;
    metrics[spec.columns.metrics[m]] = stats;
  }
  j["metrics"] = metrics;
  return j;
}

std::string fixed(double v, int digits) {
  if (std::isnan(v)) return "-";
  std::ostringstream s;
  s << std::setprecision(digits) << v;
  return s.str();
}

std::string rate_text(const Rate& r) {
  const Interval i = r.interval();
  std::ostringstream s;
  s << r.passed << " / " << r.n << " | " << fixed(100.0 * r.rate(), 4) << " % | [" << fixed(100.0 * i.low, 4) << ", "
    << fixed(100.0 * i.high, 4) << "] %";
  return s.str();
}

void write_report_body(std::ostream& out, const SweepSpec& spec, const std::vector<SampleResult>& results) {
  const Rate all = overall(results);
  out << "# Sweep " << spec.name << "\n\n"
      << "Spec `" << spec.file.string() << "`, seed " << spec.seed << ": " << all.n << " of " << spec.sample_count()
      << " samples run" << (all.n == spec.sample_count() ? "" : " (interrupted)") << ".\n\n"
      << "Intervals are Wilson score intervals at 95 %. Replay sample K with `quadsim sweep " << spec.file.string()
      << " --sample K --write-scenario K.yaml` and `quadsim run K.yaml`.\n\n"
      << "| | passed | rate | 95 % interval |\n|---|---|---|---|\n"
      << "| all samples | " << rate_text(all) << " |\n";
  for (const Group& g : groups(spec, results)) out << "| " << g.by << " = " << g.value << " | " << rate_text(g.rate) << " |\n";
  if (spec.min_pass_rate) {
    out << "\nRequired: the interval's lower bound >= " << fixed(100.0 * *spec.min_pass_rate, 4) << " %: "
        << (sweep_exit_code(spec, results) == code(ExitCode::ok) ? "met" : "NOT met") << ".\n";
  }
  out << "\n## Expectations\n\nA failure rate is the probability that the expectation fails: for `no_collision`, "
         "the collision probability.\n\n"
      << "| expectation | passed | rate | 95 % interval | failure rate | 95 % interval |\n|---|---|---|---|---|---|\n";
  for (std::size_t e = 0; e < spec.columns.expectations.size(); ++e) {
    const Rate r = expectation_rate(results, e);
    const Interval i = r.interval();
    out << "| " << spec.columns.expectations[e] << " | " << rate_text(r) << " | " << fixed(100.0 * (1.0 - r.rate()), 4)
        << " % | [" << fixed(100.0 * (1.0 - i.high), 4) << ", " << fixed(100.0 * (1.0 - i.low), 4) << "] % |\n";
  }
  out << "\n## Metrics\n\n| metric | samples | mean | min | p5 | p50 | p95 | max | worst samples |\n"
      << "|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t m = 0; m < spec.columns.metrics.size(); ++m) {
    const MetricStats s = metric_stats(results, m);
    const auto at = [&](double p) { return fixed(quantile(s.sorted, p), 4); };
    out << "| " << spec.columns.metrics[m] << " | " << s.sorted.size() << " | " << fixed(s.mean(), 4) << " | "
        << at(0.0) << " | " << at(0.05) << " | " << at(0.5) << " | " << at(0.95) << " | " << at(1.0) << " |";
    for (const auto& [k, v] : s.worst) out << ' ' << k << " (" << fixed(v, 4) << ")";
    out << " |\n";
  }
}

// The text as a number of type T, if the whole of it is one.
template <class T>
std::optional<T> whole_number(const std::string& text) {
  T v{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return v;
}

// The cells of samples.csv read back: a number or empty (NaN); pass, fail or empty (-1).
double metric_value(const std::string& text) {
  if (text.empty()) return std::nan("");
  const std::optional<double> v = whole_number<double>(text);
  if (!v) throw std::invalid_argument("not a number: " + text);
  return *v;
}

signed char expectation_value(const std::string& text) {
  if (text.empty()) return -1;
  if (text == "pass" || text == "fail") return text == "pass" ? 1 : 0;
  throw std::invalid_argument("not pass, fail or empty: " + text);
}

}  // namespace

Interval wilson_interval(std::uint64_t passed, std::uint64_t n, double z) {
  if (n == 0) return {};
  const double nd = double(n), p = double(passed) / nd, z2 = z * z;
  const double centre = (p + z2 / (2.0 * nd)) / (1.0 + z2 / nd);
  const double half = z / (1.0 + z2 / nd) * std::sqrt(p * (1.0 - p) / nd + z2 / (4.0 * nd * nd));
  return {passed == 0 ? 0.0 : centre - half, passed == n ? 1.0 : centre + half};
}

double quantile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return std::nan("");
  const double h = p * double(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  if (sorted[lo] == sorted[hi]) return sorted[lo];  // also +inf, where the interpolation gives NaN
  return sorted[lo] + (h - double(lo)) * (sorted[hi] - sorted[lo]);
}

VariableNumbers variable_numbers(const SweepSpec& spec, const std::vector<SampleResult>& results) {
  VariableNumbers out(spec.vary.size(), std::vector<double>(results.size(), std::nan("")));
  for (std::uint64_t k = 0; k < results.size(); ++k) {
    if (!results[k].ran) continue;
    const SampleDraw d = draw_sample(spec, k);
    for (std::size_t j = 0; j < spec.vary.size(); ++j) {
      if (const std::optional<double> x = whole_number<double>(d.values[j])) out[j][k] = *x;
    }
  }
  return out;
}

std::vector<double> separation_scores(const std::vector<SampleResult>& results, const VariableNumbers& numbers) {
  std::vector<double> scores;
  for (const std::vector<double>& x : numbers) {
    Moments pass, fail;
    bool numeric = true;
    for (std::uint64_t k = 0; k < results.size(); ++k) {
      if (!results[k].ran) continue;
      numeric = numeric && !std::isnan(x[k]);
      (results[k].passed() ? pass : fail).add(x[k]);
    }
    const double pooled = std::sqrt(0.5 * (pass.variance() + fail.variance()));
    const bool defined = numeric && pass.n > 0.0 && fail.n > 0.0;
    scores.push_back(!defined ? std::nan("") : pooled > 0.0 ? std::abs(pass.mean() - fail.mean()) / pooled
                               : pass.mean() == fail.mean() ? 0.0 : std::numeric_limits<double>::infinity());
  }
  return scores;
}

void write_samples_csv(const SweepSpec& spec, const std::vector<SampleResult>& results,
                       const std::filesystem::path& file) {
  std::string header = "index,seed";
  if (spec.bases.size() > 1) header += ",scenario";
  for (const Variable& v : spec.vary) append_field(header, csv_field(v.key_path));
  header += ",outcome,passed";
  for (const std::string& m : spec.columns.metrics) append_field(header, csv_field(m));
  for (const std::string& e : spec.columns.expectations) append_field(header, csv_field(e));
  header += ",problem";
  CsvFile csv(file, header);
  for (std::uint64_t k = 0; k < results.size(); ++k) {
    if (results[k].ran) csv.append(sample_row(spec, k, results[k]) + '\n');
  }
  csv.finish();
}

std::string sample_row(const SweepSpec& spec, std::uint64_t k, const SampleResult& r) {
  const SampleDraw d = draw_sample(spec, k);
  std::string line = std::to_string(k);
  append_field(line, std::to_string(d.seed));
  if (spec.bases.size() > 1) append_field(line, csv_field(spec.bases[d.base].label));
  for (const std::string& v : d.values) append_field(line, csv_field(v));
  append_field(line, std::string(name_of(r.outcome)));
  append_field(line, r.passed() ? "1" : "0");
  for (double m : r.metrics) append_field(line, number_cell(m));
  for (signed char e : r.expectations) append_field(line, expectation_cell(e));
  append_field(line, csv_field(r.problem));
  return line;
}

std::pair<std::uint64_t, SampleResult> read_sample_row(const SweepSpec& spec, const std::vector<std::string>& f) {
  const std::size_t variables = spec.bases.size() > 1 ? 1 + spec.vary.size() : spec.vary.size();
  const std::size_t first_metric = 4 + variables;  // index, seed, the variables, outcome, passed
  const std::size_t first_expectation = first_metric + spec.columns.metrics.size();
  const std::size_t fields = first_expectation + spec.columns.expectations.size() + 1;
  if (f.size() != fields) {
    throw std::invalid_argument(std::to_string(f.size()) + " fields, not " + std::to_string(fields));
  }
  const std::optional<std::uint64_t> k = whole_number<std::uint64_t>(f[0]);
  if (!k) throw std::invalid_argument("not a sample index: " + f[0]);
  SampleResult r;
  r.ran = true;
  const std::optional<Outcome> outcome = parse_name<Outcome>(f[first_metric - 2]);
  if (!outcome) throw std::invalid_argument("unknown outcome " + f[first_metric - 2]);
  r.outcome = *outcome;
  for (std::size_t c = first_metric; c < first_expectation; ++c) r.metrics.push_back(metric_value(f[c]));
  for (std::size_t c = first_expectation; c + 1 < fields; ++c) r.expectations.push_back(expectation_value(f[c]));
  r.problem = f.back();
  return {*k, std::move(r)};
}

std::pair<std::uint64_t, SampleResult> read_sample_row(const SweepSpec& spec, std::string_view row) {
  std::vector<std::string> fields;
  for (csv::Field& f : csv::split_row(row)) fields.push_back(std::move(f.text));
  return read_sample_row(spec, fields);
}

void write_sweep_summary(const SweepSpec& spec, const std::vector<SampleResult>& results,
                         const std::filesystem::path& file) {
  write_json_file(summary_json(spec, results), file);
}

void write_sweep_report(const SweepSpec& spec, const std::vector<SampleResult>& results,
                        const std::filesystem::path& file) {
  std::ostringstream body;
  write_report_body(body, spec, results);
  write_text_file(file, body.str());
}

void write_sweep_junit(const SweepSpec& spec, const std::vector<SampleResult>& results,
                       const std::filesystem::path& file) {
  std::vector<detail::JUnitCase> cases;
  for (std::uint64_t k = 0; k < results.size(); ++k) {
    const SampleResult& r = results[k];
    if (!r.ran) continue;
    const SampleDraw d = draw_sample(spec, k);
    detail::JUnitCase c{"quadsim.sweep." + spec.name, spec.name + "[" + std::to_string(k) + "]",
                        spec.bases[d.base].label, std::nullopt, {}, std::nullopt};
    if (r.outcome == Outcome::failed_expectations) c.failure.emplace("failed expectations", r.problem);
    if (r.outcome == Outcome::diverged) c.error.emplace("DIVERGED", r.problem);
    if (r.outcome == Outcome::controller_lost) c.error.emplace("CONTROLLER LOST", r.problem);
    cases.push_back(std::move(c));
  }
  detail::write_junit_file(file, "quadsim sweep " + spec.name, cases);
}

bool shard_complete(const std::vector<SampleResult>& results, const Shard& shard) {
  for (std::uint64_t k = 0; k < results.size(); ++k) {
    if (shard.owns(k) && !results[k].ran) return false;
  }
  return true;
}

int sweep_exit_code(const SweepSpec& spec, const std::vector<SampleResult>& results, const Shard& shard,
                    int stop_signal) {
  if (!shard_complete(results, shard)) return code(stopped_by(stop_signal));
  if (shard.count == 1 && spec.min_pass_rate && overall(results).interval().low < *spec.min_pass_rate) {
    return code(ExitCode::failed);
  }
  return code(ExitCode::ok);
}

}  // namespace quadsim
