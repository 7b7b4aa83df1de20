// Swarm throughput, one run printing every figure (Release build): the cost per
// vehicle-tick of 1, 10 and 100 vehicles hovering in a grid 2 m apart, each the full tick
// of bench_engine's (b) (the PD every tick on noisy sensors, a 100 Hz recorder), flying
// the scenario files assets/scenarios/bench/swarm_grid_{1,10,100}.yaml; and 10 and 100
// again with the downwash off, for its share.
// Target: at 100 vehicles, the cost per vehicle-tick is at most 1.3x the one-vehicle tick.

#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>
#include <vector>

#include "bench_support.hpp"
#include "quadsim/engine/input.hpp"
#include "quadsim/engine/recorder.hpp"
#include "quadsim/scenario/config/scenario.hpp"

namespace {

using namespace quadsim;

void BM_Swarm(benchmark::State& state, int vehicles, bool downwash) {
  const std::vector<Override> off{{"world.downwash.enabled", "false", "bench_swarm"}};
  const Scenario scenario = load_scenario(
      asset_path("scenarios/bench/swarm_grid_" + std::to_string(vehicles) + ".yaml"), {downwash ? std::vector<Override>{} : off});
  const SimModel& model = *scenario.model;
  SimData data(model);
  std::vector<InputSource> inputs = make_inputs(scenario);
  bench::NullSink sink;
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

}  // namespace

int main(int argc, char** argv) {
  bench::SummaryReporter reporter;
  if (!bench::run_benchmarks(argc, argv, reporter)) return 2;
  const auto per_vehicle = [&](const std::string& name, int vehicles) { return reporter.ns(name) / vehicles; };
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
