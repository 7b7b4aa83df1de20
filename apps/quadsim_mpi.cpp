// quadsim-mpi: a sweep across the ranks of an MPI job (Open MPI), e.g.
//   mpirun -n 8 quadsim-mpi sweep SPEC -o DIR
// Rank 0 validates the spec and every sample, then hands out sample indices one at a
// time to whichever rank asks, so that slow samples do not idle the others; it runs
// samples itself on a second thread while its main thread serves the others. Results
// come back by index, so the outputs are the bytes of `quadsim sweep SPEC -j 1`.
// DIR/dispatch.log says which rank ran which sample, line by line as they are handed
// out: if a rank dies (mpirun then ends the job and names it), the log names its
// sample, and no output is written as if complete. A sample that throws is reported with
// its index and rank, and the sweep exits 2 without outputs.
//
// Exit codes: as `quadsim sweep` (0, 1 min_pass_rate not met, 2 bad input or a sample
// that could not run; a rank that cannot read the root's spec ends the job with 2).

#include <mpi.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cstring>
#include <fstream>
#include <iostream>
#include <mutex>
#include <thread>

#include "apps/progress.hpp"
#include "apps/sweep_outputs.hpp"
#include "quadsim/scenario/sweep.hpp"
#include "quadsim/world/assets.hpp"
#include "quadsim/world/output_file.hpp"

