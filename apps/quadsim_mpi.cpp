// quadsim-mpi: a sweep, or a suite of scenario files, across the ranks of an MPI job
// (Open MPI; docs/sweeps.md), e.g.
//   mpirun -n 8 quadsim-mpi sweep SPEC -o DIR
//   mpirun -n 8 quadsim-mpi check assets/scenarios --junit junit.xml
// Rank 0 validates everything first, then hands out item indices (samples, files) one at
// a time to whichever rank asks (the dispatcher of scenario/batch/dispatch.hpp, over MPI
// here); it runs items itself on a second thread while its main thread serves the
// others. Results come back by index: a sweep's outputs are the bytes of `quadsim sweep SPEC -j 1`, a check's table
// is `quadsim check`'s. DIR/dispatch.log (a sweep) says which rank ran which sample, a
// line as each is handed out: if a rank dies (mpirun then ends the job and names it), the
// log names its sample, and no output is written as if complete. An item that throws is
// reported with its index and rank, the others are stopped, and the run exits 2.
//
// Exit codes: as `quadsim sweep` and `quadsim check`; 2 also for an item that could not
// run, and a rank that cannot read what rank 0 read ends the job with 2.

#include <mpi.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <fstream>
#include <functional>
#include <iostream>
#include <thread>

#include "apps/output_space.hpp"
#include "apps/progress.hpp"
#include "apps/stop_signals.hpp"
#include "apps/suite_outputs.hpp"
#include "apps/sweep_outputs.hpp"
#include "quadsim/scenario/batch/dispatch.hpp"
#include "quadsim/scenario/batch/sweep.hpp"
#include "quadsim/world/assets.hpp"
#include "quadsim/world/output_file.hpp"

namespace quadsim {

namespace {

namespace fs = std::filesystem;

constexpr int kRoot = 0;
constexpr int kTagResult = 1;  // a worker to the root: its last result and a request for work
constexpr int kTagWork = 2;    // the root to a worker: an item index, or -1: no more

// The dispatcher's messages (scenario/batch/dispatch.hpp) as MPI point-to-point messages:
// worker i is rank i.
class MpiTransport final : public Transport {
 public:
  explicit MpiTransport(int ranks) : ranks_(ranks) {}
  int workers() const override { return ranks_ - 1; }

