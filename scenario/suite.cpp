#include "quadsim/scenario/suite.hpp"

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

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

std::string xml_escaped(std::string_view s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

void write_testcase(std::ostream& out, const SuiteEntry& e) {
  const std::string name = e.report ? e.report->name : e.file.stem().string();
  const double time_s = e.report ? e.report->wall_time_s : 0.0;
  out << "    <testcase classname=\"quadsim." << xml_escaped(e.file.parent_path().filename().string()) << "\" name=\""
      << xml_escaped(name) << "\" file=\"" << xml_escaped(e.file.string()) << "\" time=\"" << time_s << "\">\n";
  const std::string word = result_word(e);
  if (word == "FAIL") {
    for (const ExpectationResult& x : e.report->expectations) {
      if (x.passed) continue;
      out << "      <failure message=\"" << xml_escaped(x.label) << "\">" << xml_escaped(x.detail) << "</failure>\n";
    }
  } else if (word != "PASS") {
    out << "      <error message=\"" << xml_escaped(word) << "\">" << xml_escaped(first_problem(e)) << "</error>\n";
  }
  out << "    </testcase>\n";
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
  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    for (std::size_t i = next++; i < scenarios.size(); i = next++) entries[i] = run_one(i, scenarios[i], options);
  };
  const auto threads = static_cast<std::size_t>(std::max(1, options.jobs));
  std::vector<std::jthread> pool;
  for (std::size_t t = 0; t < std::min(threads, scenarios.size()); ++t) pool.emplace_back(worker);
  pool.clear();  // joins
  return entries;
}

void write_junit(const fs::path& file, const std::vector<SuiteEntry>& entries) {
  std::ostringstream body;
  std::size_t failures = 0, errors = 0;
  double time_s = 0.0;
  for (const SuiteEntry& e : entries) {
    const std::string word = result_word(e);
    failures += word == "FAIL" ? 1 : 0;
    errors += word != "FAIL" && word != "PASS" ? 1 : 0;
    time_s += e.report ? e.report->wall_time_s : 0.0;
    write_testcase(body, e);
  }
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) throw OutputError("cannot write JUnit file " + file.string());
  const std::string counts = "tests=\"" + std::to_string(entries.size()) + "\" failures=\"" + std::to_string(failures) +
                             "\" errors=\"" + std::to_string(errors) + "\"";
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<testsuites name=\"quadsim check\" " << counts << " time=\"" << time_s << "\">\n"
      << "  <testsuite name=\"quadsim check\" " << counts << " time=\"" << time_s << "\">\n"
      << body.str() << "  </testsuite>\n</testsuites>\n";
  if (!out.flush()) throw OutputError("cannot write JUnit file " + file.string());
}

int suite_exit_code(const std::vector<SuiteEntry>& entries) {
  int code = 0;
  for (const SuiteEntry& e : entries) {
    if (!e.report) return 2;
    if (e.report->outcome == Outcome::interrupted) code = 130;
    if (code == 0 && e.report->outcome != Outcome::ok) code = 1;
  }
  return code;
}

}  // namespace quadsim
