#include "apps/sweep_outputs.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>

#include "apps/output_space.hpp"
#include "apps/plot.hpp"
#include "quadsim/scenario/config/kinds.hpp"
#include "quadsim/world/output_file.hpp"

namespace quadsim {

namespace {

// The finite values of one metric, over the samples that ran.
std::vector<double> finite_values(const std::vector<SampleResult>& results, std::size_t column) {
  std::vector<double> out;
  for (const SampleResult& r : results) {
    if (r.ran && std::isfinite(r.metrics[column])) out.push_back(r.metrics[column]);
  }
  return out;
}

// The histogram's outline: sqrt(n) bins (10 to 50) over [min, max], drawn as steps.
PlotSeries histogram(const std::vector<double>& values) {
  const auto [lo_it, hi_it] = std::minmax_element(values.begin(), values.end());
  const double lo = *lo_it, span = std::max(*hi_it - lo, 1e-12 * std::max(1.0, std::abs(lo)));
  const auto bins = std::clamp<std::size_t>(static_cast<std::size_t>(std::sqrt(double(values.size()))), 10, 50);
  std::vector<double> counts(bins, 0.0);
  for (double v : values) counts[std::min(bins - 1, static_cast<std::size_t>((v - lo) / span * double(bins)))] += 1.0;
  PlotSeries s{"samples", {}, {}};
  for (std::size_t b = 0; b < bins; ++b) {
    const double left = lo + span * double(b) / double(bins), right = lo + span * double(b + 1) / double(bins);
    s.x.insert(s.x.end(), {left, left, right});
    s.y.insert(s.y.end(), {b == 0 ? 0.0 : counts[b - 1], counts[b], counts[b]});
  }
  s.x.push_back(s.x.back());
  s.y.push_back(0.0);
  return s;
}

// A file name from a metric name: "z.rms_error" -> "z_rms_error".
std::string file_stem(std::string name) {
  std::replace_if(name.begin(), name.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); }, '_');
  return name;
}

// A metric column's axis label with its unit: "z.rms_error [m]", "z.rise_time_s [s]",
// "contacts [count]" (the column is "NAME.signal.metric" with several vehicles).
std::string metric_axis_label(const std::string& column) {
  if (column == "contacts") return column + " [count]";
  const std::size_t dot = column.rfind('.');
  const std::size_t signal_start = column.rfind('.', dot - 1) == std::string::npos ? 0 : column.rfind('.', dot - 1) + 1;
  const std::optional<TrackedSignal> signal = parse_name<TrackedSignal>(column.substr(signal_start, dot - signal_start));
  const std::optional<MetricKind> metric = parse_name<MetricKind>(column.substr(dot + 1));
  if (!signal || !metric) return column;
  return column + " [" + std::string(unit_of(*metric, *signal)) + "]";
}

// The two best-separating numeric variables (one, if only one varies a number).
std::vector<std::size_t> separating_pair(const SweepSpec& spec, const std::vector<SampleResult>& results,
                                         const VariableNumbers& numbers) {
  const std::vector<double> scores = separation_scores(results, numbers);
  std::vector<std::size_t> numeric;
  for (std::size_t j = 0; j < spec.vary.size(); ++j) {
    bool all = spec.vary[j].numeric();
    for (std::uint64_t k = 0; k < results.size(); ++k) all = all && (!results[k].ran || !std::isnan(numbers[j][k]));
    if (all) numeric.push_back(j);
  }
  const auto score = [&](std::size_t j) { return std::isnan(scores[j]) ? -1.0 : scores[j]; };
  std::stable_sort(numeric.begin(), numeric.end(), [&](std::size_t a, std::size_t b) { return score(a) > score(b); });
  return {numeric.begin(), numeric.begin() + static_cast<std::ptrdiff_t>(std::min<std::size_t>(numeric.size(), 2))};
}

