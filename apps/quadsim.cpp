// quadsim: the command line. `run` flies one scenario and writes its telemetry and
// summary; `check` runs scenario files and folders as a test suite; `sweep` runs a
// Monte Carlo sweep; `compare` sets the Bullet backend against the analytical model;
// `paper` is the paper's study. Everything
// but the console lives in the libraries below apps/.
//
// Exit codes: scenario/run/exit_codes.hpp, one table for every command.

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "apps/compare.hpp"
#include "apps/fit.hpp"
#include "apps/flight_plots.hpp"
#include "apps/gallery.hpp"
#include "apps/output_space.hpp"
#include "apps/paper.hpp"
#include "apps/progress.hpp"
#include "apps/stop_signals.hpp"
#include "apps/shard_source.hpp"
#include "apps/suite_outputs.hpp"
#include "apps/sweep_outputs.hpp"
#include "quadsim/scenario/config/config_files.hpp"
#include "quadsim/scenario/config/controller_registry.hpp"
#include "quadsim/scenario/video/camera_preset.hpp"
#include "quadsim/scenario/config/key_tables.hpp"
#include "quadsim/scenario/run/input_export.hpp"
#include "quadsim/scenario/config/kinds.hpp"
#include "quadsim/scenario/run/run.hpp"
#include "quadsim/scenario/batch/suite.hpp"
#include "quadsim/scenario/batch/sweep.hpp"
#include "quadsim/scenario/video/video_recorder.hpp"

namespace quadsim {

namespace {

namespace fs = std::filesystem;

// Options that replace values of a scenario: validated like the file's own values, and an
// error in one names the option.
struct ScenarioOptions {
  std::optional<std::string> backend, controller;
  std::optional<std::uint64_t> seed;
  std::vector<std::string> sets;  // KEY=VALUE

  LoadOptions load_options() const {
    LoadOptions o;
    if (backend) o.overrides.push_back({"backend", *backend, "command line --backend " + *backend});
    if (seed) o.overrides.push_back({"seed", std::to_string(*seed), "command line --seed " + std::to_string(*seed)});
    if (controller) {
      o.overrides.push_back({"controller", "{type: " + *controller + "}", "command line --controller " + *controller});
    }
    for (const std::string& set : sets) {
      const std::size_t eq = set.find('=');
      o.overrides.push_back(
          {set.substr(0, eq), eq == std::string::npos ? "" : set.substr(eq + 1), "command line --set " + set});
    }
    return o;
  }

