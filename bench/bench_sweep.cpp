// Sweep throughput, one run printing every figure (docs/sweeps.md), each the whole
// command a user runs (validation, every sample, every output but the plots):
//   1. 1000 samples of a 10 s hover (assets/sweeps/bench/hover.yaml): wall time and
//      samples per second with -j 1, -j 2 and `mpirun -n 2 quadsim-mpi`, and the ratios
//      -j 2 / -j 1 and mpirun -n 2 / -j 1;
//   2. 1000 samples of S1 with PD, 15 s each (assets/sweeps/bench/s1_pd.yaml), with -j 2:
//      the aggregate real-time factor, without and with per-sample telemetry; and the
//      PD half of assets/sweeps/s1_robustness.yaml (sensor noise on), whose samples with
//      slow motors crash and rest on the ground, in contact, for the rest of the flight;
//   3. in this process, per sample of the hover sweep: the setup (a copy of the base's
//      spec with the sample's values set, compiled) beside the flight, and beside the text
//      path (the base's YAML parsed again with the values as text overrides, compiled), in
//      alternating rounds.
// Usage: bench_sweep [--quadsim PATH] [--mpi PATH] [--samples N] [--work DIR]
// (--samples replaces the specs' 1000, for a quick look; the figures are per sample.)

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include "quadsim/scenario/run/run.hpp"
#include "quadsim/scenario/batch/sweep.hpp"
#include "quadsim/world/assets.hpp"

