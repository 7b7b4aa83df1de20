// The environment loop of bench/bench_python.py in C++ alone: HoverEnv's scenario
// (assets/scenarios/envs/hover.yaml), 1 kHz physics, 10 ticks per step (100 Hz control),
// rotor speeds at hover as the action, reset when an episode ends; prints steps per second.
// Usage: bench_env [--steps N]

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>

#include "quadsim/scenario/learn/env.hpp"
#include "quadsim/world/assets.hpp"

int main(int argc, char** argv) {
  using namespace quadsim;
  CLI::App app{"bench_env: environment steps per second of the C++ loop bench_python.py compares with"};
  long steps = 200000;
  app.add_option("--steps", steps, "Environment steps to time")->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  EnvOptions options;
  options.start_dispersion_m = 0.3;
  options.arena_m = 3.0;
  Env env(load_scenario(asset_path("scenarios/envs/hover.yaml")), options);
  const Action hover{620.6, 620.6, 620.6, 620.6};
  Observation observation = env.reset(0);
  const auto start = std::chrono::steady_clock::now();
  for (long k = 0; k < steps; ++k) {
    const StepResult r = env.step(hover, observation);
    if (r.terminated || r.truncated) observation = env.reset();
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%.1f\n", double(steps) / wall_s);
  return 0;
}
