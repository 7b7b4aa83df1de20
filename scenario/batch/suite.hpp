#pragma once
// `quadsim check`: scenario files and folders run as a suite on a thread pool. Each run
// owns its SimModel, SimData and controller state, and noise is seeded per scenario, so
// the results do not depend on the number of threads or their timing.

#include <atomic>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "quadsim/scenario/run/run.hpp"
#include "quadsim/scenario/config/scenario.hpp"

namespace quadsim {

// Files as given, and every *.yaml / *.yml below each folder; sorted by path, duplicates
// dropped. A path that does not exist is kept, so that loading it reports the error.
std::vector<std::filesystem::path> collect_scenario_files(const std::vector<std::filesystem::path>& paths);

struct SuiteEntry {
  std::filesystem::path file;
  std::optional<RunReport> report;  // empty if the run could not start
  std::string error;                // why it could not start
};

struct SuiteOptions {
  int jobs = 1;                                  // worker threads, >= 1
  std::optional<std::filesystem::path> out_dir = {};  // each scenario's outputs in out_dir/<name>
  const std::atomic<bool>* stop_flag = nullptr;
  bool trace = false;  // RunRequest::trace for every run
  // Called before run i (from its worker thread), to add observers or row sinks that
  // belong to that run alone.
  std::function<void(std::size_t index, RunRequest& request)> prepare = {};
};

// Runs every scenario; the entries are in the order of `scenarios`.
std::vector<SuiteEntry> run_suite(const std::vector<Scenario>& scenarios, const SuiteOptions& options);

// PASS, FAIL, DIVERGED, INTERRUPTED, or ERROR (could not start).
std::string result_word(const SuiteEntry& entry);

// The first thing that went wrong ("" if nothing did).
std::string first_problem(const SuiteEntry& entry);

// JUnit XML: one testcase per scenario, a failure per failed expectation, an error for a
// divergence, an interruption, or a run that could not start. Throws OutputError.
void write_junit(const std::filesystem::path& file, const std::vector<SuiteEntry>& entries);

// exit_codes.hpp: bad input if any could not start, interrupted if any was, else failed
// if any failed or diverged, else ok.
int suite_exit_code(const std::vector<SuiteEntry>& entries);

}  // namespace quadsim