  std::optional<std::pair<int, Bytes>> poll_worker() override {
    MPI_Status status;
    int arrived = 0;
    MPI_Iprobe(MPI_ANY_SOURCE, kTagResult, MPI_COMM_WORLD, &arrived, &status);
    if (!arrived) return std::nullopt;
    int size = 0;
    MPI_Get_count(&status, MPI_BYTE, &size);
    Bytes in(static_cast<std::size_t>(size));
    MPI_Recv(in.data(), size, MPI_BYTE, status.MPI_SOURCE, kTagResult, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    return std::pair(status.MPI_SOURCE, std::move(in));
  }
  void send_item(int worker, std::optional<std::uint64_t> k) override {
    const std::int64_t item = k ? static_cast<std::int64_t>(*k) : -1;
    MPI_Send(&item, 1, MPI_INT64_T, worker, kTagWork, MPI_COMM_WORLD);
  }
  void send_to_root(const Bytes& message) override {
    MPI_Send(message.data(), static_cast<int>(message.size()), MPI_BYTE, kRoot, kTagResult, MPI_COMM_WORLD);
  }
  std::optional<std::uint64_t> receive_item() override {
    std::int64_t item = -1;
    MPI_Recv(&item, 1, MPI_INT64_T, kRoot, kTagWork, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (item < 0) return std::nullopt;
    return static_cast<std::uint64_t>(item);
  }

 private:
  int ranks_;
};

// --- every rank reads the same input ------------------------------------------------------

// A failure on one rank alone (it reads another input than the root, or cannot read it):
// the others would wait for it, so it ends the job.
class LoneFailure : public std::runtime_error {
 public:
  using runtime_error::runtime_error;
};

// The root's fingerprint of its input, to every rank; empty when the root could not set
// the run up (it has said why), and then every rank stops.
std::string agree(int rank, const std::string& fingerprint) {
  std::uint64_t size = fingerprint.size();
  MPI_Bcast(&size, 1, MPI_UINT64_T, kRoot, MPI_COMM_WORLD);
  std::string text = rank == kRoot ? fingerprint : std::string(size, '\0');
  MPI_Bcast(text.data(), static_cast<int>(size), MPI_CHAR, kRoot, MPI_COMM_WORLD);
  return text;
}

struct World {
  int rank = 0, ranks = 1;
};

// A worker's exit code: ok, or its stop signal's, as the root's.
int stopped_code() { return code(stop_flag().load() ? stopped_by(stop_flag().load()) : ExitCode::ok); }

World world() {
  World w;
  MPI_Comm_rank(MPI_COMM_WORLD, &w.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &w.ranks);
  return w;
}

// --- sweep ---------------------------------------------------------------------------------

struct RootSweep {
  std::optional<SweepSpec> spec;
  fs::path out_dir;
  std::ofstream log;
};

// The root: the spec and every sample validated (on every core: the other ranks wait),
// the output folder and the dispatch log.
void set_up_sweep(const SweepRunArgs& args, RootSweep& root) {
  try {
    root.spec = load_sweep(args.spec, {static_cast<int>(std::max(1u, std::thread::hardware_concurrency())),
                                       args.samples, true});
    root.out_dir = args.out_dir_for(*root.spec);
    if (args.telemetry) {
      require_space(planned_sample_outputs(*root.spec, {}, root.out_dir / "samples"), args.allow_large_output);
    }
    create_output_directory(root.out_dir);
    root.log.open(root.out_dir / "dispatch.log");
    if (!root.log) throw OutputError("cannot write " + (root.out_dir / "dispatch.log").string());
  } catch (const std::exception& e) {
    std::cerr << e.what() << '\n';
    root.spec.reset();
  }
}

SweepSpec load_on_worker(const SweepRunArgs& args, int rank, const std::string& agreed) {
  try {
    SweepSpec spec = load_sweep(args.spec, {1, args.samples, false});
    if (spec.fingerprint == agreed) return spec;
    throw LoneFailure("rank " + std::to_string(rank) + " reads another " + args.spec.string() +
                      " than rank 0 (fingerprint " + spec.fingerprint + " against " + agreed + ")");
  } catch (const ScenarioError& e) {
    throw LoneFailure("rank " + std::to_string(rank) + ": " + e.what());
  }
}

int sweep(const SweepRunArgs& args) {
  const World w = world();
  RootSweep root;
  if (w.rank == kRoot) set_up_sweep(args, root);
  const std::string agreed = agree(w.rank, root.spec ? root.spec->fingerprint : "");
  if (agreed.empty()) return code(ExitCode::bad_input);
  const SweepSpec spec = w.rank == kRoot ? std::move(*root.spec) : load_on_worker(args, w.rank, agreed);
  SweepRunOptions options;
  options.stop_flag = &stop_flag();
  if (args.telemetry) options.telemetry_dir = args.out_dir_for(spec) / "samples";
  // A result travels as its samples.csv row, the form merge reads too; a sample stopped
  // part way is no result (no bytes), as one never handed out.
  const RunItem run = [&](std::uint64_t k) {
    const SampleResult r = run_sample(spec, k, options);
    if (r.outcome == Outcome::interrupted) return Bytes{};
    const std::string row = sample_row(spec, k, r);
    return Bytes(row.begin(), row.end());
  };
  MpiTransport transport(w.ranks);
  if (w.rank != kRoot) {
    serve(transport, run);
    return stopped_code();
  }
  ProgressBar bar(spec.name, double(spec.sample_count()), !args.quiet, "samples");
  const auto start = std::chrono::steady_clock::now();
  std::vector<SampleResult> results;
  const DispatchOptions handing_out{"sample", &root.log, [&](std::uint64_t done) { bar.update(double(done)); },
                                    &stop_flag()};
  for (const Bytes& b : dispatch(spec.sample_count(), run, transport, handing_out)) {
    results.push_back(b.empty() ? SampleResult{} : read_sample_row(spec, std::string_view(b.data(), b.size())).second);
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  bar.finish();
  write_sweep_outputs(spec, results, root.out_dir, !args.no_plots);
  if (!args.quiet) {
    std::cout << w.ranks << " ranks\n";
    print_sweep(std::cout, spec, results, wall_s, root.out_dir, !args.no_plots);
  }
  if (!shard_complete(results)) std::cerr << spec.name << ": interrupted; the outputs hold the samples run so far\n";
  return sweep_exit_code(spec, results, {}, stop_flag().load());
}

// --- check ---------------------------------------------------------------------------------

struct CheckArgs {
  std::vector<fs::path> paths;
  std::optional<fs::path> junit, out_dir;
  bool quiet = false;
};

// The files, in order, as every rank's fingerprint of what it read.
std::string files_fingerprint(const std::vector<Scenario>& scenarios) {
  std::string all;
  for (const Scenario& s : scenarios) all += s.file.string() + "\n" + resolved_scenario_yaml(s) + "\n";
  return std::to_string(std::hash<std::string>{}(all)) + "/" + std::to_string(scenarios.size());
}

int check(const CheckArgs& args) {
  const World w = world();
  const std::vector<fs::path> files = collect_scenario_files(args.paths);
  LoadedSuite suite;
  if (w.rank == kRoot) {
    if (files.empty()) std::cerr << "no scenario files (*.yaml, *.yml) found\n";
    suite = load_suite(files, {}, args.out_dir.has_value());
    if (!files.empty() && args.junit) write_junit(*args.junit, {});  // fails now, not after the runs, if unwritable
  }
  const std::string agreed = agree(w.rank, files.empty() ? "" : files_fingerprint(suite.scenarios));
  if (agreed.empty()) return code(ExitCode::bad_input);
  if (w.rank != kRoot) {
    suite = load_suite(files, {}, args.out_dir.has_value());
    if (files_fingerprint(suite.scenarios) != agreed) {
      throw LoneFailure("rank " + std::to_string(w.rank) + " does not read the scenarios rank 0 read");
    }
  }
  // Once stopped, each file still handed out stops at its first tick, marked interrupted.
  const RunItem run = [&](std::uint64_t k) {
    return encode(run_suite({suite.scenarios[k]}, {1, args.out_dir, &stop_flag(), false, {}}).front());
  };
  MpiTransport transport(w.ranks);
  if (w.rank != kRoot) {
    serve(transport, run);
    return stopped_code();
  }
  ProgressBar bar("check", double(suite.scenarios.size()), !args.quiet, "scenarios");
  const DispatchOptions handing_out{"scenario", nullptr, [&](std::uint64_t done) { bar.update(double(done)); }};
  const std::vector<Bytes> results = dispatch(suite.scenarios.size(), run, transport, handing_out);
  bar.finish();
  std::vector<SuiteEntry> ran;
  for (std::size_t k = 0; k < results.size(); ++k) ran.push_back(decode_suite_entry(results[k], suite.scenarios[k].file));
  const std::vector<SuiteEntry> entries = suite.entries(std::move(ran));
  if (!args.quiet) print_suite_table(std::cout, entries, {});
  for (const SuiteEntry& e : entries) {
    if (!e.report) std::cerr << e.error << '\n';
  }
  if (args.junit) write_junit(*args.junit, entries);
  return suite_exit_code(entries);
}

// --- the command line ------------------------------------------------------------------------

int run_cli(int argc, char** argv, int rank) {
  CLI::App app{"quadsim-mpi: quadsim sweep and check across the ranks of an MPI job (mpirun -n R quadsim-mpi ...)"};
  app.set_version_flag("--version", build_id(), "Print the build (version, commit, compiler, build type) and exit");
  app.require_subcommand(1);
  std::optional<fs::path> assets;
  app.add_option("--assets", assets, "The asset folder [default: found beside the program, or $QUADSIM_ASSETS]")
      ->type_name("DIR");
  SweepRunArgs sweep_args;
  CLI::App* s = app.add_subcommand("sweep", "Run a sweep spec (docs/sweeps.md) across the job's ranks");
  sweep_args.add_to(*s);
  s->footer("Writes what 'quadsim sweep SPEC -j 1' writes, the same bytes, and DIR/dispatch.log.");
  CheckArgs check_args;
  CLI::App* c = app.add_subcommand("check", "Run scenario files and folders as a test suite across the job's ranks");
  c->add_option("paths", check_args.paths, "Scenario files, or folders searched recursively for *.yaml and *.yml")
      ->required()
      ->type_name("PATH");
  c->add_option("--junit", check_args.junit, "Write a JUnit XML report to this file")->type_name("FILE");
  c->add_option("-o,--out", check_args.out_dir, "Write each scenario's telemetry.csv and summary.json to DIR/NAME")
      ->type_name("DIR");
  c->add_flag("-q,--quiet", check_args.quiet, "No table; errors still go to stderr");
  c->footer("Prints the table 'quadsim check' prints. Exit codes as quadsim check.");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const bool help = rank == kRoot ? app.exit(e) == 0 : e.get_exit_code() == 0;  // rank 0 prints
    return code(help ? ExitCode::ok : ExitCode::bad_input);
  }
  try {
    if (assets) set_asset_root(*assets);
    return app.got_subcommand("sweep") ? sweep(sweep_args) : check(check_args);
  } catch (const LoneFailure&) {
    throw;
  } catch (const std::exception& e) {
    std::cerr << e.what() << '\n';  // on the root: every other rank has been told to stop
    return code(ExitCode::bad_input);
  }
}

}  // namespace

}  // namespace quadsim

int main(int argc, char** argv) {
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);  // only the main thread calls MPI
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  quadsim::handle_stop_signals();  // mpirun passes SIGTERM and SIGHUP on to every rank
  try {
    const int result = quadsim::run_cli(argc, argv, rank);
    MPI_Finalize();
    return result;
  } catch (const quadsim::LoneFailure& e) {
    std::cerr << e.what() << '\n';
    MPI_Abort(MPI_COMM_WORLD, quadsim::code(quadsim::ExitCode::bad_input));  // the others wait for this rank
    return quadsim::code(quadsim::ExitCode::bad_input);
  }
}