namespace quadsim {

namespace {

namespace fs = std::filesystem;

constexpr int kRoot = 0;
constexpr int kTagResult = 1;  // a rank to the root: its last result (index -1: none yet) and a request for work
constexpr int kTagWork = 2;    // the root to a rank: a sample index, or -1: no more
constexpr int kBadInput = 2;

using Args = SweepRunArgs;

// --- one result as bytes: index, ran, outcome, metrics, expectations, problem ---------------

template <class T>
void put(std::vector<char>& out, const T& v) {
  const char* p = reinterpret_cast<const char*>(&v);
  out.insert(out.end(), p, p + sizeof v);
}

template <class T>
T take(const std::vector<char>& in, std::size_t& at) {
  T v;
  std::memcpy(&v, in.data() + at, sizeof v);
  at += sizeof v;
  return v;
}

std::vector<char> pack(std::int64_t k, const SampleResult& r, const std::string& error) {
  std::vector<char> out;
  put(out, k);
  put(out, static_cast<std::int32_t>(r.ran));
  put(out, static_cast<std::int32_t>(r.outcome));
  put(out, static_cast<std::uint64_t>(r.metrics.size()));
  for (double m : r.metrics) put(out, m);
  put(out, static_cast<std::uint64_t>(r.expectations.size()));
  for (signed char e : r.expectations) put(out, e);
  for (const std::string* s : {&r.problem, &error}) {
    put(out, static_cast<std::uint64_t>(s->size()));
    out.insert(out.end(), s->begin(), s->end());
  }
  return out;
}

struct Message {
  std::int64_t index = -1;
  SampleResult result;
  std::string error;  // the sample threw
};

Message unpack(const std::vector<char>& in) {
  Message m;
  std::size_t at = 0;
  m.index = take<std::int64_t>(in, at);
  m.result.ran = take<std::int32_t>(in, at) != 0;
  m.result.outcome = static_cast<Outcome>(take<std::int32_t>(in, at));
  m.result.metrics.resize(take<std::uint64_t>(in, at));
  for (double& v : m.result.metrics) v = take<double>(in, at);
  m.result.expectations.resize(take<std::uint64_t>(in, at));
  for (signed char& e : m.result.expectations) e = take<signed char>(in, at);
  for (std::string* s : {&m.result.problem, &m.error}) {
    const auto n = take<std::uint64_t>(in, at);
    s->assign(in.data() + at, n);
    at += n;
  }
  return m;
}

// Runs sample k; what it threw, if it did.
std::pair<SampleResult, std::string> attempt(const SweepSpec& spec, std::uint64_t k, const SweepRunOptions& o) {
  try {
    return {run_sample(spec, k, o), ""};
  } catch (const std::exception& e) {
    return {SampleResult{}, e.what()};
  }
}

// --- the ranks but the root ------------------------------------------------------------------

void serve(const SweepSpec& spec, const SweepRunOptions& options) {
  std::vector<char> message = pack(-1, {}, "");
  while (true) {
    MPI_Send(message.data(), static_cast<int>(message.size()), MPI_BYTE, kRoot, kTagResult, MPI_COMM_WORLD);
    std::int64_t k = -1;
    MPI_Recv(&k, 1, MPI_INT64_T, kRoot, kTagWork, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (k < 0) return;
    const auto [result, error] = attempt(spec, static_cast<std::uint64_t>(k), options);
    message = pack(k, result, error);
  }
}

// --- the root ---------------------------------------------------------------------------------

class Dispatch {
 public:
  Dispatch(const SweepSpec& spec, const SweepRunOptions& options, std::ofstream& log)
      : spec_(spec), options_(options), results_(spec.sample_count()), log_(log) {}

  // Every sample, on this rank's second thread and the other ranks; throws if one threw.
  std::vector<SampleResult> run(int ranks, ProgressBar& bar) {
    std::jthread local([this] { run_locally(); });
    int serving = ranks - 1;
    while (serving > 0) {
      MPI_Status status;
      int arrived = 0;
      MPI_Iprobe(MPI_ANY_SOURCE, kTagResult, MPI_COMM_WORLD, &arrived, &status);
      bar.update(double(done_.load()));
      if (!arrived) {
        std::this_thread::sleep_for(std::chrono::microseconds(200));  // not a busy wait: a core runs samples
        continue;
      }
      if (!answer(status)) --serving;
    }
    local.join();
    if (!failure_.empty()) throw std::runtime_error(failure_);
    return std::move(results_);
  }

 private:
  // Takes a rank's result and gives it the next sample; false when there is none.
  bool answer(const MPI_Status& status) {
    int bytes = 0;
    MPI_Get_count(&status, MPI_BYTE, &bytes);
    std::vector<char> buffer(static_cast<std::size_t>(bytes));
    MPI_Recv(buffer.data(), bytes, MPI_BYTE, status.MPI_SOURCE, kTagResult, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    Message m = unpack(buffer);
    if (m.index >= 0) record(static_cast<std::uint64_t>(m.index), std::move(m.result), m.error, status.MPI_SOURCE);
    const std::int64_t k = take_next(status.MPI_SOURCE);
    MPI_Send(&k, 1, MPI_INT64_T, status.MPI_SOURCE, kTagWork, MPI_COMM_WORLD);
    return k >= 0;
  }

  void run_locally() {
    for (std::int64_t k = take_next(kRoot); k >= 0; k = take_next(kRoot)) {
      auto [result, error] = attempt(spec_, static_cast<std::uint64_t>(k), options_);
      record(static_cast<std::uint64_t>(k), std::move(result), error, kRoot);
    }
  }

  // The next sample for `rank`, logged; -1 when all are handed out or one has failed.
  std::int64_t take_next(int rank) {
    const std::lock_guard lock(mutex_);
    if (next_ >= results_.size() || !failure_.empty()) return -1;
    log_ << "sample " << next_ << " -> rank " << rank << '\n' << std::flush;
    return static_cast<std::int64_t>(next_++);
  }

  void record(std::uint64_t k, SampleResult result, const std::string& error, int rank) {
    const std::lock_guard lock(mutex_);
    if (!error.empty() && failure_.empty()) {
      failure_ = "sample " + std::to_string(k) + " on rank " + std::to_string(rank) + " could not run: " + error;
    }
    results_[k] = std::move(result);
    ++done_;
  }

  const SweepSpec& spec_;
  const SweepRunOptions& options_;
  std::vector<SampleResult> results_;
  std::ofstream& log_;
  std::mutex mutex_;
  std::uint64_t next_ = 0;
  std::atomic<std::uint64_t> done_{0};
  std::string failure_;
};

// --- set-up: the root validates, everyone loads the same spec ------------------------------

// A failure on one rank alone (its spec differs from the root's, or it cannot read it):
// the others would wait for it, so it ends the job.
class LoneFailure : public std::runtime_error {
 public:
  using runtime_error::runtime_error;
};

// The root's fingerprint of the spec, to every rank; empty when the root could not set
// the sweep up (it has said why), and then every rank stops.
std::string agree_on_spec(int rank, const std::string& fingerprint) {
  char text[17] = {};
  if (rank == kRoot) std::strncpy(text, fingerprint.c_str(), 16);
  MPI_Bcast(text, 17, MPI_CHAR, kRoot, MPI_COMM_WORLD);
  return text;
}

struct RootSetUp {
  std::optional<SweepSpec> spec;
  fs::path out_dir;
  std::ofstream log;
};

// The root: the spec and every sample validated, the output folder and the dispatch log.
void set_up_root(const Args& args, RootSetUp& root) {
  try {
    // Every sample validated on every core: the other ranks wait for it.
    root.spec = load_sweep(args.spec, {static_cast<int>(std::max(1u, std::thread::hardware_concurrency())), args.samples, true});
    root.out_dir = args.out_dir_for(*root.spec);
    create_output_directory(root.out_dir);
    root.log.open(root.out_dir / "dispatch.log");
    if (!root.log) throw OutputError("cannot write " + (root.out_dir / "dispatch.log").string());
  } catch (const std::exception& e) {
    std::cerr << e.what() << '\n';
    root.spec.reset();
  }
}

SweepSpec load_on_worker(const Args& args, int rank, const std::string& agreed) {
  try {
    SweepSpec spec = load_sweep(args.spec, {1, args.samples, false});
    if (spec.fingerprint == agreed) return spec;
    throw LoneFailure("rank " + std::to_string(rank) + " reads another " + args.spec.string() +
                      " than rank 0 (fingerprint " + spec.fingerprint + " against " + agreed + ")");
  } catch (const ScenarioError& e) {
    throw LoneFailure("rank " + std::to_string(rank) + ": " + e.what());
  }
}

int sweep(const Args& args) {
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  RootSetUp root;
  if (rank == kRoot) set_up_root(args, root);
  const std::string agreed = agree_on_spec(rank, root.spec ? root.spec->fingerprint : "");
  if (agreed.empty()) return kBadInput;
  SweepRunOptions options;
  if (rank != kRoot) {
    const SweepSpec spec = load_on_worker(args, rank, agreed);
    if (args.telemetry) options.telemetry_dir = args.out_dir_for(spec) / "samples";
    serve(spec, options);
    return 0;
  }
  const SweepSpec& spec = *root.spec;
  if (args.telemetry) options.telemetry_dir = root.out_dir / "samples";
  ProgressBar bar(spec.name, double(spec.sample_count()), !args.quiet, "samples");
  Dispatch dispatch(spec, options, root.log);
  const auto start = std::chrono::steady_clock::now();
  const std::vector<SampleResult> results = dispatch.run(ranks, bar);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  bar.finish();
  write_sweep_outputs(spec, results, root.out_dir, !args.no_plots);
  if (!args.quiet) {
    std::cout << ranks << " ranks\n";
    print_sweep(std::cout, spec, results, wall_s, root.out_dir, !args.no_plots);
  }
  return sweep_exit_code(spec, results);
}

int run_cli(int argc, char** argv, int rank) {
  CLI::App app{"quadsim-mpi: a quadsim sweep across the ranks of an MPI job (mpirun -n R quadsim-mpi sweep SPEC)"};
  app.require_subcommand(1);
  std::optional<fs::path> assets;
  app.add_option("--assets", assets, "The asset folder [default: found beside the program, or $QUADSIM_ASSETS]")
      ->type_name("DIR");
  Args args;
  CLI::App* s = app.add_subcommand("sweep", "Run a sweep spec (docs/sweeps.md) across the job's ranks");
  args.add_to(*s);
  s->footer("Writes what 'quadsim sweep SPEC -j 1' writes, the same bytes, and DIR/dispatch.log.");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (rank != kRoot) return e.get_exit_code() == 0 ? 0 : kBadInput;
    const int code = app.exit(e);
    return code == 0 ? 0 : kBadInput;
  }
  try {
    if (assets) set_asset_root(*assets);
    return sweep(args);
  } catch (const LoneFailure&) {
    throw;
  } catch (const std::exception& e) {
    std::cerr << e.what() << '\n';  // on the root: every other rank has been told to stop
    return kBadInput;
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
    const int code = quadsim::run_cli(argc, argv, rank);
    MPI_Finalize();
    return code;
  } catch (const quadsim::LoneFailure& e) {
    std::cerr << e.what() << '\n';
    MPI_Abort(MPI_COMM_WORLD, 2);  // the others wait for this rank
    return 2;
  }
}