  void add_to(CLI::App& app) {
    app.add_option("--backend", backend, "Physics backend, replacing the file's")
        ->check(CLI::IsMember(
            std::vector<std::string>(EnumNames<Backend>::names.begin(), EnumNames<Backend>::names.end())));
    const std::span<const std::string_view> types = default_controllers()->names();
    app.add_option("--controller", controller, "Controller type, replacing the file's (with its default parameters)")
        ->check(CLI::IsMember(std::vector<std::string>(types.begin(), types.end())));
    app.add_option("--seed", seed, "Sensor-noise seed, replacing the file's")->type_name("N");
    app.add_option("--set", sets,
                   "Replace one value: KEY is a key path (airframe.mass_kg, initial.p_W_m[2]), VALUE YAML")
        ->type_name("KEY=VALUE");
  }
};

struct RunArgs {
  fs::path scenario;
  std::optional<fs::path> out_dir;
  ScenarioOptions options;
  bool quiet = false;
  bool video = false;
  bool no_plots = false;
  std::optional<fs::path> camera;
  std::optional<std::string> follow;  // the vehicle the video's camera follows
  std::optional<fs::path> export_inputs;  // the rotor speeds reached, as open-loop tables
  bool allow_large_output = false;        // run even if the outputs may not fit the disk
};

struct CompareArgs {
  fs::path scenario;
  std::optional<fs::path> out_dir;
  ScenarioOptions options;
  bool no_plots = false;
  std::optional<fs::path> against;          // a trajectory computed elsewhere
  std::vector<std::string> columns;         // NAME=FILE_NAME renamings of its columns
  std::optional<double> tolerance_m;        // on the position's maximum deviation
};

// --columns x=pos_x,y=pos_y: a telemetry column name to the trajectory file's.
std::map<std::string, std::string> column_map(const std::vector<std::string>& pairs) {
  std::map<std::string, std::string> out;
  for (const std::string& pair : pairs) {
    const std::size_t eq = pair.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == pair.size()) {
      throw std::invalid_argument("--columns " + pair + ": expected NAME=COLUMN, e.g. x=pos_x");
    }
    out[pair.substr(0, eq)] = pair.substr(eq + 1);
  }
  return out;
}

struct FitArgs {
  fs::path log;
  std::string airframe;
  std::vector<std::string> fit;
  std::vector<std::string> columns;  // NAME=LOG_NAME renamings of its columns
  std::optional<fs::path> out_dir;
  identification::FitSettings settings;
  double held_out_fraction = 0.3;
  bool no_plots = false;
};

struct PaperArgs {
  fs::path out_dir = "quadsim-out";
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool video = false;
  bool no_plots = false;
};

struct SweepArgs {
  SweepRunArgs run;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::optional<std::uint64_t> sample;
  std::optional<fs::path> write_scenario;
  std::optional<std::string> shard;  // I/N
};

struct MergeArgs {
  std::vector<fs::path> dirs;
  std::optional<fs::path> out_dir;
  bool no_plots = false;
  bool quiet = false;
};

struct CheckArgs {
  std::vector<fs::path> paths;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::optional<fs::path> junit, out_dir;
  ScenarioOptions options;
  bool quiet = false;
  bool allow_large_output = false;
  std::optional<std::string> shard;  // I/N
};

void print_report(const RunReport& r, const std::optional<fs::path>& out_dir, const RunArgs& args) {
  std::cout << r.name << ": " << name_of(r.outcome) << " (" << r.sim_time_s << " s simulated in " << r.wall_time_s
            << " s, " << r.real_time_factor << "x real time)\n";
  if (judged_end(r.status.reason) && r.status.reason != StopReason::duration) {
    std::cout << "  stopped at t = " << r.status.t_s << " s: " << r.status.detail << '\n';
  }
  for (const ExpectationResult& e : r.expectations) {
    std::cout << "  " << (e.passed ? "PASS  " : "FAIL  ") << e.label << ": " << e.detail << '\n';
  }
  if (!out_dir) return;
  std::cout << "outputs in " << out_dir->string() << ":";
  for (const VehicleReport& v : r.vehicles) {
    std::cout << ' ' << v.telemetry_file << ',' << (v.estimate_file.empty() ? "" : " " + v.estimate_file + ",")
              << (v.power_file.empty() ? "" : " " + v.power_file + ",")
              << (args.no_plots || v.power_file.empty() ? "" : " power" + v.file_suffix + ".png,")
              << (args.no_plots ? "" : " tracking" + v.file_suffix + ".png, rotors" + v.file_suffix + ".png,")
              << (args.no_plots || v.estimate_file.empty() ? "" : " estimate" + v.file_suffix + ".png,");
  }
  std::cout << " summary.json" << (args.video ? ", flight.mp4" : "") << "\n";
}

// The index of the vehicle named `name`; else an error listing the vehicles.
int vehicle_named(const Scenario& s, const std::string& name) {
  const std::vector<VehicleConfig>& vehicles = s.model->config.vehicles;
  std::string names;
  for (std::size_t v = 0; v < vehicles.size(); ++v) {
    if (vehicles[v].name == name) return static_cast<int>(v);
    names += (v == 0 ? "" : ", ") + vehicles[v].name;
  }
  throw std::invalid_argument("--follow: " + s.file.string() + " has no vehicle named '" + name + "' (it has " +
                              names + ")");
}

// The video's options, read (the camera preset, the followed vehicle) whether or not
// --video asks for it, so that a bad --camera or --follow is an error either way.
VideoOptions video_options(const RunArgs& args, const Scenario& s) {
  VideoOptions video;
  video.camera = load_camera_preset(args.camera.value_or(asset_path("cameras/chase_720p.yaml")));
  video.follow = args.follow ? vehicle_named(s, *args.follow) : 0;
  const auto followed = static_cast<std::size_t>(video.follow);
  video.scenario_name = s.model->vehicle_count() == 1 ? s.name : s.name + " / " + s.model->config.vehicles[followed].name;
  video.controller_name = s.pilots[followed].controller_display;
  video.end_s = s.duration_s;
  return video;
}

// Where `run` writes: -o DIR, else quadsim-out/NAME; nowhere when --export-inputs is all
// that was asked for.
std::optional<fs::path> run_out_dir(const RunArgs& args, const Scenario& s) {
  if (args.out_dir) return args.out_dir;
  if (args.export_inputs && !args.video) return std::nullopt;
  return fs::path("quadsim-out") / s.name;
}

int run_command(const RunArgs& args) {
  const Scenario s = load_scenario(args.scenario, args.options.load_options());
  const std::optional<fs::path> out_dir = run_out_dir(args, s);
  VideoOptions video = video_options(args, s);
  std::vector<PlannedOutput> planned;
  if (out_dir) planned = planned_outputs(s, *out_dir);
  if (args.video) planned.push_back(planned_video(*out_dir / "flight.mp4", video));
  if (args.export_inputs) {
    for (PlannedOutput& table : planned_input_tables(s, *args.export_inputs)) planned.push_back(std::move(table));
  }
  require_space(planned, args.allow_large_output);
  std::unique_ptr<VideoRecorder> film;
  if (args.video) {
    create_output_directory(*out_dir);
    film = std::make_unique<VideoRecorder>(*s.model, *out_dir / "flight.mp4", std::move(video));
  }
  std::unique_ptr<InputExporter> inputs;
  if (args.export_inputs) inputs = std::make_unique<InputExporter>(s, *args.export_inputs);
  RunRequest request{out_dir, &stop_flag(), {}, {}, {}, out_dir && !args.no_plots};
  if (film) request.observers.push_back(film.get());
  if (inputs) request.observers.push_back(inputs.get());
  ProgressBar bar(s.name, s.duration_s, !args.quiet);
  request.on_progress = [&](double t_s) { bar.update(t_s); };
  const RunReport r = run_scenario(s, request);
  bar.finish();
  if (film) film->close();  // also for a diverged or interrupted run: the video so far plays
  if (inputs) inputs->finish();  // likewise: the rotor speeds up to then
  for (std::size_t i = 0; request.trace && i < r.vehicles.size(); ++i) {
    const VehicleReport& v = r.vehicles[i];
    const std::string title = r.vehicles.size() == 1 ? r.name : r.name + " / " + v.name;
    plot_flight(title, v.trace, flight_events(r, static_cast<int>(i)), *out_dir, v.file_suffix);
    if (!v.power_file.empty()) {
      plot_power(title + ": battery and ESCs", v.trace, flight_events(r, static_cast<int>(i)),
                 *out_dir / ("power" + v.file_suffix + ".png"));
    }
  }
  if (ended_early(r.outcome)) {
    std::cerr << r.name << ": " << name_of(r.outcome) << " at t = " << r.status.t_s << " s: " << r.status.detail
              << (out_dir ? "; telemetry up to then is in " + out_dir->string() : std::string()) << '\n';
  }
  if (!args.quiet) print_report(r, out_dir, args);
  if (inputs && !args.quiet) {
    std::cout << "inputs:";
    for (const fs::path& f : inputs->files()) std::cout << ' ' << f.string();
    std::cout << '\n';
  }
  return exit_code(r.outcome, r.stop_signal);
}

// The JUnit suite's name: "quadsim check", and the shard's title when sharded.
std::string suite_name(const Shard& shard) { return shard.count == 1 ? "quadsim check" : "quadsim check " + shard.title(); }

int check_command(const CheckArgs& args) {
  const std::vector<fs::path> all = collect_scenario_files(args.paths);
  if (all.empty()) {
    std::cerr << "no scenario files (*.yaml, *.yml) found\n";
    return code(ExitCode::bad_input);
  }
  const Shard shard = choose_shard(args.shard);
  const std::vector<fs::path> files = shard_files(all, shard);
  if (shard.count > 1 && !args.quiet) {
    std::cout << shard.title() << ": " << files.size() << " of the " << all.size() << " scenarios\n";
  }
  if (files.empty()) return code(ExitCode::ok);
  const LoadedSuite suite = load_suite(files, args.options.load_options(), args.out_dir.has_value());
  if (args.junit) write_junit(*args.junit, {});  // fails now, not after the runs, if unwritable
  std::vector<PlannedOutput> planned;
  for (const Scenario& s : args.out_dir ? suite.scenarios : std::vector<Scenario>()) {
    for (PlannedOutput& o : planned_outputs(s, *args.out_dir / s.name)) planned.push_back(std::move(o));
  }
  require_space(planned, args.allow_large_output);
  const std::vector<SuiteEntry> entries =
      suite.entries(run_suite(suite.scenarios, {args.jobs, args.out_dir, &stop_flag(), false, {}}));
  if (!args.quiet) print_suite_table(std::cout, entries, shard);
  for (const SuiteEntry& e : entries) {
    if (!e.report) std::cerr << e.error << '\n';
  }
  if (args.junit) write_junit(*args.junit, entries, suite_name(shard));
  return suite_exit_code(entries);
}

// --sample K --write-scenario FILE: sample K as a scenario file that `quadsim run` replays.
int write_sample_scenario(const SweepSpec& spec, std::uint64_t k, const fs::path& file) {
  if (k >= spec.sample_count()) {
    throw std::invalid_argument("--sample " + std::to_string(k) + ": " + spec.file.string() + " has " +
                                std::to_string(spec.sample_count()) + " samples, 0 to " +
                                std::to_string(spec.sample_count() - 1));
  }
  write_text_file(file, "# Sample " + std::to_string(k) + " of the sweep " + spec.file.string() + "\n" +
                            sample_scenario_yaml(spec, k));
  std::cout << "sample " << k << " written to " << file.string() << '\n';
  return code(ExitCode::ok);
}

int sweep_command(const SweepArgs& args) {
  const Shard shard = choose_shard(args.shard);
  const SweepRunArgs& run = args.run;
  const SweepSpec spec = load_sweep(run.spec, {args.jobs, run.samples, true});
  if (args.write_scenario) return write_sample_scenario(spec, *args.sample, *args.write_scenario);
  const fs::path out_dir = run.out_dir_for(spec);
  const double mine = double(shard.owned_of(spec.sample_count()));
  if (shard.count > 1 && !run.quiet) {
    std::cout << spec.name << ": " << shard.title() << ": " << mine << " of the " << spec.sample_count() << " samples\n";
  }
  if (run.telemetry) require_space(planned_sample_outputs(spec, shard, out_dir / "samples"), run.allow_large_output);
  create_output_directory(out_dir);
  SweepRunOptions options;
  options.jobs = args.jobs;
  options.stop_flag = &stop_flag();
  options.shard = shard;
  if (run.telemetry) options.telemetry_dir = out_dir / "samples";
  ProgressBar bar(spec.name, mine, !run.quiet, "samples");
  options.on_progress = [&](std::uint64_t done, std::uint64_t) { bar.update(double(done)); };
  const auto start = std::chrono::steady_clock::now();
  const std::vector<SampleResult> results = run_sweep(spec, options);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  bar.finish();
  const int result = sweep_exit_code(spec, results, shard, stop_flag().load());
  if (shard.count > 1) {
    write_samples_csv(spec, results, out_dir / "samples.csv");
    write_shard_manifest(spec, shard, results, out_dir / "shard.json");
    if (!run.quiet) {
      std::cout << spec.name << ": " << shard.title() << ", " << mine << " samples in " << wall_s
                << " s; outputs in " << out_dir.string() << " (samples.csv, shard.json): combine the shards with "
                << "'quadsim merge DIR...'\n";
    }
  } else {
    write_sweep_outputs(spec, results, out_dir, !run.no_plots);
    if (!run.quiet) print_sweep(std::cout, spec, results, wall_s, out_dir, !run.no_plots);
  }
  if (!shard_complete(results, shard)) std::cerr << spec.name << ": interrupted; the outputs hold the samples run so far\n";
  return result;
}

int merge_command(const MergeArgs& args) {
  const MergedSweep m = merge_shards(args.dirs);
  const fs::path out_dir = args.out_dir.value_or(fs::path("quadsim-out") / m.spec.name);
  write_sweep_outputs(m.spec, m.results, out_dir, !args.no_plots);
  if (!args.quiet) print_sweep(std::cout, m.spec, m.results, std::nan(""), out_dir, !args.no_plots);
  return sweep_exit_code(m.spec, m.results);
}

void add_run(CLI::App& app, RunArgs& args) {
  CLI::App* run = app.add_subcommand("run", "Fly one scenario; write telemetry.csv and summary.json");
  run->add_option("scenario", args.scenario, "Scenario file (YAML, see docs/scenarios.md)")
      ->required()
      ->type_name("FILE");
  run->add_option("-o,--out", args.out_dir, "Output directory (created if missing) [default: quadsim-out/NAME]")
      ->type_name("DIR");
  args.options.add_to(*run);
  run->add_flag("-q,--quiet", args.quiet, "No progress bar and no report; errors still go to stderr");
  run->add_flag("--no-plots", args.no_plots, "Skip DIR/tracking.png, DIR/rotors.png and DIR/estimate.png (gnuplot)");
  run->add_flag("--video", args.video, "Also render DIR/flight.mp4 (H.264, 30 fps of sim time)");
  run->add_option("--follow", args.follow, "The vehicle the --video camera follows [default: the first]")
      ->type_name("NAME");
  run->add_option("--camera", args.camera, "Camera preset for --video [default: assets/cameras/chase_720p.yaml]")
      ->type_name("FILE");
  run->add_option("--export-inputs", args.export_inputs,
                  "Write the rotor speeds reached at every tick as an open-loop table: FILE.csv (t,w1..w4), or "
                  "FILE.yaml, a scenario that replays them (docs/compare.md); alone, only these are written")
      ->type_name("FILE");
  add_allow_large_output(*run, args.allow_large_output);
  run->footer(exit_codes_help({ExitCode::ok, ExitCode::failed, ExitCode::bad_input, ExitCode::diverged,
                               ExitCode::controller_lost, ExitCode::interrupted},
                              "failed expectations"));
}

void add_jobs_option(CLI::App& app, int& jobs, const std::string& what) {
  app.add_option("-j,--jobs", jobs, what + " [default: the number of cores]")->check(CLI::Range(1, 256))->type_name("N");
}

void add_shard_option(CLI::App& app, std::optional<std::string>& shard) {
  app.add_option("--shard", shard,
                 "Run shard I of N (0 <= I < N) [default: from SLURM_ARRAY_TASK_ID/_COUNT, or JOB_COMPLETION_INDEX "
                 "and QUADSIM_SHARD_COUNT]")
      ->type_name("I/N");
}

void add_check(CLI::App& app, CheckArgs& args) {
  CLI::App* check = app.add_subcommand("check", "Run scenario files and folders as a test suite, in parallel");
  check->add_option("paths", args.paths, "Scenario files, or folders searched recursively for *.yaml and *.yml")
      ->required()
      ->type_name("PATH");
  add_jobs_option(*check, args.jobs, "Scenarios run at once");
  check->add_option("--junit", args.junit, "Write a JUnit XML report to this file")->type_name("FILE");
  check->add_option("-o,--out", args.out_dir, "Write each scenario's telemetry.csv and summary.json to DIR/NAME")
      ->type_name("DIR");
  args.options.add_to(*check);
  add_shard_option(*check, args.shard);
  check->add_flag("-q,--quiet", args.quiet, "No table; errors still go to stderr");
  add_allow_large_output(*check, args.allow_large_output);
  check->footer(
      "Prints one line per scenario, sorted by path; a file that does not load is an ERROR line (and a JUnit "
      "error) and the others still run. Results do not depend on -j. With --shard I/N (or a Slurm array or "
      "Kubernetes Indexed Job's variables), runs the k-th file if k mod N = I, and says so first.\n" +
      exit_codes_help({ExitCode::ok, ExitCode::failed, ExitCode::bad_input, ExitCode::interrupted},
                      "any failed or diverged"));
}

void add_sweep(CLI::App& app, SweepArgs& args) {
  CLI::App* sweep = app.add_subcommand("sweep", "Monte Carlo sweep: a scenario's values varied, every sample run and judged");
  args.run.add_to(*sweep);
  add_jobs_option(*sweep, args.jobs, "Samples run at once");
  CLI::Option* sample = sweep->add_option("--sample", args.sample, "With --write-scenario: the sample")->type_name("K");
  sweep->add_option("--write-scenario", args.write_scenario,
                    "Write sample K as a scenario file that 'quadsim run' flies exactly as the sweep did; run nothing")
      ->needs(sample)
      ->type_name("FILE");
  sample->needs("--write-scenario");
  add_shard_option(*sweep, args.shard);
  sweep->footer(
      "Validates every sample first, then writes DIR/samples.csv, DIR/summary.json, DIR/report.md, DIR/junit.xml and "
      "DIR/plots/. The outputs do not depend on -j.\n"
      "With --shard I/N (or a Slurm array or Kubernetes Indexed Job's variables), runs samples k with k mod N = I "
      "and writes DIR/samples.csv and DIR/shard.json, for 'quadsim merge'.\n" +
      exit_codes_help({ExitCode::ok, ExitCode::failed, ExitCode::bad_input, ExitCode::interrupted},
                      "the pass rate's 95 % lower bound is below min_pass_rate"));
}

void add_merge(CLI::App& app, MergeArgs& args) {
  CLI::App* merge = app.add_subcommand("merge", "Combine the shards of a sweep into the outputs of an unsharded run");
  merge->add_option("dirs", args.dirs, "The shards' output directories, every shard once")
      ->required()
      ->type_name("DIR");
  merge->add_option("-o,--out", args.out_dir, "Output directory [default: quadsim-out/NAME]")->type_name("DIR");
  merge->add_flag("--no-plots", args.no_plots, "Skip DIR/plots/*.png (gnuplot)");
  merge->add_flag("-q,--quiet", args.quiet, "No summary; errors still go to stderr");
  merge->footer(
      "Writes the bytes 'quadsim sweep' writes unsharded. Refuses shards of different specs or builds, a shard "
      "missing, twice or incomplete.\n" +
      exit_codes_help({ExitCode::ok, ExitCode::failed, ExitCode::bad_input},
                      "the pass rate's 95 % lower bound is below min_pass_rate"));
}

int compare_subcommand(const CompareArgs& args) {
  const Scenario s = load_scenario(args.scenario, args.options.load_options());
  const fs::path out_dir = args.out_dir.value_or(fs::path("quadsim-out") / (s.name + "-compare"));
  if (!args.against) return compare_command(s, out_dir, !args.no_plots, std::cout);
  const Trajectory trajectory = Trajectory::load(*args.against, column_map(args.columns));
  return compare_against_command(s, trajectory, out_dir, !args.no_plots, args.tolerance_m, std::cout);
}

void add_compare(CLI::App& app, CompareArgs& args) {
  CLI::App* compare = app.add_subcommand("compare", "Fly one scenario on Bullet and on the analytical model; compare");
  compare->add_option("scenario", args.scenario, "Scenario file (YAML, see docs/scenarios.md)")
      ->required()
      ->type_name("FILE");
  compare->add_option("-o,--out", args.out_dir, "Output directory [default: quadsim-out/NAME-compare]")
      ->type_name("DIR");
  args.options.add_to(*compare);
  compare->add_flag("--no-plots", args.no_plots, "Skip DIR/deviation.png (gnuplot)");
  compare->add_option("--against", args.against,
                      "Compare the scenario, on its own backend, with this trajectory instead (CSV, telemetry.csv's "
                      "column names; docs/compare.md)")
      ->type_name("TRAJ.csv");
  compare->add_option("--columns", args.columns, "With --against: the file's names for telemetry columns")
      ->delimiter(',')
      ->type_name("NAME=COLUMN,...");
  compare->add_option("--tolerance", args.tolerance_m,
                      "With --against: exit 1 if the maximum position deviation exceeds this [m]")
      ->check(CLI::PositiveNumber)
      ->type_name("M");
  compare->footer(
      "Runs the scenario on both backends at its physics rate and at twice it, prints the maximum and RMS "
      "deviation of position, velocity, attitude and body rates and the ratio for dt/2 (first order: 2), and "
      "writes DIR/deviation.csv, DIR/compare.json and DIR/deviation.png. Start in the air: the analytical "
      "backend has no ground.\n"
      "With --against TRAJ.csv, the scenario flies on its own backend and is compared with the trajectory, "
      "interpolated onto its logged ticks (linear, slerp for the attitude), at dt and dt/2.\n" +
      exit_codes_help({ExitCode::ok, ExitCode::failed, ExitCode::bad_input, ExitCode::diverged},
                      "the --tolerance is exceeded"));
}

int fit_subcommand(const FitArgs& args) {
  FitRequest request;
  request.log = args.log;
  request.columns = column_map(args.columns);
  request.base_name = args.airframe;
  request.base = base_airframe(args.airframe);
  request.settings = args.settings;
  for (const std::string& name : args.fit) request.settings.fit.push_back(enum_named<identification::FitParameter>(name));
  request.held_out_fraction = args.held_out_fraction;
  request.settings.stopped = [] { return stop_flag().load() != 0; };
  const fs::path out_dir = args.out_dir.value_or(fs::path("quadsim-out") / (args.log.stem().string() + "-fit"));
  try {
    return fit_command(request, out_dir, !args.no_plots, std::cout);
  } catch (const identification::FitError& e) {
    std::cerr << args.log.string() << ": " << e.what() << '\n';
    return code(ExitCode::bad_input);
  } catch (const identification::FitStopped&) {
    std::cerr << "quadsim fit: stopped by signal " << stop_flag().load() << " before the fit was made; nothing written\n";
    return code(stopped_by(stop_flag().load()));
  }
}

void add_fit(CLI::App& app, FitArgs& args) {
  CLI::App* fit = app.add_subcommand("fit", "Fit an airframe's parameters to a flight log; the held-out prediction error");
  fit->add_option("log", args.log, "Flight log (CSV, telemetry.csv's column names; docs/fit.md)")
      ->required()
      ->type_name("LOG.csv");
  fit->add_option("--airframe", args.airframe, "The base: an airframe preset, or a scenario file of one vehicle")
      ->required()
      ->type_name("BASE");
  const auto& names = EnumNames<identification::FitParameter>::names;
  fit->add_option("--fit", args.fit, "What to estimate")
      ->required()
      ->delimiter(',')
      ->check(CLI::IsMember(std::vector<std::string>(names.begin(), names.end())))
      ->type_name("k_thrust,k_torque,inertia,drag,rotor_drag,motor_time_constant");
  fit->add_option("--columns", args.columns, "The log's names for telemetry columns")
      ->delimiter(',')
      ->type_name("NAME=COLUMN,...");
  fit->add_option("-o,--out", args.out_dir, "Output directory [default: quadsim-out/LOG-fit]")->type_name("DIR");
  fit->add_option("--window", args.settings.window_s, "The equation error's window [s]")->capture_default_str()
      ->check(CLI::PositiveNumber)
      ->type_name("S");
  fit->add_option("--refine-window", args.settings.refine_window_s,
                  "The refinement's simulation-error window; 0: no refinement [s]")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber)
      ->type_name("S");
  fit->add_option("--held-out", args.held_out_fraction, "The log's last part, never fitted on")->capture_default_str()
      ->check(CLI::Range(0.05, 0.95))
      ->type_name("FRACTION");
  fit->add_option("--gravity", args.settings.gravity_m_s2, "g [m/s^2]")->capture_default_str()
      ->check(CLI::PositiveNumber)
      ->type_name("M_S2");
  fit->add_flag("--no-plots", args.no_plots, "Skip DIR/fit.png (gnuplot)");
  fit->footer(
      "Fits on the log's first part, with standard errors: Gauss-Newton on the Newton-Euler equation error over "
      "windows (then on the simulation error with --refine-window), the motor lag by instrumental variables. A log "
      "of throttles and battery voltage (u1..u4, battery_V) flies through the base's electric motor. Prints the "
      "base's and the fit's prediction error on the held-out part over 0.5, 1 and 2 s windows; writes "
      "DIR/airframe.yaml (the fitted airframe, a scenario's airframe: block), DIR/fit.json, DIR/prediction.csv and "
      "DIR/fit.png. A signal stops it before anything is written.\n" +
      exit_codes_help({ExitCode::ok, ExitCode::bad_input, ExitCode::interrupted}, ""));
}

