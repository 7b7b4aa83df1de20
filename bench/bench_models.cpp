// Newton-Euler RK4 steps per second (Release, one core). Target: >= 3 million steps/s.
// Run: ./build/bench/bench_models
#include <benchmark/benchmark.h>

#include "quadsim/models/airframe.hpp"
#include "quadsim/models/newton_euler.hpp"

namespace {

void NewtonEulerRk4Step(benchmark::State& state) {
  const quadsim::AirframeParams params = quadsim::luukkonen2011();
  const Eigen::Vector3d g_W(0.0, 0.0, -9.81);
  const double hover = quadsim::hover_rotor_speed_rad_s(params, 9.81);
  // Slightly unequal, ramping rotors so that every term of the force model is exercised.
  const quadsim::RotorState rotors{hover * quadsim::RotorVector(1.01, 0.99, 1.005, 0.995),
                                   quadsim::RotorVector(5.0, -5.0, 2.0, -2.0)};
  quadsim::RigidBodyState s;
  s.p_W.z() = 5.0;
  s.w_B = Eigen::Vector3d(0.1, -0.2, 0.3);
  for (auto _ : state) {
    s = quadsim::newton_euler::step(params, g_W, s, rotors, 1e-3, quadsim::AirOverStep{});
    benchmark::DoNotOptimize(s);
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(NewtonEulerRk4Step);

}  // namespace

BENCHMARK_MAIN();