void plot_pass_fail(const SweepSpec& spec, const std::vector<SampleResult>& results, const std::filesystem::path& dir) {
  const VariableNumbers numbers = variable_numbers(spec, results);
  const std::vector<std::size_t> pair = separating_pair(spec, results, numbers);
  if (pair.empty()) return;
  const std::vector<double>& x = numbers[pair[0]];
  const std::vector<double>& y = numbers[pair.size() > 1 ? pair[1] : pair[0]];
  PlotSeries pass{"pass", {}, {}, SeriesStyle::points}, fail{"fail", {}, {}, SeriesStyle::points};
  for (std::uint64_t k = 0; k < results.size(); ++k) {
    if (!results[k].ran) continue;
    PlotSeries& s = results[k].passed() ? pass : fail;
    s.x.push_back(x[k]);
    s.y.push_back(pair.size() > 1 ? y[k] : double(k));
  }
  Figure f;
  f.title = spec.name + ": pass and fail";
  f.x_label = spec.vary[pair[0]].key_path;
  f.panels.push_back({pair.size() > 1 ? spec.vary[pair[1]].key_path : "sample", {pass, fail}, 0.0});
  f.panel_height_px = 700;
  render_figure(f, dir / "pass_fail.png");
}

}  // namespace

void plot_sweep(const SweepSpec& spec, const std::vector<SampleResult>& results, const std::filesystem::path& dir) {
  create_output_directory(dir);
  for (std::size_t m = 0; m < spec.columns.metrics.size(); ++m) {
    const std::vector<double> values = finite_values(results, m);
    if (values.empty()) continue;
    Figure f;
    f.title = spec.name + ": " + spec.columns.metrics[m] + " (" + std::to_string(values.size()) + " samples)";
    f.x_label = metric_axis_label(spec.columns.metrics[m]);
    f.panels.push_back({"samples per bin", {histogram(values)}, 0.0});
    render_figure(f, dir / ("hist_" + file_stem(spec.columns.metrics[m]) + ".png"));
  }
  plot_pass_fail(spec, results, dir);
}

void SweepRunArgs::add_to(CLI::App& command) {
  command.add_option("spec", spec, "Sweep spec (YAML, see docs/sweeps.md)")->required()->type_name("SPEC");
  command.add_option("-o,--out", out_dir, "Output directory [default: quadsim-out/NAME]")->type_name("DIR");
  command.add_option("--samples", samples, "Samples per scenario and grid point, replacing the spec's")
      ->check(CLI::Range(std::uint64_t{1}, kMaxSweepSamples))
      ->type_name("N");
  command.add_flag("--telemetry", telemetry, "Also write each sample's telemetry.csv and summary.json to DIR/samples/K");
  command.add_flag("--no-plots", no_plots, "Skip DIR/plots/*.png (gnuplot)");
  command.add_flag("-q,--quiet", quiet, "No progress bar and no summary; errors still go to stderr");
  add_allow_large_output(command, allow_large_output);
}

std::filesystem::path SweepRunArgs::out_dir_for(const SweepSpec& s) const {
  return out_dir.value_or(std::filesystem::path("quadsim-out") / s.name);
}

void write_sweep_outputs(const SweepSpec& spec, const std::vector<SampleResult>& results, const std::filesystem::path& out_dir,
                         bool plots) {
  create_output_directory(out_dir);
  write_samples_csv(spec, results, out_dir / "samples.csv");
  write_sweep_summary(spec, results, out_dir / "summary.json");
  write_sweep_report(spec, results, out_dir / "report.md");
  write_sweep_junit(spec, results, out_dir / "junit.xml");
  if (plots) plot_sweep(spec, results, out_dir / "plots");
}

void print_sweep(std::ostream& out, const SweepSpec& spec, const std::vector<SampleResult>& results, double wall_s,
                 const std::filesystem::path& out_dir, bool plots) {
  std::uint64_t ran = 0, passed = 0;
  for (const SampleResult& r : results) ran += r.ran ? 1 : 0, passed += r.passed() ? 1 : 0;
  const Interval i = wilson_interval(passed, ran);
  out << spec.name << ": " << passed << " of " << ran << " samples passed (" << 100.0 * double(passed) / double(std::max<std::uint64_t>(ran, 1))
      << " %, 95 % interval [" << 100.0 * i.low << ", " << 100.0 * i.high << "] %)";
  if (!std::isnan(wall_s)) out << " in " << wall_s << " s, " << double(ran) / wall_s << " samples/s";
  out << "\n"
      << "outputs in " << out_dir.string() << ": samples.csv, summary.json, report.md, junit.xml"
      << (plots ? ", plots/" : "") << "\n";
}

}  // namespace quadsim