int paper_command(const PaperArgs& args) {
  PaperOptions options;
  options.out_dir = args.out_dir;
  options.jobs = args.jobs;
  options.video = args.video;
  options.plots = !args.no_plots;
  options.stop_flag = &stop_flag();
  return run_paper_study(options, std::cout);
}

void add_paper(CLI::App& app, PaperArgs& args) {
  CLI::App* paper =
      app.add_subcommand("paper", "The paper's simulation study: S1-S6, PD against fuzzy, report and plots");
  paper->add_option("-o,--out", args.out_dir, "Output directory [default: quadsim-out]")->type_name("DIR");
  add_jobs_option(*paper, args.jobs, "Runs at once");
  paper->add_flag("--video", args.video, "Also render DIR/s2_x_pd.mp4, a 720p video of S2 with PD");
  paper->add_flag("--no-plots", args.no_plots, "Skip the PNG figures (gnuplot)");
  paper->footer(
      "Writes DIR/report.md, DIR/report.json, DIR/plots/*.png (Figs. 7-12 and rotor speeds) and every run's "
      "telemetry and summary under DIR/runs/.\n" +
      exit_codes_help({ExitCode::ok, ExitCode::failed, ExitCode::bad_input, ExitCode::interrupted},
                      "a specification does not hold"));
}

