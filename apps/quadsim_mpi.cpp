// quadsim-mpi: a sweep, or a suite of scenario files, across the ranks of an MPI job
// (Open MPI; docs/sweeps.md), e.g.
//   mpirun -n 8 quadsim-mpi sweep SPEC -o DIR
//   mpirun -n 8 quadsim-mpi check assets/scenarios --junit junit.xml
// Rank 0 validates everything first, then hands out item indices (samples, files) one at
// a time to whichever rank asks, so that slow items do not idle the others; it runs items
// itself on a second thread while its main thread serves the others. Results come back
// by index: a sweep's outputs are the bytes of `quadsim sweep SPEC -j 1`, a check's table
// is `quadsim check`'s. DIR/dispatch.log (a sweep) says which rank ran which sample, a
// line as each is handed out: if a rank dies (mpirun then ends the job and names it), the
// log names its sample, and no output is written as if complete. An item that throws is
// reported with its index and rank, the others are stopped, and the run exits 2.
//
// Exit codes: as `quadsim sweep` and `quadsim check`; 2 also for an item that could not
// run, and a rank that cannot read what rank 0 read ends the job with 2.

#include <mpi.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <mutex>
#include <thread>

#include "apps/progress.hpp"
#include "apps/suite_outputs.hpp"
#include "apps/sweep_outputs.hpp"
#include "quadsim/scenario/batch/sweep.hpp"
#include "quadsim/world/assets.hpp"
#include "quadsim/world/output_file.hpp"

namespace quadsim {

namespace {

namespace fs = std::filesystem;

constexpr int kRoot = 0;
constexpr int kTagResult = 1;  // a rank to the root: its last result (index -1: none yet) and a request for work
constexpr int kTagWork = 2;    // the root to a rank: an item index, or -1: no more
using Bytes = std::vector<char>;

// --- bytes: fixed-size values and strings, in order ----------------------------------------

class Writer {
 public:
  template <class T>
  Writer& put(const T& v) {
    const char* p = reinterpret_cast<const char*>(&v);
    bytes_.insert(bytes_.end(), p, p + sizeof v);
    return *this;
  }
  Writer& put(const std::string& s) {
    put(static_cast<std::uint64_t>(s.size()));
    bytes_.insert(bytes_.end(), s.begin(), s.end());
    return *this;
  }
  Bytes take() { return std::move(bytes_); }

 private:
  Bytes bytes_;
};

class Reader {
 public:
  explicit Reader(const Bytes& bytes) : bytes_(bytes) {}
  template <class T>
  T get() {
    T v;
    std::memcpy(&v, bytes_.data() + at_, sizeof v);
    at_ += sizeof v;
    return v;
  }
  std::string text() {
    const auto n = get<std::uint64_t>();
    std::string s(bytes_.data() + at_, n);
    at_ += n;
    return s;
  }