namespace quadsim {
namespace {

namespace fs = std::filesystem;

struct Options {
  fs::path quadsim, mpi, work = fs::temp_directory_path() / "quadsim_bench_sweep";
  std::optional<unsigned> samples;
};

// The wall time of a command [s]; exits if it fails.
double timed(const std::string& command) {
  const auto start = std::chrono::steady_clock::now();
  const int rc = std::system((command + " > /dev/null").c_str());
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (rc != 0) {
    std::fprintf(stderr, "bench_sweep: '%s' failed (%d)\n", command.c_str(), rc);
    std::exit(1);
  }
  return wall_s;
}

std::string sweep(const Options& o, const std::string& spec, const std::string& how, const std::string& out) {
  std::string c = o.quadsim.string() + " sweep " + asset_path("sweeps/" + spec).string() + " --no-plots -q -o " +
                  (o.work / out).string() + " " + how;
  if (o.samples) c += " --samples " + std::to_string(*o.samples);
  return c;
}

std::string mpi_sweep(const Options& o, const std::string& spec, int ranks, const std::string& out) {
  std::string c = "mpirun --allow-run-as-root --oversubscribe -n " + std::to_string(ranks) + " " + o.mpi.string() +
                  " sweep " + asset_path("sweeps/" + spec).string() + " --no-plots -q -o " + (o.work / out).string();
  if (o.samples) c += " --samples " + std::to_string(*o.samples);
  return c;
}

void hover(const Options& o, double n) {
  const double j1 = timed(sweep(o, "bench/hover.yaml", "-j 1", "hover_j1"));
  const double j2 = timed(sweep(o, "bench/hover.yaml", "-j 2", "hover_j2"));
  std::printf("1. %.0f samples of a 10 s hover\n", n);
  std::printf("   -j 1              %7.2f s  %7.1f samples/s\n", j1, n / j1);
  std::printf("   -j 2              %7.2f s  %7.1f samples/s   -j 2 / -j 1 = %.2f (target >= 1.8)\n", j2, n / j2,
              j1 / j2);
  if (o.mpi.empty() || !fs::exists(o.mpi)) {
    std::printf("   mpirun -n 2       not built (no Open MPI)\n");
    return;
  }
  const double m2 = timed(mpi_sweep(o, "bench/hover.yaml", 2, "hover_mpi2"));
  std::printf("   mpirun -n 2       %7.2f s  %7.1f samples/s   mpirun -n 2 / -j 1 = %.2f (target >= 1.7)\n", m2, n / m2,
              j1 / m2);
}

void s1(const Options& o, double n) {
  const double flight_s = 15.0 * n;
  const double off = timed(sweep(o, "bench/s1_pd.yaml", "-j 2", "s1_pd"));
  const double on = timed(sweep(o, "bench/s1_pd.yaml", "-j 2 --telemetry", "s1_pd_telemetry"));
  // s1_robustness.yaml's bases are S1 with PD and with fuzzy: --samples n gives n of each.
  Options each = o;
  each.samples = static_cast<unsigned>(n);
  const double noisy = timed(sweep(each, "s1_robustness.yaml", "-j 2", "s1_noise"));
  std::printf("2. %.0f samples of S1 with PD (15 s each), -j 2\n", n);
  std::printf("   no telemetry      %7.2f s  %7.0fx real time (target >= 1000x: %.0f samples in 15 s)\n", off,
              flight_s / off, n);
  std::printf("   --telemetry       %7.2f s  %7.0fx real time   telemetry / none = %.2f\n", on, flight_s / on,
              on / off);
  std::printf("   s1_robustness.yaml, %.0f PD + %.0f fuzzy samples, noise on: %7.2f s  %7.0fx real time\n", n, n, noisy,
              2.0 * flight_s / noisy);
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Sample k as the text path made it: the base's YAML parsed again with the drawn values
// and the seed as overrides.
Scenario text_sample(const SweepSpec& spec, const SweepBase& base, const SampleDraw& d) {
  LoadOptions options;
  for (std::size_t j = 0; j < spec.vary.size(); ++j) options.overrides.push_back({spec.vary[j].key_path, d.values[j], "bench"});
  options.overrides.push_back({"seed", std::to_string(d.seed), "bench"});
  return parse_scenario(base.text, base.scenario.file, options);
}

void setup(double n) {
  const SweepSpec spec = load_sweep(asset_path("sweeps/bench/hover.yaml"), {.validate_samples = false});
  const auto count = static_cast<std::uint64_t>(n);
  double typed_s = 1e300, text_s = 1e300, flight_s = 1e300;
  for (int round = 0; round < 5; ++round) {
    auto start = std::chrono::steady_clock::now();
    for (std::uint64_t k = 0; k < count; ++k) sample_scenario(spec, draw_sample(spec, k));
    typed_s = std::min(typed_s, seconds_since(start) / n);
    start = std::chrono::steady_clock::now();
    for (std::uint64_t k = 0; k < count; ++k) text_sample(spec, spec.bases[0], draw_sample(spec, k));
    text_s = std::min(text_s, seconds_since(start) / n);
    const Scenario one = sample_scenario(spec, draw_sample(spec, static_cast<std::uint64_t>(round)));
    start = std::chrono::steady_clock::now();
    run_scenario(one, {});
    flight_s = std::min(flight_s, seconds_since(start));
  }
  std::printf("3. a hover sample's setup, best of 5 rounds of %.0f samples, in this process\n", n);
  std::printf("   typed (spec copy + set + compile) %7.1f us   %.2f %% of the 10 s flight's %.2f ms (target < 2 %%)\n",
              1e6 * typed_s, 100.0 * typed_s / flight_s, 1e3 * flight_s);
  std::printf("   text  (YAML parsed + compile)     %7.1f us   %.2f %% of the flight   text / typed = %.2f\n",
              1e6 * text_s, 100.0 * text_s / flight_s, text_s / typed_s);
}

}  // namespace
}  // namespace quadsim

int main(int argc, char** argv) {
  using namespace quadsim;
  CLI::App app{"bench_sweep: sweep throughput and scaling with threads and MPI ranks"};
  Options o;
  const fs::path here = fs::absolute(argv[0]).parent_path();
  o.quadsim = here / ".." / "apps" / "quadsim";
  o.mpi = here / ".." / "apps" / "quadsim-mpi";
  app.add_option("--quadsim", o.quadsim, "The quadsim program [default: ../apps/quadsim beside this one]");
  app.add_option("--mpi", o.mpi, "The quadsim-mpi program [default: ../apps/quadsim-mpi beside this one]");
  app.add_option("--samples", o.samples, "Samples per sweep, replacing the specs' 1000")->check(CLI::PositiveNumber);
  app.add_option("--work", o.work, "Scratch folder for the outputs [default: the temporary directory]");
  CLI11_PARSE(app, argc, argv);
  const double n = o.samples ? double(*o.samples) : 1000.0;
  hover(o, n);
  s1(o, n);
  setup(std::min(n, 200.0));
  fs::remove_all(o.work);
  return 0;
}