struct GalleryArgs {
  fs::path dir = "docs";
};

void add_gallery(CLI::App& app, GalleryArgs& args) {
  CLI::App* gallery = app.add_subcommand("gallery", "Every kind of figure and a frame of each camera preset, in one page");
  gallery->add_option("dir", args.dir, "Where gallery.md and gallery/ go [default: docs]")->type_name("DIR");
  gallery->footer("Writes DIR/gallery.md and its images, DIR/gallery/*.png, from short runs of the shipped scenarios "
                  "(about ten seconds on two cores). The repository's docs/gallery.md is made by `quadsim gallery docs`.\n" +
                  exit_codes_help({ExitCode::ok, ExitCode::bad_input, ExitCode::interrupted}, ""));
}

struct KeysArgs {
  std::vector<fs::path> check, update;
};

std::string read_text_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw std::runtime_error(file.string() + ": cannot read it");
  return text.str();
}

// Every key table (scenario/config/key_tables.hpp), or the docs' marked tables checked or
// brought up to date.
int keys_command(const KeysArgs& args) {
  const std::vector<KeyTable> tables = key_tables();
  if (args.check.empty() && args.update.empty()) {
    for (const KeyTable& t : tables) std::cout << "### " << t.name << "\n\n" << t.markdown() << "\n";
    return code(ExitCode::ok);
  }
  bool stale = false;
  for (const fs::path& file : args.check) {
    const std::string text = read_text_file(file);
    if (with_key_tables(text, tables) == text) continue;
    std::cerr << file.string() << ": its key tables differ from the fields' (quadsim keys --update " << file.string()
              << ")\n";
    stale = true;
  }
  for (const fs::path& file : args.update) write_text_file(file, with_key_tables(read_text_file(file), tables));
  return code(stale ? ExitCode::failed : ExitCode::ok);
}

