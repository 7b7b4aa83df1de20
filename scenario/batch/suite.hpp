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
// dropped. Each path is found by the one rule (world/assets.hpp find_file: the current
// directory, then the asset root); one that does not exist is kept, so that loading it
// reports the error.
std::vector<std::filesystem::path> collect_scenario_files(const std::vector<std::filesystem::path>& paths);

struct SuiteEntry {
  std::filesystem::path file;
  std::optional<RunReport> report;  // empty if the file did not load or the run could not start
  std::string error;                // why: a message naming the file ("a.yaml:3:5: unknown key ...")
};

// A suite read file by file: the scenarios that loaded, and an entry for each file that
// did not (no report; its message, file:line:column, as the error), so that one bad file
// is reported among the others' results rather than stopping them all.
struct LoadedSuite {
  std::vector<Scenario> scenarios;   // in the files' order
  std::vector<SuiteEntry> unloaded;  // in the files' order
  std::vector<bool> loaded;          // per file: it is among scenarios

  // Every file's entry in the files' order: run_suite's (one per scenario) and unloaded.
  std::vector<SuiteEntry> entries(std::vector<SuiteEntry> ran) const;
};

// Loads every file. With unique_names, a scenario named as an earlier one is unloaded
// (their outputs would collide under an output folder).
LoadedSuite load_suite(const std::vector<std::filesystem::path>& files, const LoadOptions& options,
                       bool unique_names);

struct SuiteOptions {
  int jobs = 1;                                  // worker threads, >= 1
  std::optional<std::filesystem::path> out_dir = {};  // each scenario's outputs in out_dir/<name>
  const StopFlag* stop_flag = nullptr;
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

// JUnit XML: a testsuite named `suite`, one testcase per scenario: one failure listing
// every failed expectation (strict readers accept one per case), or one error for a
// divergence, an interruption, a file that did not load or a run that could not start.
// Throws OutputError.
void write_junit(const std::filesystem::path& file, const std::vector<SuiteEntry>& entries,
                 const std::string& suite = "quadsim check");

// exit_codes.hpp: bad input if any could not start, the stop's code if any was stopped
// (stopped_by its signal), else failed if any failed or diverged, else ok.
int suite_exit_code(const std::vector<SuiteEntry>& entries);

}  // namespace quadsim
