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
    entry.error = e.what();
  }
  return entry;
}

detail::JUnitCase junit_case(const SuiteEntry& e) {
  detail::JUnitCase c{"quadsim." + e.file.parent_path().filename().string(),
                      e.report ? e.report->name : e.file.stem().string(), e.file.string(),
                      e.report ? e.report->wall_time_s : 0.0, {}, std::nullopt};
  const std::string word = result_word(e);
  if (word == "FAIL") {
    for (const ExpectationResult& x : e.report->expectations) {
      if (!x.passed) c.failures.emplace_back(x.label, x.detail);
    }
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
  if (r.outcome == Outcome::diverged || r.outcome == Outcome::interrupted) {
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
  }
  return "?";
}

std::vector<fs::path> collect_scenario_files(const std::vector<fs::path>& paths) {
  std::set<fs::path> files;
  for (const fs::path& p : paths) {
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

void write_junit(const fs::path& file, const std::vector<SuiteEntry>& entries) {
  std::vector<detail::JUnitCase> cases;
  for (const SuiteEntry& e : entries) cases.push_back(junit_case(e));
  detail::write_junit_file(file, "quadsim check", cases);
}

int suite_exit_code(const std::vector<SuiteEntry>& entries) {
  ExitCode result = ExitCode::ok;
  for (const SuiteEntry& e : entries) {
    if (!e.report) return code(ExitCode::bad_input);
    if (e.report->outcome == Outcome::interrupted) result = ExitCode::interrupted;
    if (result == ExitCode::ok && e.report->outcome != Outcome::ok) result = ExitCode::failed;
  }
  return code(result);
}

}  // namespace quadsim