void add_keys(CLI::App& app, KeysArgs& args) {
  CLI::App* keys = app.add_subcommand("keys", "Every scenario key: its unit, default, range and meaning (markdown)");
  keys->add_option("--check", args.check, "Exit 1 if a file's marked key tables differ from the fields'")
      ->type_name("FILE.md");
  keys->add_option("--update", args.update, "Rewrite a file's marked key tables from the fields")->type_name("FILE.md");
  keys->footer(
      "The tables come from the fields each struct lists (fields/fields.hpp): docs/scenarios.md's, "
      "docs/controllers.md's and docs/sitl.md's are marked <!-- keys: NAME --> ... <!-- /keys -->.\n" +
      exit_codes_help({ExitCode::ok, ExitCode::failed, ExitCode::bad_input}, "--check found a stale table"));
}

}  // namespace

int run_cli(int argc, char** argv) {
  CLI::App app{"quadsim: quadcopter flight simulation with Bullet and the analytical model"};
  app.require_subcommand(1);
  app.footer("Run 'quadsim SUBCOMMAND --help' for a subcommand's options. Scenario format: docs/scenarios.md.");
  app.set_version_flag("--version", build_id(), "Print the build (version, commit, compiler, build type) and exit");
  std::optional<fs::path> assets;
  app.add_option("--assets", assets, "The asset folder [default: found beside the program, or $QUADSIM_ASSETS]")
      ->type_name("DIR");
  RunArgs run_args;
  CheckArgs check_args;
  PaperArgs paper_args;
  CompareArgs compare_args;
  add_run(app, run_args);
  add_check(app, check_args);
  add_compare(app, compare_args);
  add_paper(app, paper_args);
  SweepArgs sweep_args;
  add_sweep(app, sweep_args);
  MergeArgs merge_args;
  add_merge(app, merge_args);
  KeysArgs keys_args;
  add_keys(app, keys_args);
  GalleryArgs gallery_args;
  add_gallery(app, gallery_args);
  FitArgs fit_args;
  add_fit(app, fit_args);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int printed = app.exit(e);  // 0 for --help
    return printed == 0 ? code(ExitCode::ok) : code(ExitCode::bad_input);
  }
  handle_stop_signals();
  try {
    if (assets) set_asset_root(*assets);
    if (app.got_subcommand("run")) return run_command(run_args);
    if (app.got_subcommand("paper")) return paper_command(paper_args);
    if (app.got_subcommand("compare")) return compare_subcommand(compare_args);
    if (app.got_subcommand("fit")) return fit_subcommand(fit_args);
    if (app.got_subcommand("sweep")) return sweep_command(sweep_args);
    if (app.got_subcommand("merge")) return merge_command(merge_args);
    if (app.got_subcommand("keys")) return keys_command(keys_args);
    if (app.got_subcommand("gallery")) return write_gallery(gallery_args.dir, &stop_flag(), std::cout);
    return check_command(check_args);
  } catch (const std::exception& e) {
    // ScenarioError, OutputError, AssetError, a bad camera preset: all bad input.
    std::cerr << e.what() << '\n';
    return code(ExitCode::bad_input);
  }
}

}  // namespace quadsim

int main(int argc, char** argv) { return quadsim::run_cli(argc, argv); }
