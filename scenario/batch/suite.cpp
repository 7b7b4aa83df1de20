#include "quadsim/scenario/batch/suite.hpp"

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include "quadsim/scenario/batch/detail/junit.hpp"
#include "quadsim/scenario/run/detail/parallel.hpp"

namespace quadsim {

namespace {

namespace fs = std::filesystem;

bool is_scenario_file(const fs::path& p) { return p.extension() == ".yaml" || p.extension() == ".yml"; }

SuiteEntry run_one(std::size_t index, const Scenario& s, const SuiteOptions& options) {
  SuiteEntry entry{s.file, std::nullopt, ""};
  RunRequest request;
  if (options.out_dir) request.out_dir = *options.out_dir / s.name;
  request.stop_flag = options.stop_flag;
  request.trace = options.trace;
  if (options.prepare) options.prepare(index, request);
  try {
    entry.report = run_scenario(s, request);
  } catch (const std::exception& e) {
    entry.error = s.file.string() + ": " + e.what();
  }
  return entry;
}

// "3 of 5 expectations failed" over one line per failed expectation, "label: detail".
std::pair<std::string, std::string> failure_of(const RunReport& r) {
  std::size_t failed = 0;
  std::string lines;
  for (const ExpectationResult& x : r.expectations) {
    if (x.passed) continue;
    ++failed;
    lines.append(x.label).append(": ").append(x.detail).append("\n");
  }
  return {std::to_string(failed) + " of " + std::to_string(r.expectations.size()) + " expectations failed", lines};
}

detail::JUnitCase junit_case(const SuiteEntry& e) {
  detail::JUnitCase c{"quadsim." + e.file.parent_path().filename().string(),
                      e.report ? e.report->name : e.file.stem().string(), e.file.string(),
                      e.report ? e.report->wall_time_s : 0.0, std::nullopt, std::nullopt};
  const std::string word = result_word(e);
  if (word == "FAIL") {
    c.failure = failure_of(*e.report);
  } else if (word != "PASS") {
    c.error.emplace(word, first_problem(e));
  }
  return c;
}

}  // namespace

// The first thing that went wrong, for the table and the JUnit message.
std::string first_problem(const SuiteEntry& e) {
  if (!e.report) return e.error;
  const RunReport& r = *e.report;
  if (ended_early(r.outcome)) {
    std::ostringstream out;
    out << r.status.detail << " at t = " << r.status.t_s << " s";
    return out.str();
  }
  for (const ExpectationResult& x : r.expectations) {
    if (!x.passed) return x.label + ": " + x.detail;
  }
  return "";
}

std::string result_word(const SuiteEntry& e) {
  if (!e.report) return "ERROR";
  switch (e.report->outcome) {
    case Outcome::ok:
      return "PASS";
    case Outcome::failed_expectations:
      return "FAIL";
    case Outcome::diverged:
      return "DIVERGED";
    case Outcome::interrupted:
      return "INTERRUPTED";
    case Outcome::controller_lost:
      return "LOST";
  }
  return "?";
}

std::vector<fs::path> collect_scenario_files(const std::vector<fs::path>& paths) {
  std::set<fs::path> files;
  for (const fs::path& given : paths) {
    const fs::path p = find_file(given).file;  // a folder too: the current directory, then the asset root
    std::error_code ec;
    if (!fs::is_directory(p, ec)) {
      files.insert(p.lexically_normal());
      continue;
    }
    for (const auto& item : fs::recursive_directory_iterator(p)) {
      if (item.is_regular_file() && is_scenario_file(item.path())) files.insert(item.path().lexically_normal());
    }
  }
  return {files.begin(), files.end()};
}

std::vector<SuiteEntry> run_suite(const std::vector<Scenario>& scenarios, const SuiteOptions& options) {
  std::vector<SuiteEntry> entries(scenarios.size());
  detail::for_each_index(scenarios.size(), options.jobs,
                         [&](std::uint64_t i) { entries[i] = run_one(i, scenarios[i], options); });
  return entries;
}

void write_junit(const fs::path& file, const std::vector<SuiteEntry>& entries, const std::string& suite) {
  std::vector<detail::JUnitCase> cases;
  for (const SuiteEntry& e : entries) cases.push_back(junit_case(e));
  detail::write_junit_file(file, suite, cases);
}

LoadedSuite load_suite(const std::vector<fs::path>& files, const LoadOptions& options, bool unique_names) {
  LoadedSuite suite;
  std::set<std::string> names;
  for (const fs::path& file : files) {
    try {
      Scenario s = load_scenario(file, options);
      if (unique_names && !names.insert(s.name).second) {
        throw std::invalid_argument(file.string() + ": another scenario is also named '" + s.name +
                                    "'; with an output folder, names must be unique");
      }
      suite.scenarios.push_back(std::move(s));
      suite.loaded.push_back(true);
    } catch (const std::exception& e) {  // ScenarioError (file:line:column), a mesh, a name
      suite.unloaded.push_back({file, std::nullopt, e.what()});
      suite.loaded.push_back(false);
    }
  }
  return suite;
}

std::vector<SuiteEntry> LoadedSuite::entries(std::vector<SuiteEntry> ran) const {
  std::vector<SuiteEntry> out;
  auto next_ran = ran.begin();
  auto next_unloaded = unloaded.begin();
  for (const bool was_loaded : loaded) out.push_back(std::move(was_loaded ? *next_ran++ : *next_unloaded++));
  return out;
}

int suite_exit_code(const std::vector<SuiteEntry>& entries) {
  ExitCode result = ExitCode::ok;
  for (const SuiteEntry& e : entries) {
    if (!e.report) return code(ExitCode::bad_input);
    if (e.report->outcome == Outcome::interrupted) result = stopped_by(e.report->stop_signal);
    if (result == ExitCode::ok && e.report->outcome != Outcome::ok) result = ExitCode::failed;
  }
  return code(result);
}

}  // namespace quadsim
