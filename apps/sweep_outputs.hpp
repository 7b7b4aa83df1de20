#pragma once
// What `quadsim sweep`, `quadsim merge` and `quadsim-mpi sweep` write and print: the
// scenario layer's outputs (scenario/batch/sweep.hpp) and the plots (gnuplot, apps/plot.hpp): a
// histogram per metric, and pass and fail over the two varied numbers that best separate
// them.

#include <CLI/CLI.hpp>
#include <filesystem>
#include <optional>
#include <ostream>
#include <vector>

#include "quadsim/scenario/batch/sweep.hpp"

namespace quadsim {

// The options `quadsim sweep` and `quadsim-mpi sweep` share.
struct SweepRunArgs {
  std::filesystem::path spec;
  std::optional<std::filesystem::path> out_dir;
  std::optional<std::uint64_t> samples;  // replaces the spec's
  bool telemetry = false;
  bool no_plots = false;
  bool quiet = false;
  bool allow_large_output = false;  // with --telemetry: run even if it may not fit the disk

  void add_to(CLI::App& command);
  std::filesystem::path out_dir_for(const SweepSpec& spec) const;  // -o, else quadsim-out/NAME
};

// dir/hist_<metric>.png for each metric some sample has a finite value of, and
// dir/pass_fail.png if a varied key takes numbers. Throws PlotError.
void plot_sweep(const SweepSpec& spec, const std::vector<SampleResult>& results, const std::filesystem::path& dir);

// Everything an unsharded sweep (or a merge of its shards) writes into out_dir:
// samples.csv, summary.json, report.md, junit.xml and, with `plots`, plots/.
void write_sweep_outputs(const SweepSpec& spec, const std::vector<SampleResult>& results,
                         const std::filesystem::path& out_dir, bool plots);

// Two lines: the pass count and rate with its interval (and, unless NaN, the wall time
// and samples per second), then where the outputs are.
void print_sweep(std::ostream& out, const SweepSpec& spec, const std::vector<SampleResult>& results, double wall_s,
                 const std::filesystem::path& out_dir, bool plots);

}  // namespace quadsim
