#pragma once
// What the Google Benchmark programs share: a row sink that discards (so that a
// recorder's own cost is measured, not a file's), and a reporter that keeps each
// benchmark's CPU time for the summary printed after the table.

#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <vector>

#include "quadsim/engine/recorder.hpp"

namespace quadsim::bench {

class NullSink final : public RowSink {
 public:
  void on_row(int, const LogRow& row) override { benchmark::DoNotOptimize(row); }
};

// CPU time per iteration [ns] of each benchmark (the median with --benchmark_repetitions).
// CPU time, because the machine is shared: wall time counts waiting. Wall time too, for a
// benchmark whose cost is waiting (a round trip to another thread or process).
class SummaryReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.run_type == Run::RT_Aggregate && run.aggregate_name != "median") continue;
      ns_per_iteration_[run.run_name.function_name] = run.GetAdjustedCPUTime();
      wall_ns_per_iteration_[run.run_name.function_name] = run.GetAdjustedRealTime();
    }
    ConsoleReporter::ReportRuns(runs);
  }
  // 0 for a benchmark that did not run (filtered out).
  double ns(const std::string& name) const { return find(ns_per_iteration_, name); }
  double wall_ns(const std::string& name) const { return find(wall_ns_per_iteration_, name); }

 private:
  static double find(const std::map<std::string, double>& m, const std::string& name) {
    const auto it = m.find(name);
    return it == m.end() ? 0.0 : it->second;
  }
  std::map<std::string, double> ns_per_iteration_, wall_ns_per_iteration_;
};

// Initializes Google Benchmark and runs every benchmark into `reporter`; false, having run
// nothing, if the command line has an option it does not know (it names it on stderr).
inline bool run_benchmarks(int& argc, char** argv, SummaryReporter& reporter) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return false;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  return true;
}

}  // namespace quadsim::bench