 private:
  const Bytes& bytes_;
  std::size_t at_ = 0;
};

// --- the dispatcher: items by index, results as bytes --------------------------------------

using RunItem = std::function<Bytes(std::uint64_t)>;

// A rank's message: the item, whether it threw, and its result or what it threw.
Bytes message(std::int64_t k, bool threw, const Bytes& result, const std::string& error) {
  Writer w;
  w.put(k).put(static_cast<std::uint8_t>(threw)).put(error).put(static_cast<std::uint64_t>(result.size()));
  Bytes out = w.take();
  out.insert(out.end(), result.begin(), result.end());
  return out;
}

// Runs item k: its result, or what it threw.
Bytes attempt(const RunItem& run, std::int64_t k) {
  try {
    return message(k, false, run(static_cast<std::uint64_t>(k)), "");
  } catch (const std::exception& e) {
    return message(k, true, {}, e.what());
  }
}

// The ranks but the root: ask, run, answer with the result, until told there is no more.
void serve(const RunItem& run) {
  Bytes out = message(-1, false, {}, "");
  while (true) {
    MPI_Send(out.data(), static_cast<int>(out.size()), MPI_BYTE, kRoot, kTagResult, MPI_COMM_WORLD);
    std::int64_t k = -1;
    MPI_Recv(&k, 1, MPI_INT64_T, kRoot, kTagWork, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (k < 0) return;
    out = attempt(run, k);
  }
}

class Dispatch {
 public:
  // `log`, if given, gets "ITEM k -> rank r" as each is handed out.
  Dispatch(std::uint64_t count, RunItem run, std::ofstream* log, std::string item)
      : run_(std::move(run)), results_(count), log_(log), item_(std::move(item)) {}

  // Every item's result, by index, run on this rank's second thread and the other ranks;
  // throws if one threw.
  std::vector<Bytes> run(int ranks, ProgressBar& bar) {
    std::jthread local([this] { run_locally(); });
    for (int serving = ranks - 1; serving > 0;) {
      MPI_Status status;
      int arrived = 0;
      MPI_Iprobe(MPI_ANY_SOURCE, kTagResult, MPI_COMM_WORLD, &arrived, &status);
      bar.update(double(done_.load()));
      if (!arrived) {
        std::this_thread::sleep_for(std::chrono::microseconds(200));  // not a busy wait: a core runs items
        continue;
      }
      if (!answer(status)) --serving;
    }
    local.join();
    if (!failure_.empty()) throw std::runtime_error(failure_);
    return std::move(results_);
  }

 private:
  // Takes a rank's result and gives it the next item; false when there is none.
  bool answer(const MPI_Status& status) {
    int size = 0;
    MPI_Get_count(&status, MPI_BYTE, &size);
    Bytes in(static_cast<std::size_t>(size));
    MPI_Recv(in.data(), size, MPI_BYTE, status.MPI_SOURCE, kTagResult, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    record(in, status.MPI_SOURCE);
    const std::int64_t k = take_next(status.MPI_SOURCE);
    MPI_Send(&k, 1, MPI_INT64_T, status.MPI_SOURCE, kTagWork, MPI_COMM_WORLD);
    return k >= 0;
  }

  void run_locally() {
    for (std::int64_t k = take_next(kRoot); k >= 0; k = take_next(kRoot)) record(attempt(run_, k), kRoot);
  }

  // The next item for `rank`, logged; -1 when all are handed out or one has failed.
  std::int64_t take_next(int rank) {
    const std::lock_guard lock(mutex_);
    if (next_ >= results_.size() || !failure_.empty()) return -1;
    if (log_) *log_ << item_ << ' ' << next_ << " -> rank " << rank << '\n' << std::flush;
    return static_cast<std::int64_t>(next_++);
  }

  void record(const Bytes& in, int rank) {
    Reader r(in);
    const auto k = r.get<std::int64_t>();
    if (k < 0) return;  // a first request
    const bool threw = r.get<std::uint8_t>() != 0;
    const std::string error = r.text();
    const auto size = r.get<std::uint64_t>();
    const std::lock_guard lock(mutex_);
    if (threw && failure_.empty()) {
      failure_ = item_ + " " + std::to_string(k) + " on rank " + std::to_string(rank) + " could not run: " + error;
    }
    results_[static_cast<std::size_t>(k)].assign(in.end() - static_cast<std::ptrdiff_t>(size), in.end());
    ++done_;
  }

  RunItem run_;
  std::vector<Bytes> results_;
  std::ofstream* log_;
  std::string item_;  // "sample", "scenario"
  std::mutex mutex_;
  std::uint64_t next_ = 0;
  std::atomic<std::uint64_t> done_{0};
  std::string failure_;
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
  if (args.telemetry) options.telemetry_dir = args.out_dir_for(spec) / "samples";
  // A result travels as its samples.csv row, the form merge reads too.
  const RunItem run = [&](std::uint64_t k) {
    const std::string row = sample_row(spec, k, run_sample(spec, k, options));
    return Bytes(row.begin(), row.end());
  };
  if (w.rank != kRoot) {
    serve(run);
    return code(ExitCode::ok);
  }
  ProgressBar bar(spec.name, double(spec.sample_count()), !args.quiet, "samples");
  Dispatch dispatch(spec.sample_count(), run, &root.log, "sample");
  const auto start = std::chrono::steady_clock::now();
  std::vector<SampleResult> results;
  for (const Bytes& b : dispatch.run(w.ranks, bar)) {
    results.push_back(read_sample_row(spec, std::string_view(b.data(), b.size())).second);
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  bar.finish();
  write_sweep_outputs(spec, results, root.out_dir, !args.no_plots);
  if (!args.quiet) {
    std::cout << w.ranks << " ranks\n";
    print_sweep(std::cout, spec, results, wall_s, root.out_dir, !args.no_plots);
  }
  return sweep_exit_code(spec, results);
}

// --- check ---------------------------------------------------------------------------------

struct CheckArgs {
  std::vector<fs::path> paths;
  std::optional<fs::path> junit, out_dir;
  bool quiet = false;
};

// What the table, the JUnit file and the exit code read of a run.
Bytes pack(const SuiteEntry& e) {
  Writer w;
  w.put(static_cast<std::uint8_t>(e.report.has_value())).put(e.error);
  if (!e.report) return w.take();
  const RunReport& r = *e.report;
  w.put(r.name).put(static_cast<std::int32_t>(r.outcome)).put(r.status.t_s).put(r.status.detail).put(r.wall_time_s);
  w.put(static_cast<std::uint64_t>(r.expectations.size()));
  for (const ExpectationResult& x : r.expectations) {
    w.put(x.label).put(static_cast<std::uint8_t>(x.passed)).put(x.measured).put(x.detail);
  }
  return w.take();
}

SuiteEntry unpack_entry(const Bytes& in, const fs::path& file) {
  Reader r(in);
  SuiteEntry e{file, std::nullopt, ""};
  const bool ran = r.get<std::uint8_t>() != 0;
  e.error = r.text();
  if (!ran) return e;
  RunReport& report = e.report.emplace();
  report.file = file;
  report.name = r.text();
  report.outcome = static_cast<Outcome>(r.get<std::int32_t>());
  report.status.t_s = r.get<double>();
  report.status.detail = r.text();
  report.wall_time_s = r.get<double>();
  report.expectations.resize(r.get<std::uint64_t>());
  for (ExpectationResult& x : report.expectations) {
    x.label = r.text();
    x.passed = r.get<std::uint8_t>() != 0;
    x.measured = r.get<double>();
    x.detail = r.text();
  }
  return e;
}

// The files, in order, as every rank's fingerprint of what it read.
std::string files_fingerprint(const std::vector<Scenario>& scenarios) {
  std::string all;
  for (const Scenario& s : scenarios) all += s.file.string() + "\n" + resolved_scenario_yaml(s) + "\n";
  return std::to_string(std::hash<std::string>{}(all)) + "/" + std::to_string(scenarios.size());
}

int check(const CheckArgs& args) {
  const World w = world();
  const std::vector<fs::path> files = collect_scenario_files(args.paths);
  std::optional<std::vector<Scenario>> scenarios;
  if (w.rank == kRoot) {
    scenarios = files.empty() ? std::nullopt : load_suite(files, {}, args.out_dir.has_value());
    if (files.empty()) std::cerr << "no scenario files (*.yaml, *.yml) found\n";
    if (scenarios && args.junit) write_junit(*args.junit, {});  // fails now, not after the runs, if unwritable
  }
  const std::string agreed = agree(w.rank, scenarios ? files_fingerprint(*scenarios) : "");
  if (agreed.empty()) return code(ExitCode::bad_input);
  if (w.rank != kRoot) {
    scenarios = load_suite(files, {}, false);
    if (!scenarios || files_fingerprint(*scenarios) != agreed) {
      throw LoneFailure("rank " + std::to_string(w.rank) + " does not read the scenarios rank 0 read");
    }
  }
  const RunItem run = [&](std::uint64_t k) {
    return pack(run_suite({(*scenarios)[k]}, {1, args.out_dir, nullptr, false, {}}).front());
  };
  if (w.rank != kRoot) {
    serve(run);
    return code(ExitCode::ok);
  }
  ProgressBar bar("check", double(files.size()), !args.quiet, "scenarios");
  Dispatch dispatch(files.size(), run, nullptr, "scenario");
  std::vector<SuiteEntry> entries;
  const std::vector<Bytes> results = dispatch.run(w.ranks, bar);
  bar.finish();
  for (std::size_t k = 0; k < results.size(); ++k) entries.push_back(unpack_entry(results[k], (*scenarios)[k].file));
  if (!args.quiet) print_suite_table(std::cout, entries);
  for (const SuiteEntry& e : entries) {
    if (!e.report) std::cerr << e.file.string() << ": " << e.error << '\n';
  }
  if (args.junit) write_junit(*args.junit, entries);
  return suite_exit_code(entries);
}

// --- the command line ------------------------------------------------------------------------

int run_cli(int argc, char** argv, int rank) {
  CLI::App app{"quadsim-mpi: quadsim sweep and check across the ranks of an MPI job (mpirun -n R quadsim-mpi ...)"};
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
