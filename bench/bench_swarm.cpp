// Swarm throughput, one run printing every figure (Release build): the cost per
// vehicle-tick of 1, 10 and 100 vehicles hovering in a grid 2 m apart, each the full tick
// of bench_engine's (b) (the PD every tick on noisy sensors, a 100 Hz recorder), flying
// the scenario files assets/scenarios/bench/swarm_grid_{1,10,100}.yaml; and 10 and 100
// again with the downwash off, for its share.
// Target: at 100 vehicles, the cost per vehicle-tick is at most 1.3x the one-vehicle tick.

#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "quadsim/engine/input.hpp"
#include "quadsim/engine/recorder.hpp"
#include "quadsim/scenario/scenario.hpp"

namespace {

using namespace quadsim;

class NullSink final : public RowSink {
 public:
  void on_row(int, const LogRow& row) override { benchmark::DoNotOptimize(row); }
};

void BM_Swarm(benchmark::State& state, int vehicles, bool downwash) {
  const std::vector<Override> off{{"world.downwash.enabled", "false", "bench_swarm"}};
  const Scenario scenario = load_scenario(
      asset_path("scenarios/bench/swarm_grid_" + std::to_string(vehicles) + ".yaml"), {downwash ? std::vector<Override>{} : off});
  const SimModel& model = *scenario.model;
  SimData data(model);
  std::vector<InputSource> inputs = make_inputs(scenario);
  NullSink sink;
  Recorder recorder(scenario.telemetry_decimation, {&sink});
  attach(model, data, recorder);
  for (auto _ : state) step(model, data, inputs);
  benchmark::DoNotOptimize(data.state);
  if (data.status.reason != StopReason::none) state.SkipWithError(data.status.detail.c_str());
  state.counters["vehicle-ticks/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * vehicles, benchmark::Counter::kIsRate);
}

BENCHMARK_CAPTURE(BM_Swarm, v1, 1, true)->Name("swarm_1")->MinTime(1.0);
BENCHMARK_CAPTURE(BM_Swarm, v10, 10, true)->Name("swarm_10")->MinTime(1.0);
BENCHMARK_CAPTURE(BM_Swarm, v10_still, 10, false)->Name("swarm_10_no_downwash")->MinTime(1.0);
BENCHMARK_CAPTURE(BM_Swarm, v100, 100, true)->Name("swarm_100")->MinTime(1.0);
BENCHMARK_CAPTURE(BM_Swarm, v100_still, 100, false)->Name("swarm_100_no_downwash")->MinTime(1.0);

// Keeps each benchmark's CPU time per tick (the median with --benchmark_repetitions).
class SummaryReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.run_type == Run::RT_Aggregate && run.aggregate_name != "median") continue;
      ns_per_tick[run.run_name.function_name] = run.GetAdjustedCPUTime();
    }
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, double> ns_per_tick;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  SummaryReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const auto per_vehicle = [&](const std::string& name, int vehicles) {
    const auto it = reporter.ns_per_tick.find(name);
    return it == reporter.ns_per_tick.end() ? 0.0 : it->second / vehicles;
  };
  const double one = per_vehicle("swarm_1", 1), ten = per_vehicle("swarm_10", 10),
               ten_still = per_vehicle("swarm_10_no_downwash", 10), hundred = per_vehicle("swarm_100", 100),
               hundred_still = per_vehicle("swarm_100_no_downwash", 100);
  std::printf("\nCPU time per vehicle-tick:\n");
  for (const auto& [label, ns] : {std::pair{"1 vehicle", one}, {"10 vehicles", ten}, {"100 vehicles", hundred}}) {
    if (ns > 0.0) std::printf("%-14s %8.1f ns  (%.3fx the one-vehicle tick)\n", label, ns, one > 0.0 ? ns / one : 0.0);
  }
  if (hundred > 0.0 && one > 0.0) std::printf("100 / 1 = %.3f  (target <= 1.3)\n", hundred / one);
  const auto share = [](double with, double without) { return with > 0.0 ? (with - without) / with : 0.0; };
  if (ten_still > 0.0) std::printf("downwash share at 10 vehicles:  %5.1f %%\n", 100.0 * share(ten, ten_still));
  if (hundred_still > 0.0) std::printf("downwash share at 100 vehicles: %5.1f %%\n", 100.0 * share(hundred, hundred_still));
  benchmark::Shutdown();
  return 0;
}
