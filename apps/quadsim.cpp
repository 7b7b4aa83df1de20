// quadsim: the command line. `run` flies one scenario and writes its telemetry and
// summary; `check` runs scenario files and folders as a test suite.
//
// Exit codes: 0 ok, 1 failed expectations, 2 bad input, 3 diverged, 130 interrupted.

#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <iostream>
#include <optional>
#include <set>
#include <thread>

#include "apps/compare.hpp"
#include "apps/flight_plots.hpp"
#include "apps/flight_video.hpp"
#include "apps/paper.hpp"
#include "apps/progress.hpp"
#include "apps/run_scenario.hpp"
#include "apps/suite.hpp"
#include "engine/scenario.hpp"

namespace quadsim {

namespace {

namespace fs = std::filesystem;

constexpr int kBadInput = 2;

// Set by SIGINT; the engine polls it and stops at the end of the tick. A second SIGINT
// gets the default action (terminate) in case something does not poll.
std::atomic<bool> g_stop_requested{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the SIGINT handler stores into it");

extern "C" void on_sigint(int) {
  g_stop_requested.store(true);
  std::signal(SIGINT, SIG_DFL);
}

struct RunArgs {
  fs::path scenario;
  std::optional<fs::path> out_dir;
  std::optional<std::string> backend, controller;
  std::optional<std::uint64_t> seed;
  bool quiet = false;
  bool video = false;
  bool no_plots = false;
  fs::path camera = asset_path("cameras/chase_720p.yaml");
};

struct CompareArgs {
  fs::path scenario;
  std::optional<fs::path> out_dir;
  bool no_plots = false;
};

struct PaperArgs {
  fs::path out_dir = "quadsim-out";
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool video = false;
  bool no_plots = false;
};

struct CheckArgs {
  std::vector<fs::path> paths;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::optional<fs::path> junit, out_dir;
  bool quiet = false;
};

// Command-line choices replace the file's; a different controller kind uses its default config.
void apply_overrides(const RunArgs& args, Scenario& s) {
  if (args.backend) s.sim.backend = *args.backend == "bullet" ? Backend::bullet : Backend::analytical;
  if (args.seed) s.sim.seed = *args.seed;
  if (args.controller) {
    const ControllerKind kind = *args.controller == "pd" ? ControllerKind::pd : ControllerKind::fuzzy;
    if (kind != s.controller.kind) s.controller.config_file.clear();
    s.controller.kind = kind;
  }
}

void print_report(const RunReport& r, const fs::path& out_dir, const RunArgs& args) {
  std::cout << r.name << ": " << to_string(r.outcome) << " (" << r.sim_time_s << " s simulated in " << r.wall_time_s
            << " s, " << r.real_time_factor << "x real time)\n";
  for (const ExpectationResult& e : r.expectations) {
    std::cout << "  " << (e.passed ? "PASS  " : "FAIL  ") << e.label << ": " << e.detail << '\n';
  }
  std::cout << "outputs in " << out_dir.string() << ": telemetry.csv, summary.json"
            << (args.no_plots ? "" : ", tracking.png, rotors.png") << (args.video ? ", flight.mp4" : "") << "\n";
}

int run_command(const RunArgs& args) {
  Scenario s = load_scenario(args.scenario);
  apply_overrides(args, s);
  const fs::path out_dir = args.out_dir.value_or(fs::path("quadsim-out") / s.name);
  std::optional<FlightVideo> film;
  RunRequest request{out_dir, &g_stop_requested, {}, {}, args.no_plots ? 0 : 1};
  if (args.video) {
    FlightVideoOptions video;
    video.camera_preset = args.camera;
    video.scenario_name = s.name;
    video.controller_name = to_string(s.controller.kind);
    fs::create_directories(out_dir);
    film.emplace(make_model(s.sim), out_dir / "flight.mp4", video);
    request.on_tick = [&](const SimData& data) { film->observe(data); };
  }
  ProgressBar bar(s.name, s.duration_s, !args.quiet);
  request.on_progress = [&](double t_s) { bar.update(t_s); };
  const RunReport r = run_scenario(s, request);
  bar.finish();
  if (film) film->close();  // also for a diverged or interrupted run: the video so far plays
  if (!args.no_plots) plot_flight(r.name, r.log, out_dir);
  if (r.outcome == Outcome::diverged || r.outcome == Outcome::interrupted) {
    std::cerr << r.name << ": " << to_string(r.outcome) << " at t = " << r.status.t_s << " s: " << r.status.detail
              << "; telemetry up to then is in " << out_dir.string() << '\n';
  }
  if (!args.quiet) print_report(r, out_dir, args);
  return exit_code(r.outcome);
}

// Loads every file first: one bad file stops the suite before anything runs.
std::optional<std::vector<Scenario>> load_suite(const std::vector<fs::path>& files, bool unique_names) {
  std::vector<Scenario> scenarios;
  bool ok = true;
  std::set<std::string> names;
  for (const fs::path& file : files) {
    try {
      scenarios.push_back(load_scenario(file));
      if (unique_names && !names.insert(scenarios.back().name).second) {
        std::cerr << file.string() << ": another scenario is also named '" << scenarios.back().name
                  << "'; with --out, names must be unique\n";
        ok = false;
      }
    } catch (const ScenarioError& e) {
      std::cerr << e.what() << '\n';
      ok = false;
    }
  }
  if (!ok) return std::nullopt;
  return scenarios;
}

int check_command(const CheckArgs& args) {
  const std::vector<fs::path> files = collect_scenario_files(args.paths);
  if (files.empty()) {
    std::cerr << "no scenario files (*.yaml, *.yml) found\n";
    return kBadInput;
  }
  const auto scenarios = load_suite(files, args.out_dir.has_value());
  if (!scenarios) return kBadInput;
  if (args.junit) write_junit(*args.junit, {});  // fails now, not after the runs, if unwritable
  const std::vector<SuiteEntry> entries = run_suite(*scenarios, {args.jobs, args.out_dir, &g_stop_requested});
  if (!args.quiet) print_suite_table(std::cout, entries);
  for (const SuiteEntry& e : entries) {
    if (!e.report) std::cerr << e.file.string() << ": " << e.error << '\n';
  }
  if (args.junit) write_junit(*args.junit, entries);
  return suite_exit_code(entries);
}

void add_run(CLI::App& app, RunArgs& args) {
  CLI::App* run = app.add_subcommand("run", "Fly one scenario; write telemetry.csv and summary.json");
  run->add_option("scenario", args.scenario, "Scenario file (YAML, see docs/scenarios.md)")
      ->required()
      ->type_name("FILE");
  run->add_option("-o,--out", args.out_dir, "Output directory (created if missing) [default: quadsim-out/NAME]")
      ->type_name("DIR");
  run->add_option("--backend", args.backend, "Physics backend, replacing the file's")
      ->check(CLI::IsMember({"bullet", "analytical"}));
  run->add_option("--controller", args.controller, "Controller, replacing the file's (with its default config)")
      ->check(CLI::IsMember({"pd", "fuzzy"}));
  run->add_option("--seed", args.seed, "Sensor-noise seed, replacing the file's")->type_name("N");
  run->add_flag("-q,--quiet", args.quiet, "No progress bar and no report; errors still go to stderr");
  run->add_flag("--no-plots", args.no_plots, "Skip DIR/tracking.png and DIR/rotors.png (gnuplot)");
  run->add_flag("--video", args.video, "Also render DIR/flight.mp4 (H.264, 30 fps of sim time)");
  run->add_option("--camera", args.camera, "Camera preset for --video (assets/cameras/*.yaml)")->type_name("FILE");
  run->footer(
      "Exit codes: 0 ok, 1 failed expectations, 2 bad input, 3 diverged, 130 interrupted (Ctrl-C; the telemetry "
      "written so far is complete).");
}

void add_check(CLI::App& app, CheckArgs& args) {
  CLI::App* check = app.add_subcommand("check", "Run scenario files and folders as a test suite, in parallel");
  check->add_option("paths", args.paths, "Scenario files, or folders searched recursively for *.yaml and *.yml")
      ->required()
      ->type_name("PATH");
  check->add_option("-j,--jobs", args.jobs, "Scenarios run at once [default: the number of cores]")
      ->check(CLI::Range(1, 256))
      ->type_name("N");
  check->add_option("--junit", args.junit, "Write a JUnit XML report to this file")->type_name("FILE");
  check->add_option("-o,--out", args.out_dir, "Write each scenario's telemetry.csv and summary.json to DIR/NAME")
      ->type_name("DIR");
  check->add_flag("-q,--quiet", args.quiet, "No table; errors still go to stderr");
  check->footer(
      "Prints one line per scenario, sorted by path. Results do not depend on -j.\n"
      "Exit codes: 0 all passed, 1 any failed or diverged, 2 any bad input (nothing runs), 130 interrupted.");
}

int compare_subcommand(const CompareArgs& args) {
  const Scenario s = load_scenario(args.scenario);
  return compare_command(s, args.out_dir.value_or(fs::path("quadsim-out") / (s.name + "-compare")), !args.no_plots,
                         std::cout);
}

void add_compare(CLI::App& app, CompareArgs& args) {
  CLI::App* compare = app.add_subcommand("compare", "Fly one scenario on Bullet and on the analytical model; compare");
  compare->add_option("scenario", args.scenario, "Scenario file (YAML, see docs/scenarios.md)")
      ->required()
      ->type_name("FILE");
  compare->add_option("-o,--out", args.out_dir, "Output directory [default: quadsim-out/NAME-compare]")
      ->type_name("DIR");
  compare->add_flag("--no-plots", args.no_plots, "Skip DIR/deviation.png (gnuplot)");
  compare->footer(
      "Runs the scenario on both backends at its physics rate and at twice it, prints the maximum and RMS "
      "deviation of position, velocity, attitude and body rates and the ratio for dt/2 (first order: 2), and "
      "writes DIR/deviation.csv, DIR/compare.json and DIR/deviation.png. Start in the air: the analytical "
      "backend has no ground.\n"
      "Exit codes: 0 ok, 2 bad input, 3 a backend diverged.");
}

int paper_command(const PaperArgs& args) {
  PaperOptions options;
  options.out_dir = args.out_dir;
  options.jobs = args.jobs;
  options.video = args.video;
  options.plots = !args.no_plots;
  options.stop_flag = &g_stop_requested;
  return run_paper_study(options, std::cout);
}

void add_paper(CLI::App& app, PaperArgs& args) {
  CLI::App* paper =
      app.add_subcommand("paper", "The paper's simulation study: S1-S6, PD against fuzzy, report and plots");
  paper->add_option("-o,--out", args.out_dir, "Output directory [default: quadsim-out]")->type_name("DIR");
  paper->add_option("-j,--jobs", args.jobs, "Runs at once [default: the number of cores]")
      ->check(CLI::Range(1, 256))
      ->type_name("N");
  paper->add_flag("--video", args.video, "Also render DIR/s2_x_pd.mp4, a 720p video of S2 with PD");
  paper->add_flag("--no-plots", args.no_plots, "Skip the PNG figures (gnuplot)");
  paper->footer(
      "Writes DIR/report.md, DIR/report.json, DIR/plots/*.png (Figs. 7-12 and rotor speeds) and every run's "
      "telemetry and summary under DIR/runs/.\n"
      "Exit codes: 0 every specification holds, 1 one does not, 2 bad input, 130 interrupted.");
}

}  // namespace

int run_cli(int argc, char** argv) {
  CLI::App app{"quadsim: quadcopter flight simulation with Bullet and the analytical model"};
  app.require_subcommand(1);
  app.footer("Run 'quadsim SUBCOMMAND --help' for a subcommand's options. Scenario format: docs/scenarios.md.");
  RunArgs run_args;
  CheckArgs check_args;
  PaperArgs paper_args;
  CompareArgs compare_args;
  add_run(app, run_args);
  add_check(app, check_args);
  add_compare(app, compare_args);
  add_paper(app, paper_args);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kBadInput;
  }
  std::signal(SIGINT, on_sigint);
  try {
    if (app.got_subcommand("run")) return run_command(run_args);
    if (app.got_subcommand("paper")) return paper_command(paper_args);
    if (app.got_subcommand("compare")) return compare_subcommand(compare_args);
    return check_command(check_args);
  } catch (const std::exception& e) {
    // ScenarioError, OutputError, or a config the overrides made invalid: all bad input.
    std::cerr << e.what() << '\n';
    return kBadInput;
  }
}

}  // namespace quadsim

int main(int argc, char** argv) { return quadsim::run_cli(argc, argv); }
